ontogeny_test(cli_tests
  SOURCES cli_test.cc
  LIBS nlohmann_json::nlohmann_json)
target_compile_definitions(cli_tests PRIVATE ONTOGENY_BINARY="$<TARGET_FILE:ontogeny>")
add_dependencies(cli_tests ontogeny)

# The hostile-input suite (bad input, files, folders, signals, low memory): docs/development.md.
ontogeny_test(hostile_tests
  SOURCES hostile_test.cc
  LIBS nlohmann_json::nlohmann_json)
target_compile_definitions(hostile_tests PRIVATE ONTOGENY_BINARY="$<TARGET_FILE:ontogeny>")
add_dependencies(hostile_tests ontogeny)
