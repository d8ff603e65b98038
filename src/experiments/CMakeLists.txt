# experiments: one protocol per paper, with its scripted world, metrics and report, and the
# shared runner and registry that every experiment goes through.
ontogeny_library(ontogeny_experiments
  SOURCES
    experiment.cc
    headlines.cc
    registry.cc
    runner.cc
    grasping/grasping_experiment.cc
    grasping/grasping_results.cc
    grasping/grasping_settings.cc
    icub_toys.cc
    infant/experimenter.cc
    infant/infant_experiment.cc
    infant/infant_report.cc
    infant/infant_results.cc
    infant/infant_settings.cc
    infant/saccade_phase.cc
    handeye/handeye_experiment.cc
    handeye/handeye_report.cc
    handeye/handeye_results.cc
    handeye/handeye_settings.cc
    pas/nao_world.cc
    pas/pas_arm_experiment.cc
    pas/pas_arm_results.cc
    pas/pas_head_experiment.cc
    pas/pas_head_results.cc
    pas/pas_settings.cc
    pas/smp_open_loop.cc
    reaching/icub_eyes.cc
    reaching/reaching_experiment.cc
    reaching/reaching_results.cc
    reaching/reaching_session.cc
    reaching/reaching_settings.cc
    saccades/saccades_experiment.cc
    saccades/saccades_report.cc
    saccades/saccades_results.cc
    saccades/saccades_settings.cc
    saccades/saccades_world.cc
    scaffolding/scaffolding_experiment.cc
    scaffolding/scaffolding_report.cc
    scaffolding/scaffolding_results.cc
    scaffolding/scaffolding_settings.cc
    scaffolding/scaffolding_trial.cc
  PUBLIC_LIBS ontogeny_core
  PRIVATE_LIBS ontogeny_learning ontogeny_sim ontogeny_perception ontogeny_report fmt::fmt)
target_compile_definitions(ontogeny_experiments PRIVATE ONTOGENY_VERSION="${PROJECT_VERSION}")

add_subdirectory(tests)
