ontogeny_test(perception_tests
  SOURCES color_blobs_test.cc
  LIBS ontogeny_perception)
