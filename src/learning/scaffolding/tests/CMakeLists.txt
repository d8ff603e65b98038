ontogeny_test(scaffolding_tests
  SOURCES gravity_compensation_test.cc handle_classifier_test.cc
  LIBS ontogeny_learning)
