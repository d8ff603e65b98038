#include "learning/recognition/recogniser.h"

#include <fmt/format.h>

#include <cmath>
#include <limits>

#include "core/check.h"

namespace ontogeny::learning::recognition {
namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

// |g - meanGrippersInPerc(p)|, infinite where p has no grasps or is the hand's alone.
double posture_diff(double g, int p, const PostureMemory& postures,
                    const proto_objects::ProtoObjectMemory& memory) {
  if (memory.at(p).hand_only()) return kInfinity;
  const auto mean = postures.mean_closure(p);
  return mean ? std::abs(g - *mean) : kInfinity;
}

}  // namespace

std::string RecognitionOptions::validate() const {
  if (!(ambiguity > 0.0 && ambiguity <= 1.0)) {
    return fmt::format("RecognitionOptions: ambiguity must be in (0, 1], got {}", ambiguity);
  }
  return "";
}

bool ambiguity(double c_po_1, double c_po_2, double threshold) {
  ONTOGENY_CHECK(c_po_1 > 0.0 && c_po_2 >= 0.0 && c_po_2 <= c_po_1,
                 "ambiguity: expected cPO_1 > 0 and 0 <= cPO_2 <= cPO_1, got {} and {}", c_po_1,
                 c_po_2);
  return c_po_2 / c_po_1 >= threshold - kAmbiguityTolerance;
}

std::vector<Candidate> recognition_candidates(const proto_objects::ProtoObjectMemory& memory,
                                              const std::vector<proto_objects::FeatureId>& features,
                                              bool hand_there) {
  std::vector<Candidate> out;
  for (const Candidate& c : memory.candidates(features)) {
    if (!hand_there && memory.at(c.po).hand_associated()) continue;
    out.push_back(c);
  }
  return out;
}

std::optional<VisualGuess> visual_guess(const std::vector<Candidate>& candidates,
                                        const RecognitionOptions& options) {
  const std::string problem = options.validate();
  ONTOGENY_CHECK(problem.empty(), "{}", problem);
  if (candidates.empty()) return std::nullopt;
  for (std::size_t i = 1; i < candidates.size(); ++i) {
    ONTOGENY_CHECK(candidates[i].confidence() <= candidates[i - 1].confidence(),
                   "visual_guess: candidates must be sorted by confidence, descending");
  }
  VisualGuess v;
  v.po = candidates[0].po;
  v.confidence = candidates[0].confidence();
  v.candidates = static_cast<int>(candidates.size());
  if (candidates.size() >= 2) {
    v.runner_up = candidates[1].po;
    v.runner_up_confidence = candidates[1].confidence();
    v.ratio = v.runner_up_confidence / v.confidence;
    v.ambiguous = ambiguity(v.confidence, v.runner_up_confidence, options.ambiguity);
    v.certainty = 1.0 - v.ratio;
  }
  return v;
}

PostureMatch match_posture(double g, int p1, int p2, const PostureMemory& postures,
                           const proto_objects::ProtoObjectMemory& memory, TieRule tie) {
  PostureMatch m;
  m.diff1 = posture_diff(g, p1, postures, memory);
  m.diff2 = posture_diff(g, p2, postures, memory);
  m.informative = m.diff1 != m.diff2;
  if (m.informative) {
    m.po = m.diff1 < m.diff2 ? p1 : p2;
  } else {
    m.po = tie == TieRule::kFirstCandidate ? p1 : p2;
  }
  return m;
}

const char* resolution_name(Resolution r) {
  switch (r) {
    case Resolution::kVisual:
      return "visual";
    case Resolution::kGuess:
      return "guess";
    case Resolution::kGrasp:
      return "grasp";
  }
  return "?";
}

Recognition recognise_by_sight(const VisualGuess& guess) {
  return {guess.po, guess.ambiguous ? Resolution::kGuess : Resolution::kVisual, std::nullopt};
}

Recognition recognise_with_grasp(const VisualGuess& guess, double g, const PostureMemory& postures,
                                 const proto_objects::ProtoObjectMemory& memory,
                                 const RecognitionOptions& options) {
  if (!guess.ambiguous) return recognise_by_sight(guess);
  const PostureMatch m =
      match_posture(g, guess.po, guess.runner_up, postures, memory, options.posture_tie);
  return {m.po, m.informative ? Resolution::kGrasp : Resolution::kGuess, m};
}

}  // namespace ontogeny::learning::recognition
