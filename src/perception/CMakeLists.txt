# perception: vision. The only module that includes OpenCV; its headers speak Eigen and body/.
ontogeny_library(ontogeny_perception
  SOURCES color_blobs.cc developing_vision.cc feature_detectors.cc hsv_classes.cc image_io.cc
    masked_block_match.cc neighbourhood_truncation.cc opencv_threads.cc range_image.cc stereo_match.cc
  PUBLIC_LIBS ontogeny_body Eigen3::Eigen
  PRIVATE_LIBS ontogeny_core opencv_core opencv_imgproc opencv_imgcodecs)

add_subdirectory(tests)
