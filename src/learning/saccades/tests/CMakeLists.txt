ontogeny_test(saccade_tests
  SOURCES saccade_learner_test.cc
  LIBS ontogeny_learning)
