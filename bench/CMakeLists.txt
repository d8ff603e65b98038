# Google Benchmark programs, one per module.

add_executable(ontogeny_bench_sim bench_sim.cc)
target_link_libraries(ontogeny_bench_sim PRIVATE ontogeny_sim benchmark::benchmark)
ontogeny_target_options(ontogeny_bench_sim)

add_executable(ontogeny_bench_vision bench_vision.cc)
target_link_libraries(ontogeny_bench_vision PRIVATE ontogeny_sim ontogeny_learning ontogeny_perception
  benchmark::benchmark)
ontogeny_target_options(ontogeny_bench_vision)

add_executable(ontogeny_bench_mtrnn bench_mtrnn.cc)
target_link_libraries(ontogeny_bench_mtrnn PRIVATE ontogeny_learning benchmark::benchmark)
ontogeny_target_options(ontogeny_bench_mtrnn)

add_executable(ontogeny_bench_icub_vision bench_icub_vision.cc)
target_link_libraries(ontogeny_bench_icub_vision PRIVATE ontogeny_sim ontogeny_perception
  benchmark::benchmark)
ontogeny_target_options(ontogeny_bench_icub_vision)

add_executable(ontogeny_bench_scaffolding bench_scaffolding.cc)
target_link_libraries(ontogeny_bench_scaffolding PRIVATE ontogeny_learning benchmark::benchmark)
ontogeny_target_options(ontogeny_bench_scaffolding)

# Where each experiment's wall time goes (a plain harness: one protocol run is the unit).
add_executable(ontogeny_bench_profile bench_profile.cc)
target_link_libraries(ontogeny_bench_profile PRIVATE ontogeny_experiments ontogeny_core fmt::fmt)
ontogeny_target_options(ontogeny_bench_profile)
