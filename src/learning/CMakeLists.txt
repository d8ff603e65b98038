# learning: the papers' algorithms. They see body/, perception/ and core/, never sim/.
ontogeny_library(ontogeny_learning
  SOURCES
    grasping/power_grasp.cc
    handeye/hand_eye_learner.cc
    handeye/movement_targets.cc
    handeye/visual_system.cc
    mtrnn/mtrnn.cc
    pas/exploration.cc
    pas/feature_predictor.cc
    pas/motion_lead.cc
    pas/pas.cc
    proto_objects/feature_maps.cc
    proto_objects/graph.cc
    proto_objects/pair_tracker.cc
    proto_objects/proto_object_builder.cc
    proto_objects/proto_object_memory.cc
    reaching/arm_kinematics.cc
    reaching/gaze_reach.cc
    reaching/reach_learner.cc
    reaching/reflexes.cc
    saccades/saccade_learner.cc
    saccades/vergence.cc
    scaffolding/first_touch.cc
    scaffolding/force_guidance.cc
    scaffolding/gravity_compensation.cc
    scaffolding/handle_classifier.cc
    scaffolding/reach_controller.cc
  PUBLIC_LIBS ontogeny_body ontogeny_perception ontogeny_core)

add_subdirectory(grasping/tests)
add_subdirectory(handeye/tests)
add_subdirectory(mtrnn/tests)
add_subdirectory(pas/tests)
add_subdirectory(proto_objects/tests)
add_subdirectory(reaching/tests)
add_subdirectory(saccades/tests)
add_subdirectory(scaffolding/tests)
