ontogeny_test(sweep_tests
  SOURCES sweep_test.cc
  LIBS ontogeny_sweep ontogeny_core)

# The Slurm backend against the local one on a one-node cluster the test starts and stops
# (scripts/slurm-cluster; docs/sweeps.md); skipped (exit 77) where Slurm or munge is missing.
if(ONTOGENY_BUILD_TESTS)
  add_test(NAME SlurmSweep
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/slurm_sweep_test.sh $<TARGET_FILE:ontogeny>
                   ${PROJECT_SOURCE_DIR}/scripts/slurm-cluster)
  set_tests_properties(SlurmSweep PROPERTIES LABELS slurm TIMEOUT 300 SKIP_RETURN_CODE 77
                                             PROCESSORS 2)
endif()
