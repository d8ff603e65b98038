ontogeny_test(mtrnn_tests
  SOURCES mtrnn_test.cc
  LIBS ontogeny_learning)
