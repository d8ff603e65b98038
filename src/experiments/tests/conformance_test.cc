// Every experiment through the conformance kit, with its shortest settings.
#include "experiments/testing/conformance.h"

namespace ontogeny::experiments {
namespace {

ONTOGENY_EXPERIMENT_CONFORMANCE(HandeyeConformance, "handeye",
                                {"handeye.arms=left", "handeye.movements=4",
                                 "handeye.test_every=2", "handeye.test_positions=2",
                                 "vm.babble_movements=30", "vm.refinements=5"});

}  // namespace
}  // namespace ontogeny::experiments
