ontogeny_test(grasping_tests
  SOURCES power_grasp_test.cc
  LIBS ontogeny_learning)
