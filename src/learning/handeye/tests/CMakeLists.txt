ontogeny_test(handeye_learning_tests
  SOURCES hand_eye_test.cc movement_targets_test.cc
  LIBS ontogeny_learning)
