# app: the `ontogeny` program (build/ontogeny).
add_executable(ontogeny main.cc)
target_link_libraries(ontogeny PRIVATE ontogeny_experiments ontogeny_sweep ontogeny_viewer ontogeny_sim CLI11::CLI11
                      fmt::fmt)
set_target_properties(ontogeny PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
ontogeny_target_options(ontogeny)
add_subdirectory(tests)
