// Exact JSON numbers and generator states: the pieces a checkpoint is made of.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "core/check.h"
#include "core/exact_json.h"
#include "core/rng_state.h"

namespace ontogeny::core {
namespace {

// A saved generator, restored into another, draws the same numbers from then on.
TEST(RngState, ARestoredGeneratorDrawsWhatTheSavedOneWould) {
  std::mt19937_64 saved(42);
  for (int i = 0; i < 1000; ++i) saved();
  std::mt19937_64 restored(7);
  restore_rng(restored, rng_state(saved));
  EXPECT_EQ(restored, saved);
  for (int i = 0; i < 100; ++i) EXPECT_EQ(restored(), saved());
  EXPECT_EQ(rng_state(restored), rng_state(saved));
}

// A string that is not an engine's state is a failed check and leaves the generator as it was.
TEST(RngState, AMalformedStateIsRefused) {
  std::mt19937_64 rng(3);
  const std::mt19937_64 before = rng;
  EXPECT_THROW(restore_rng(rng, ""), InternalError);
  EXPECT_THROW(restore_rng(rng, "1 2 3"), InternalError);
  EXPECT_THROW(restore_rng(rng, rng_state(rng) + " 5"), InternalError);
  EXPECT_THROW(restore_rng(rng, "x" + rng_state(rng)), InternalError);
  EXPECT_EQ(rng, before);
}

// Finite doubles come back bit for bit through a dump and a parse; non-finite ones as strings.
TEST(ExactJson, DoublesRoundTripBitForBitThroughText) {
  const double values[] = {0.1,
                           -0.0,
                           1.0 / 3.0,
                           5e-324,
                           std::numeric_limits<double>::max(),
                           std::nextafter(1.0, 2.0),
                           std::numeric_limits<double>::infinity(),
                           -std::numeric_limits<double>::infinity()};
  for (double x : values) {
    const double back = exact_double(nlohmann::json::parse(exact_number(x).dump()));
    EXPECT_EQ(std::signbit(back), std::signbit(x));
    EXPECT_EQ(back, x);
  }
  EXPECT_TRUE(std::isnan(exact_double(
      nlohmann::json::parse(exact_number(std::numeric_limits<double>::quiet_NaN()).dump()))));
  const Eigen::Vector3d v(0.1, std::numeric_limits<double>::infinity(), -2.5);
  EXPECT_EQ(Eigen::VectorXd(exact_vector_from_json(exact_vector(v), 3)), Eigen::VectorXd(v));
}

TEST(ExactJson, ValuesOfAnotherKindAreRefused) {
  EXPECT_THROW(exact_double(nlohmann::json()), InternalError);  // nlohmann's null for NaN
  EXPECT_THROW(exact_double("infinity"), InternalError);
  EXPECT_THROW(exact_vector_from_json({1.0, 2.0}, 3), InternalError);
  EXPECT_THROW(exact_vector_from_json(nlohmann::json::object()), InternalError);
  EXPECT_THROW(json_member(nlohmann::json::array(), "x", "test"), InternalError);
  EXPECT_THROW(json_int(1.5, "test"), InternalError);
}

}  // namespace
}  // namespace ontogeny::core
