ontogeny_test(cli_tests
  SOURCES cli_test.cc
  LIBS ontogeny_core nlohmann_json::nlohmann_json)
target_compile_definitions(cli_tests PRIVATE ONTOGENY_BINARY="$<TARGET_FILE:ontogeny>")
add_dependencies(cli_tests ontogeny)

# The hostile-input suite (bad input, files, folders, signals, low memory): docs/development.md.
ontogeny_test(hostile_tests
  SOURCES hostile_test.cc
  LIBS ontogeny_core nlohmann_json::nlohmann_json)
target_compile_definitions(hostile_tests PRIVATE ONTOGENY_BINARY="$<TARGET_FILE:ontogeny>")
add_dependencies(hostile_tests ontogeny)

# Every experiment's report and a sweep's opened in headless Chromium (ctest -L browser;
# docs/development.md); screenshots go to build/browser-screenshots/.
ontogeny_test(browser_tests
  SOURCES browser_test.cc
  LIBS ontogeny_report_browser
  LABELS browser)
target_compile_definitions(browser_tests PRIVATE ONTOGENY_BINARY="$<TARGET_FILE:ontogeny>"
  ONTOGENY_BROWSER_SCREENSHOTS="${PROJECT_BINARY_DIR}/browser-screenshots")
add_dependencies(browser_tests ontogeny)

# Video of a run (docs/video-and-viewer.md), label `video`; skipped where ffmpeg is missing.
add_executable(video_tests video_test.cc)
target_link_libraries(video_tests PRIVATE ontogeny_core nlohmann_json::nlohmann_json GTest::gtest
                      GTest::gmock GTest::gtest_main)
ontogeny_target_options(video_tests)
target_compile_definitions(video_tests PRIVATE ONTOGENY_BINARY="$<TARGET_FILE:ontogeny>")
add_dependencies(video_tests ontogeny)
gtest_discover_tests(video_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS video TIMEOUT 600)
