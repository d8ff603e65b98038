ontogeny_test(reaching_tests
  SOURCES reach_learner_test.cc
  LIBS ontogeny_learning)
