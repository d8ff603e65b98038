// `ontogeny view` in a build without GLFW: says so.
#include "viewer/viewer.h"

namespace ontogeny::viewer {

bool window_available() { return false; }

ViewOutcome view(const ViewRequest&, const std::atomic<bool>&) {
  return {1,
          "this ontogeny was built without GLFW, so it has no viewer; run scripts/setup (Debian "
          "packages libglfw3-dev libx11-dev) and build again"};
}

}  // namespace ontogeny::viewer
