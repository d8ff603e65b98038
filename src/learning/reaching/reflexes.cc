#include "learning/reaching/reflexes.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/check.h"
#include "core/exact_json.h"

namespace ontogeny::learning::reaching {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;
constexpr int kShoulderPitch = 0, kElbow = 3;

double uniform(double lo, double hi, std::mt19937_64& rng) {
  return std::uniform_real_distribution<double>(lo, hi)(rng);
}

}  // namespace

std::string ReflexOptions::validate() const {
  if (!(min_seconds > 0.0 && min_seconds <= max_seconds)) {
    return fmt::format("min_seconds and max_seconds: need 0 < min <= max, found {} and {}",
                       min_seconds, max_seconds);
  }
  if (!(fist_lo >= 0.0 && fist_lo <= fist_hi && fist_hi <= 1.0)) {
    return fmt::format("fist_lo and fist_hi: need 0 <= lo <= hi <= 1, found {} and {}", fist_lo,
                       fist_hi);
  }
  return "";
}

MovementKind draw_movement(const core::ArmMovementMix& row, std::mt19937_64& rng) {
  const double total = row.reflex + row.elbow_locked + row.visual;
  ONTOGENY_CHECK(row.reflex >= 0 && row.elbow_locked >= 0 && row.visual >= 0 && total > 0,
                 "draw_movement: shares {} / {} / {}", row.reflex, row.elbow_locked, row.visual);
  const double u = uniform(0.0, total, rng);
  if (u < row.reflex) return MovementKind::kReflex;
  if (u < row.reflex + row.elbow_locked) return MovementKind::kElbowLocked;
  return MovementKind::kVisual;
}

MovementDeck::MovementDeck(int cards) : cards_(cards) {
  ONTOGENY_CHECK(cards >= 1, "MovementDeck: {} cards", cards);
}

MovementKind MovementDeck::deal(const core::ArmMovementMix& row, std::mt19937_64& rng) {
  const double total = row.reflex + row.elbow_locked + row.visual;
  ONTOGENY_CHECK(row.reflex >= 0 && row.elbow_locked >= 0 && row.visual >= 0 && total > 0,
                 "MovementDeck: shares {} / {} / {}", row.reflex, row.elbow_locked, row.visual);
  const bool new_row = row.reflex != reflex_ || row.elbow_locked != elbow_ || row.visual != visual_;
  if (new_row || deck_.empty()) {
    reflex_ = row.reflex, elbow_ = row.elbow_locked, visual_ = row.visual;
    const int r = static_cast<int>(std::lround(cards_ * row.reflex / total));
    const int e = static_cast<int>(std::lround(cards_ * row.elbow_locked / total));
    deck_.assign(static_cast<std::size_t>(r), MovementKind::kReflex);
    deck_.insert(deck_.end(), static_cast<std::size_t>(e), MovementKind::kElbowLocked);
    deck_.insert(deck_.end(), static_cast<std::size_t>(std::max(0, cards_ - r - e)),
                 MovementKind::kVisual);
    std::shuffle(deck_.begin(), deck_.end(), rng);
  }
  const MovementKind k = deck_.back();
  deck_.pop_back();
  return k;
}

namespace {

// Table II's letters for the kinds, as the deck's JSON writes them.
constexpr const char* kKindLetters[] = {"R", "E", "V"};

MovementKind kind_from_letter(const nlohmann::json& j) {
  for (int k = 0; k < 3 && j.is_string(); ++k) {
    if (j.get_ref<const std::string&>() == kKindLetters[k]) return static_cast<MovementKind>(k);
  }
  ONTOGENY_CHECK(false, "MovementDeck::from_json: a card {}, expected \"R\", \"E\" or \"V\"",
                 j.dump());
  return MovementKind::kReflex;  // not reached
}

}  // namespace

nlohmann::json MovementDeck::to_json() const {
  nlohmann::json deck = nlohmann::json::array();
  for (MovementKind k : deck_) deck.push_back(kKindLetters[static_cast<int>(k)]);
  return {{"cards", cards_},
          {"deck", deck},
          {"row",
           {core::exact_number(reflex_), core::exact_number(elbow_), core::exact_number(visual_)}}};
}

MovementDeck MovementDeck::from_json(const nlohmann::json& j) {
  constexpr const char* kWhat = "MovementDeck::from_json";
  MovementDeck out(core::json_int(core::json_member(j, "cards", kWhat), kWhat));
  const nlohmann::json& deck = core::json_member(j, "deck", kWhat);
  ONTOGENY_CHECK(deck.is_array() && static_cast<int>(deck.size()) <= out.cards_,
                 "{}: a deck of at most {} cards expected, got {}", kWhat, out.cards_,
                 deck.dump().substr(0, 200));
  for (const nlohmann::json& card : deck) out.deck_.push_back(kind_from_letter(card));
  const Eigen::VectorXd row = core::exact_vector_from_json(core::json_member(j, "row", kWhat), 3);
  out.reflex_ = row[0], out.elbow_ = row[1], out.visual_ = row[2];
  return out;
}

Eigen::VectorXd extension_reflex_target(const body::JointGroupInfo& arm, const Eigen::VectorXd& q,
                                        const ReflexOptions& o, std::mt19937_64& rng) {
  ONTOGENY_CHECK(arm.size() == 7 && q.size() == 7,
                 "extension_reflex_target: a 7-joint arm, got {} joints and {} angles", arm.size(),
                 q.size());
  Eigen::VectorXd target = q;
  for (int j = 0; j < 4; ++j) {
    double lo = arm.lower[j], hi = arm.upper[j];
    if (j == kShoulderPitch) hi = 0.5 * (lo + hi);  // forward half: negative raises the arm
    const double outer = o.outer_share * (hi - lo);
    const bool upper_end = uniform(0.0, 1.0, rng) < 0.5;
    target[j] = upper_end ? uniform(hi - outer, hi, rng) : uniform(lo, lo + outer, rng);
  }
  return target;
}

Eigen::VectorXd atnr_target(const body::JointGroupInfo& arm, const Eigen::VectorXd& q,
                            bool face_side, const ReflexOptions& o, std::mt19937_64& rng) {
  ONTOGENY_CHECK(arm.size() == 7 && q.size() == 7, "atnr_target: a 7-joint arm, got {} and {}",
                 arm.size(), q.size());
  Eigen::VectorXd target = q;
  if (face_side) {
    target[kElbow] = uniform(o.extended_elbow_lo, o.extended_elbow_hi, rng) * kDeg;
    target[kShoulderPitch] = uniform(o.extended_pitch_lo, o.extended_pitch_hi, rng) * kDeg;
  } else {
    target[kElbow] = uniform(o.flexed_elbow_lo, o.flexed_elbow_hi, rng) * kDeg;
  }
  return target.cwiseMax(arm.lower).cwiseMin(arm.upper);
}

Eigen::VectorXd minimum_jerk(const Eigen::VectorXd& from, const Eigen::VectorXd& to, double tau) {
  const double t = std::clamp(tau, 0.0, 1.0);
  const double s = t * t * t * (10.0 - 15.0 * t + 6.0 * t * t);
  return from + s * (to - from);
}

void minimum_jerk_move(body::Body& body, const std::string& group, const Eigen::VectorXd& target,
                       double seconds, const HandCycle* hand) {
  const Eigen::VectorXd from = body.joint_positions(group);
  const double dt = body.control_period();
  const int steps = std::max(1, static_cast<int>(std::lround(seconds / dt)));
  for (int k = 1; k <= steps; ++k) {
    body.command_positions(group, minimum_jerk(from, target, static_cast<double>(k) / steps));
    if (hand) body.command_positions(hand->group(), hand->posture((k - 1) * dt));
    body.advance(dt);
  }
}

HandCycle::HandCycle(const body::JointGroupInfo& hand, std::vector<int> grasp_joints,
                     double closure, double seconds)
    : group_(hand.name),
      open_(hand.lower),
      closed_(hand.lower),
      closure_(closure),
      seconds_(seconds) {
  ONTOGENY_CHECK(closure >= 0.0 && closure <= 1.0 && seconds > 0.0,
                 "HandCycle: closure {} (0-1) and seconds {} (> 0)", closure, seconds);
  for (const int j : grasp_joints) {
    ONTOGENY_CHECK(j >= 0 && j < hand.size(), "HandCycle: joint {} of a {}-joint hand", j,
                   hand.size());
    closed_[j] = hand.lower[j] + closure * (hand.upper[j] - hand.lower[j]);
  }
}

Eigen::VectorXd HandCycle::posture(double t) const {
  const double tau = t / seconds_;
  if (tau <= 0.0 || tau >= 1.0) return open_;
  return tau <= 0.5 ? minimum_jerk(open_, closed_, 2.0 * tau)
                    : minimum_jerk(closed_, open_, 2.0 * tau - 1.0);
}

}  // namespace ontogeny::learning::reaching
