#include "perception/opencv_threads.h"

#include <cstdlib>
#include <mutex>
#include <opencv2/core/utility.hpp>

namespace ontogeny::perception {

void opencv_in_calling_thread() {
  static std::once_flag once;
  std::call_once(once, [] {
    if (std::getenv("OPENCV_FOR_THREADS_NUM") == nullptr) cv::setNumThreads(0);
  });
}

}  // namespace ontogeny::perception
