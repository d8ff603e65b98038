ontogeny_test(experiments_tests
  SOURCES arm_kinematics_test.cc grasping_test.cc handeye_results_test.cc nao_world_test.cc
    icub_eyes_test.cc reaching_results_test.cc scaffolding_trial_test.cc vergence_test.cc
  LIBS ontogeny_experiments ontogeny_learning ontogeny_sim ontogeny_perception)

# The study's resume and its experimenter (runs short studies through the runner).
ontogeny_test(infant_tests
  SOURCES infant_test.cc
  LIBS ontogeny_experiments ontogeny_report)

# The experiment conformance kit (experiments/testing/conformance.h), one line per experiment.
ontogeny_test(experiment_conformance_tests
  SOURCES conformance_test.cc
  LIBS ontogeny_experiments ontogeny_report)
