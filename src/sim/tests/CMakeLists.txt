ontogeny_test(sim_tests
  SOURCES
    body_watch_test.cc
    handeye_platform_test.cc
    icub_platform_test.cc
    model_template_test.cc
    mujoco_body_test.cc
    mujoco_errors_test.cc
    nao_platform_test.cc
    object_fuzz_test.cc
    scaffolding_platform_test.cc
    scripted_person_test.cc
  LIBS ontogeny_sim ontogeny_sim_testing ontogeny_core mujoco::mujoco)
