# The viewer under a headless X server (Xvfb): a model file and a short handeye run, each
# screenshot after a few frames and checked for a drawn scene. Skipped where Xvfb or GLFW is
# missing (GTEST_SKIP says which).
add_executable(viewer_tests viewer_test.cc)
target_link_libraries(viewer_tests PRIVATE ontogeny_perception GTest::gtest GTest::gtest_main)
ontogeny_target_options(viewer_tests)
target_compile_definitions(viewer_tests PRIVATE ONTOGENY_BINARY="$<TARGET_FILE:ontogeny>"
                           ONTOGENY_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                           ONTOGENY_HAVE_VIEWER=$<BOOL:${ONTOGENY_HAVE_VIEWER}>)
add_dependencies(viewer_tests ontogeny)
gtest_discover_tests(viewer_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS viewer TIMEOUT 300)
