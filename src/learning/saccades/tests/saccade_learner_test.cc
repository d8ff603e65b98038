#include "learning/saccades/saccade_learner.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <random>

#include "core/check.h"
#include "core/stage_controller.h"
#include "learning/saccades/tests/fake_head.h"

namespace ontogeny::learning::saccades {
namespace {

using testing::FakeHead;
using ::testing::HasSubstr;

TargetLocator locator(const FakeHead& head) {
  return [&head]() -> std::optional<RetinaTarget> {
    const auto px = head.target_pixel();
    if (!px) return std::nullopt;
    return RetinaTarget{*px, FakeHead::kWidth, FakeHead::kHeight};
  };
}

// A target at a random place inside the learner's field of view, 0.4 to 1.2 m away.
void present(FakeHead& head, const SaccadeLearner& learner, std::mt19937_64& rng) {
  const Eigen::Vector2d half = 0.5 * learner.field_of_view();
  std::uniform_real_distribution<double> ux(-half.x(), half.x()), uy(-half.y(), half.y()),
      depth(0.4, 1.2);
  const Eigen::Vector2d centre(FakeHead::kWidth / 2.0, FakeHead::kHeight / 2.0);
  head.place_target_at(centre + Eigen::Vector2d(ux(rng), uy(rng)), depth(rng));
}

// A random head posture: eyes anywhere in range, neck within 20 degrees of straight ahead.
void random_posture(FakeHead& head, std::mt19937_64& rng) {
  const auto& eyes = head.joint_group("eyes");
  std::uniform_real_distribution<double> u(0.0, 1.0), neck(-0.35, 0.35);
  Eigen::VectorXd e = head.joint_positions("eyes");
  for (int j = 0; j < 2; ++j) e[j] = eyes.lower[j] + u(rng) * (eyes.upper[j] - eyes.lower[j]);
  head.command_positions("eyes", e);
  head.command_positions("neck", Eigen::Vector3d(neck(rng), 0.0, neck(rng)));
  head.advance(1.0);
}

// Babbling and learning: `trials` targets, each fixated from a random posture.
void learn(FakeHead& head, SaccadeLearner& learner, int trials, std::mt19937_64& rng,
           const std::function<void()>& after_each = {}) {
  for (int t = 0; t < trials; ++t) {
    if (t % 5 == 0) random_posture(head, rng);
    present(head, learner, rng);
    learner.fixate(locator(head), rng);
    if (after_each) after_each();
  }
}

struct Score {
  double median_first_error = 0.0;  // px after one saccade
  double within_two = 0.0;          // share fixated within two saccades
  double neck_share = 0.0;          // share of first saccades that used the neck
};

// Frozen maps: from random postures, one saccade to a random target (its error), then, from the
// same posture, a full fixation.
Score score(FakeHead& head, SaccadeLearner& learner, int trials, std::mt19937_64& rng) {
  learner.set_online_learning(false);
  std::vector<double> errors;
  int good = 0, neck = 0;
  for (int t = 0; t < trials; ++t) {
    random_posture(head, rng);
    const Eigen::VectorXd eyes = head.joint_positions("eyes"),
                          neck_q = head.joint_positions("neck");
    present(head, learner, rng);
    const SaccadeResult s = learner.saccade(locator(head));
    errors.push_back(s.made && !s.lost ? s.after.norm() : s.before.norm());
    if (s.neck_used) ++neck;
    head.command_positions("eyes", eyes);
    head.command_positions("neck", neck_q);
    head.advance(1.5);
    std::mt19937_64 unused(0);
    const Fixation f = learner.fixate(locator(head), unused);
    if (f.fixated && f.saccades <= 2) ++good;
  }
  learner.set_online_learning(true);
  std::sort(errors.begin(), errors.end());
  return {errors[errors.size() / 2], static_cast<double>(good) / trials,
          static_cast<double>(neck) / trials};
}

TEST(SaccadeLearner, BabblingReducesTheOneSaccadeErrorAndFixatesWithinTwo) {
  FakeHead head;
  SaccadeLearner learner(head, {});
  std::mt19937_64 rng(17);
  const Score before = score(head, learner, 60, rng);
  EXPECT_EQ(learner.retina_field_count(), 0);
  EXPECT_LE(before.within_two, 0.05);  // only targets that happen to start in the fovea
  learn(head, learner, 1000, rng);
  const Score after = score(head, learner, 200, rng);
  const SaccadeMeasures m = learner.measures();
  std::printf(
      "saccades: one-saccade error %.1f -> %.1f px, within two %.3f, neck in %.2f of saccades; "
      "fields retina %d eye %d neck %d, links %d\n",
      before.median_first_error, after.median_first_error, after.within_two, after.neck_share,
      m.retina_fields, m.eye_fields, m.neck_fields, m.links);
  EXPECT_GT(before.median_first_error, 40.0);
  EXPECT_LT(after.median_first_error, 8.0);
  EXPECT_GE(after.within_two, 0.95);
  EXPECT_GT(after.neck_share, 0.0);  // some targets lie beyond the eyes' range
  EXPECT_GT(m.eye_fields, 0);
  EXPECT_GT(m.neck_fields, 0);
  EXPECT_GT(m.links, 0);
}

TEST(SaccadeLearner, AWiderFieldOfViewGrowsMoreFields) {
  auto fields_after = [](double fov_w, double fov_h, std::vector<int>* learned) {
    FakeHead head;
    SaccadeLearner learner(head, {});
    learner.set_field_of_view(fov_w, fov_h);
    std::mt19937_64 rng(5);
    learn(head, learner, 250, rng);
    if (learned) {
      for (int i = 0; i < learner.retina_eye_map().capacity(); ++i) {
        if (learner.retina_eye_map().field(i).learned) learned->push_back(i);
      }
    }
    return learner.measures();
  };
  std::vector<int> narrow_fields;
  const SaccadeMeasures narrow = fields_after(80, 60, &narrow_fields);
  const SaccadeMeasures wide = fields_after(320, 240, nullptr);
  std::printf("fields at 80x60: retina %d eye %d; at 320x240: retina %d eye %d\n",
              narrow.retina_fields, narrow.eye_fields, wide.retina_fields, wide.eye_fields);
  EXPECT_GT(wide.retina_fields, narrow.retina_fields + 20);
  EXPECT_GT(wide.eye_fields, narrow.eye_fields);
  // Only fields inside the field of view were created.
  FakeHead head;
  SaccadeLearner probe(head, {});
  for (int i : narrow_fields) {
    const Eigen::VectorXd c = probe.retina_eye_map().field(i).centre;
    EXPECT_LE(std::abs(c[0]), 40.0);
    EXPECT_LE(std::abs(c[1]), 30.0);
  }
}

TEST(SaccadeLearner, MapsGrowAsVisionDevelops) {
  FakeHead head;
  SaccadeLearner learner(head, {});
  std::mt19937_64 rng(8);
  learner.set_field_of_view(100, 75);
  EXPECT_LT(learner.retina_fields_in_view(), learner.retina_eye_map().capacity() / 2);
  learn(head, learner, 200, rng);
  const int early = learner.retina_field_count();
  learner.set_field_of_view(320, 240);
  learn(head, learner, 200, rng);
  const int late = learner.retina_field_count();
  EXPECT_GT(late, early + 20);
}

TEST(SaccadeLearner, SameSeedSameMaps) {
  auto run = [] {
    FakeHead head;
    SaccadeLearner learner(head, {});
    std::mt19937_64 rng(23);
    learn(head, learner, 80, rng);
    std::vector<double> values;
    for (const core::Field& f : learner.retina_eye_map().fields()) {
      if (f.learned) values.insert(values.end(), f.motor.data(), f.motor.data() + f.motor.size());
    }
    return std::make_pair(values, learner.measures().median_first_error_px);
  };
  const auto a = run();
  const auto b = run();
  ASSERT_FALSE(a.first.empty());
  EXPECT_EQ(a.first, b.first);  // bit for bit
  EXPECT_EQ(a.second, b.second);
}

TEST(SaccadeLearner, LockedNeckStaysStill) {
  FakeHead head;
  SaccadeLearner learner(head, {});
  learner.set_locked_joints({"neck_pitch", "neck_yaw"});
  std::mt19937_64 rng(2);
  const Eigen::VectorXd neck0 = head.joint_positions("neck");
  for (int t = 0; t < 40; ++t) {
    present(head, learner, rng);
    learner.fixate(locator(head), rng);
  }
  EXPECT_EQ(head.joint_positions("neck"), neck0);
  EXPECT_EQ(learner.measures().neck_fields, 0);
}

TEST(SaccadeLearner, BadInputIsAClearError) {
  FakeHead head;
  auto error_of = [&](SaccadeOptions o) -> std::string {
    try {
      SaccadeLearner l(head, o);
    } catch (const std::exception& e) {  // a failed check, or the Body's UnknownNameError
      return e.what();
    }
    return "";
  };
  SaccadeOptions o;
  o.eye_tilt_joint = "eye_tilt";
  EXPECT_THAT(error_of(o), HasSubstr("group 'eyes' has no joint 'eye_tilt' (it has: eyes_tilt, "
                                     "eyes_version, eyes_vergence)"));
  o = {};
  o.neck_group = "head";
  EXPECT_THAT(error_of(o), HasSubstr("no group head"));
  // A bad option: validate() names it, and the learner refuses it (a caller's bug).
  o = {};
  EXPECT_EQ(o.validate(), "");
  o.fovea_radius_px = 0;
  EXPECT_THAT(o.validate(), HasSubstr("fovea_radius_px must be > 0, got 0"));
  EXPECT_THROW({ SaccadeLearner l(head, o); }, core::InternalError);
  SaccadeLearner learner(head, {});
  EXPECT_THROW(learner.set_field_of_view(400, 240), core::InternalError);
  EXPECT_THROW(learner.set_field_of_view(0, 10), core::InternalError);
  // A target out of view is an outcome, not an error.
  std::mt19937_64 rng(1);
  const Fixation f = learner.fixate([] { return std::optional<RetinaTarget>(); }, rng);
  EXPECT_TRUE(f.lost);
  EXPECT_FALSE(f.fixated);
}

TEST(SaccadeLearner, RetinaCoordinatesAreReferencePixelsFromTheCentre) {
  FakeHead head;
  const SaccadeLearner learner(head, {});
  EXPECT_EQ(learner.to_retina({{160, 120}, 320, 240}), Eigen::Vector2d(0, 0));
  EXPECT_EQ(learner.to_retina({{0, 0}, 320, 240}), Eigen::Vector2d(-160, -120));
  EXPECT_EQ(learner.to_retina({{640, 120}, 640, 480}), Eigen::Vector2d(160, -60));
}

TEST(SaccadeLearner, TheRimGetsASaccadeExtrapolatedFromTheLearnedFields) {
  // Learned at a narrow field of view, then shown targets at the rim of the whole image, where no
  // field is learned: with extrapolation a learned saccade brings them near the centre; without
  // it there is no learned saccade there (babbling would follow).
  auto rim_errors = [](int min_fields) {
    FakeHead head;
    SaccadeOptions o;
    o.extrapolate_min_fields = min_fields;
    SaccadeLearner learner(head, o);
    learner.set_field_of_view(160, 120);
    std::mt19937_64 rng(31);
    learn(head, learner, 300, rng);
    learner.set_field_of_view(320, 240);
    learner.set_online_learning(false);
    std::uniform_real_distribution<double> ux(120.0, 155.0), uy(-80.0, 80.0), depth(0.4, 1.2);
    std::vector<double> ratios;
    int made = 0;
    for (int t = 0; t < 30; ++t) {
      learner.rest();
      const double side = t % 2 == 0 ? 1.0 : -1.0;
      const Eigen::Vector2d centre(FakeHead::kWidth / 2.0, FakeHead::kHeight / 2.0);
      head.place_target_at(centre + Eigen::Vector2d(side * ux(rng), uy(rng)), depth(rng));
      const SaccadeResult s = learner.saccade(locator(head));
      if (!s.made || s.lost) continue;
      ++made;
      EXPECT_TRUE(s.learned);
      ratios.push_back(s.after.norm() / s.before.norm());
    }
    std::sort(ratios.begin(), ratios.end());
    return std::make_pair(made, ratios.empty() ? 1.0 : ratios[ratios.size() / 2]);
  };
  const auto [made, ratio] = rim_errors(3);
  const auto [made_without, ratio_without] = rim_errors(0);
  std::printf("rim: %d of 30 learned saccades, median error ratio %.3f; without extrapolation %d\n",
              made, ratio, made_without);
  EXPECT_EQ(made, 30);
  EXPECT_LT(ratio, 0.15);  // the rim's gain is a little below the centre's (tan), so not exact
  EXPECT_LT(made_without, 10);
}

TEST(SaccadeLearner, EyesAtALimitAreRecentredByTheNeck) {
  // The eyes rest just inside one of their limits and the target lies a little beyond it: the
  // eyes cannot make the saccade, the neck must. The neck takes the whole shift and more, so that
  // the eyes end back inside their range by the margin, where their own map corrects the neck's
  // error. A neck that took only the shift would leave the eyes at the limit and the target where
  // the neck's map put it.
  FakeHead head;
  SaccadeLearner learner(head, {});
  std::mt19937_64 rng(23);
  learn(head, learner, 1000, rng);
  learner.set_online_learning(false);
  const auto& eyes = head.joint_group("eyes");
  std::uniform_real_distribution<double> neck(-0.2, 0.2), offset(8.0, 40.0), jitter(-5.0, 5.0),
      depth(0.5, 1.0);
  const Eigen::Vector2d centre(FakeHead::kWidth / 2.0, FakeHead::kHeight / 2.0);
  constexpr int kTrials = 40;
  int good = 0;
  std::vector<double> room;  // the eyes' distance from the limit they started at, at the end
  for (int t = 0; t < kTrials; ++t) {
    const int axis = t % 2;  // tilt, version (the eye group's order)
    const bool lower = (t / 2) % 2 == 0;
    const double limit = lower ? eyes.lower[axis] : eyes.upper[axis];
    const double inwards = lower ? 1.0 : -1.0;
    head.command_positions("neck", Eigen::Vector3d(neck(rng), 0.0, neck(rng)));
    Eigen::VectorXd e = 0.5 * (eyes.lower + eyes.upper);
    e[2] = head.joint_positions("eyes")[2];
    e[axis] = limit + 0.005 * inwards;
    head.command_positions("eyes", e);
    head.advance(2.0);
    // Where the scene goes when the eyes move inwards: a target that far along that way needs the
    // eyes to move outwards, past their limit.
    const double d = depth(rng);
    head.place_target_at(centre, d);
    Eigen::VectorXd in = e;
    in[axis] += 0.02 * inwards;
    head.command_positions("eyes", in);
    head.advance(1.0);
    const Eigen::Vector2d outwards = (*head.target_pixel() - centre).normalized();
    head.command_positions("eyes", e);
    head.advance(1.0);
    const Eigen::Vector2d across(-outwards.y(), outwards.x());
    head.place_target_at(centre + offset(rng) * outwards + jitter(rng) * across, d);
    std::mt19937_64 unused(0);
    const Fixation f = learner.fixate(locator(head), unused);
    if (f.fixated && f.saccades <= 2) ++good;
    room.push_back(std::abs(head.joint_positions("eyes")[axis] - limit));
  }
  std::sort(room.begin(), room.end());
  const double median_room = room[room.size() / 2];
  std::printf("eyes at a limit: %d of %d fixated within two saccades; eyes end %.3f rad inside\n",
              good, kTrials, median_room);
  EXPECT_GE(good, 36);
  EXPECT_GT(median_room, 0.05);  // the margin is 0.15 rad; the neck's error takes some of it
}

TEST(SaccadeLearner, StageControllerAdvancesWhenSaccadesSaturate) {
  // LCAS over three vision stages: each widens the field of view; the learner's rolling error is
  // its progress measure. Once it stops improving, the next stage begins.
  const std::vector<Eigen::Vector2d> fov = {{100, 75}, {200, 150}, {320, 240}};
  core::StageController lcas({{1, {}, 1}, {2, {}, 1}, {3, {}, 1}});
  lcas.watch("saccades", {40, 0.5});
  FakeHead head;
  SaccadeLearner learner(head, {});
  learner.set_field_of_view(fov[0].x(), fov[0].y());
  lcas.on_transition([&](const core::StageTransition&, const core::Constraints& c) {
    const Eigen::Vector2d& f = fov[static_cast<std::size_t>(c.vision_stage - 1)];
    learner.set_field_of_view(f.x(), f.y());
    learner.reset_measures();  // the new stage's progress starts from its own baseline
  });
  std::mt19937_64 rng(4);
  std::int64_t step = 0;
  std::vector<int> fields_at_transition;
  learn(head, learner, 1500, rng, [&] {
    ++step;
    if (!learner.progress_ready()) return;
    if (lcas.report("saccades", learner.progress_measure(), head.time(), step)) {
      fields_at_transition.push_back(learner.retina_field_count());
    }
  });
  ASSERT_EQ(lcas.transitions().size(), 2u);
  EXPECT_EQ(lcas.stage(), 3);
  for (const core::StageTransition& t : lcas.transitions()) {
    std::printf("stage %d -> %d at step %lld: %s (%s)\n", t.from, t.to,
                static_cast<long long>(t.step), t.lifted.c_str(), t.reason.c_str());
    EXPECT_EQ(t.learner, "saccades");
    EXPECT_THAT(t.reason, HasSubstr("saccades saturated"));
    EXPECT_GT(t.step, 30 + 40);  // a full progress window, then a saturation window
  }
  EXPECT_EQ(learner.field_of_view(), fov[2]);
  EXPECT_GT(fields_at_transition[1], fields_at_transition[0]);
}

// A learner restored from another's maps continues exactly as it would have: after 150 learning
// fixations on one head, a fresh learner on a copy of the head, given the maps, makes the same 60
// further fixations as the first, to the bit, and ends with the same maps. A fresh learner given
// no maps (the check that the test can fail) does not.
TEST(SaccadeLearnerCheckpoint, ARestoredLearnerFixatesAsTheSavedOne) {
  FakeHead head;
  SaccadeLearner saved(head, {});
  std::mt19937_64 rng(23);
  learn(head, saved, 150, rng);
  const nlohmann::json maps = nlohmann::json::parse(saved.maps_to_json().dump());
  FakeHead head_restored = head, head_fresh = head;
  std::mt19937_64 rng_restored = rng, rng_fresh = rng;
  SaccadeLearner restored(head_restored, {}), fresh(head_fresh, {});
  restored.restore_maps(maps);
  const auto trace = [](FakeHead& h, SaccadeLearner& l, std::mt19937_64& r) {
    std::vector<double> out;
    for (int t = 0; t < 60; ++t) {
      if (t % 5 == 0) random_posture(h, r);
      present(h, l, r);
      const Fixation f = l.fixate(locator(h), r);
      out.push_back(f.saccades);
      out.push_back(f.first_error_px);
    }
    return out;
  };
  const std::vector<double> expected = trace(head, saved, rng);
  EXPECT_EQ(trace(head_restored, restored, rng_restored), expected);
  EXPECT_EQ(restored.maps_to_json(), saved.maps_to_json());
  EXPECT_NE(trace(head_fresh, fresh, rng_fresh), expected);
  nlohmann::json bad = maps;
  bad["eye"]["fields"].erase(0);
  EXPECT_THROW(fresh.restore_maps(bad), core::InternalError);
}

}  // namespace
}  // namespace ontogeny::learning::saccades
