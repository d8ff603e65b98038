#pragma once
// OpenCV's worker threads cost more than they give on our 320x240 frames: on two cores, TBB's
// hand-offs and spinning took ~15 % of a stereo vision frame (docs/performance.md). So OpenCV
// runs in the calling thread, as llvmpipe does (sim/offscreen_renderer.cc), unless the user sets
// OPENCV_FOR_THREADS_NUM. The detectors call this when they are made; the first call decides.
// Results do not depend on it: OpenCV's parallel loops split work, not arithmetic, and the
// detectors order what they find by content, not by OpenCV's label numbers.

namespace ontogeny::perception {

void opencv_in_calling_thread();

}  // namespace ontogeny::perception
