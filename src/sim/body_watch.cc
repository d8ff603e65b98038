#include "sim/body_watch.h"

namespace ontogeny::sim {
namespace {

// Per thread, so that tests and runs on other threads are never watched by accident.
thread_local const ObserverFactory* current_watch = nullptr;

}  // namespace

ScopedBodyWatch::ScopedBodyWatch(ObserverFactory factory)
    : factory_(std::move(factory)), previous_(current_watch) {
  current_watch = &factory_;
}

ScopedBodyWatch::~ScopedBodyWatch() { current_watch = previous_; }

void attach_body_watch(MujocoBody& body) {
  if (!current_watch || !*current_watch) return;
  if (auto observer = (*current_watch)(body)) body.add_observer(std::move(observer));
}

}  // namespace ontogeny::sim
