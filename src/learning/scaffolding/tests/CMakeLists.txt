ontogeny_test(scaffolding_tests
  SOURCES first_touch_test.cc force_guidance_test.cc gravity_compensation_test.cc
    handle_classifier_test.cc reach_controller_test.cc
  LIBS ontogeny_learning)
