# sweep: one experiment over many seeds and conditions, as separate runs, and their aggregate.
ontogeny_library(ontogeny_sweep
  SOURCES sweep.cc sweep_summary.cc process.cc slurm_backend.cc
  PUBLIC_LIBS ontogeny_core
  PRIVATE_LIBS ontogeny_experiments ontogeny_report fmt::fmt)

add_subdirectory(tests)
