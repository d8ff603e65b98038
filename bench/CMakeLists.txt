# Google Benchmark programs, one per module.

add_executable(ontogeny_bench_sim bench_sim.cc)
target_link_libraries(ontogeny_bench_sim PRIVATE ontogeny_sim benchmark::benchmark)
ontogeny_target_options(ontogeny_bench_sim)
