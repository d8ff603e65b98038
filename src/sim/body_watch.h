#pragma once
// Watching every body a run makes, without the experiment's help: while a ScopedBodyWatch lives,
// each MujocoBody made on its thread gets an observer from its factory (the video recorder's, the
// viewer's). One hook for every experiment, whichever platforms and how many bodies it makes.

#include <functional>
#include <memory>

#include "sim/mujoco_body.h"

namespace ontogeny::sim {

using ObserverFactory = std::function<std::unique_ptr<ControlObserver>(MujocoBody&)>;

class ScopedBodyWatch {
 public:
  // Bodies made on this thread from now until destruction get `factory(body)` as an observer
  // (none when it returns null). Watches nest: the innermost one is used, and the one before it
  // comes back on destruction.
  explicit ScopedBodyWatch(ObserverFactory factory);
  ~ScopedBodyWatch();
  ScopedBodyWatch(const ScopedBodyWatch&) = delete;
  ScopedBodyWatch& operator=(const ScopedBodyWatch&) = delete;

 private:
  ObserverFactory factory_;
  const ObserverFactory* previous_;
};

// Gives `body` the current watch's observer, if a watch is active (MujocoBody::from_xml).
void attach_body_watch(MujocoBody& body);

}  // namespace ontogeny::sim
