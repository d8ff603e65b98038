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
