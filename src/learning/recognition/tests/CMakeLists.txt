ontogeny_test(recognition_tests
  SOURCES hand_association_test.cc posture_memory_test.cc recogniser_test.cc
          recognition_flow_test.cc
  LIBS ontogeny_learning)
