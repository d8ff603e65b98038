// Every experiment through the conformance kit, with its shortest settings.
#include "experiments/testing/conformance.h"

namespace ontogeny::experiments {
namespace {

ONTOGENY_EXPERIMENT_CONFORMANCE(HandeyeConformance, "handeye",
                                {"handeye.arms=left", "handeye.movements=4", "handeye.test_every=2",
                                 "handeye.test_positions=2", "vm.babble_movements=30",
                                 "vm.refinements=5"});
ONTOGENY_EXPERIMENT_CONFORMANCE(PasHeadConformance, "pas-head",
                                {"exploration.steps=2", "smp.epochs=10", "trfp.trajectories=1",
                                 "trfp.epochs=10", "tracking.seconds=2", "evading.seconds=1"});
ONTOGENY_EXPERIMENT_CONFORMANCE(PasArmConformance, "pas-arm",
                                {"exploration.steps=2", "smp.epochs=10", "reaching.trials=1",
                                 "reaching.wide_trials=1", "reaching.trial_seconds=1"});

// Two stages (9 and 10) of a few fixations each: one stage transition, two stage tests and the
// final test.
ONTOGENY_EXPERIMENT_CONFORMANCE(SaccadesConformance, "saccades",
                                {"lcas.first_stage=9", "lcas.last_stage=10", "lcas.max_fixations=6",
                                 "lcas.window=2", "saccades.progress_window=2",
                                 "test.stage_targets=2", "test.final_targets=2"});

// A coarse gravity scan (63 postures, one cross-validation repeat), one guided and one unguided
// trial of one mug, two novel objects and one autonomous lift: every phase runs (the seed's
// guided lift is touched, so the classifier trains and the table has an entry).
ONTOGENY_EXPERIMENT_CONFORMANCE(ScaffoldingConformance, "scaffolding",
                                {"gravity.step_deg=60", "gravity.repeats=1", "guided.trials=1",
                                 "autonomous.trials=1", "objects.training=mug_medium",
                                 "objects.novel=mug_small,ball"});

// One grasp of each toy, cut short.
ONTOGENY_EXPERIMENT_CONFORMANCE(GraspingConformance, "grasping",
                                {"grasping.grasps_per_toy=1", "grasp.max_seconds=1"});

// Two stages (5 and 6) of a few seconds of hand regard each and one request per toy: every kind
// of movement, a stage transition and the reach requests run.
ONTOGENY_EXPERIMENT_CONFORMANCE(ReachingConformance, "reaching",
                                {"lcas.first_stage=5", "lcas.last_stage=6",
                                 "study.max_hand_regard_s=8", "reaching.requests_per_toy=1",
                                 "reach.max_steps=10"});

// Two late stages (9 and 10) of a few seconds each: hand regard, an object session per toy with
// its reach requests, one recognition trial per toy, a stage transition and a checkpoint.
ONTOGENY_EXPERIMENT_CONFORMANCE(InfantConformance, "infant",
                                {"study.first_stage=9", "study.last_stage=10",
                                 "study.hand_regard_s=6", "study.object_s=4",
                                 "study.trials_per_object=1", "reach.max_steps=10"});

}  // namespace
}  // namespace ontogeny::experiments
