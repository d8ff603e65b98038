ontogeny_test(core_tests
  SOURCES checkpoint_test.cc config_fuzz_test.cc config_test.cc field_map_test.cc keys_test.cc
    profile_test.cc run_folder_test.cc sparse_field_map_test.cc stage_controller_test.cc
    stats_test.cc
  LIBS ontogeny_core)
