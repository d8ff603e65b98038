ontogeny_test(reaching_tests
  SOURCES checkpoint_test.cc gaze_reach_test.cc reach_learner_test.cc reflexes_test.cc
  LIBS ontogeny_learning)
