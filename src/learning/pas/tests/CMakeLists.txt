ontogeny_test(pas_tests
  SOURCES motion_lead_test.cc pas_test.cc
  LIBS ontogeny_learning)
