ontogeny_test(sweep_tests
  SOURCES sweep_test.cc
  LIBS ontogeny_sweep ontogeny_core)
