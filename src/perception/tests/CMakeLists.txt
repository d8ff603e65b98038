ontogeny_test(perception_tests
  SOURCES color_blobs_test.cc developing_vision_test.cc feature_detectors_test.cc hsv_classes_test.cc
    masked_block_match_test.cc neighbourhood_truncation_test.cc range_image_test.cc stereo_match_test.cc
  LIBS ontogeny_perception ontogeny_core)
