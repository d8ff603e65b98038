ontogeny_test(reaching_tests
  SOURCES reach_learner_test.cc reflexes_test.cc
  LIBS ontogeny_learning)
