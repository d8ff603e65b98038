ontogeny_test(pas_tests
  SOURCES pas_test.cc
  LIBS ontogeny_learning)
