#pragma once
// Multimodal recognition (paper 000 Sec. III, Fig. 5, eq. 5, Alg. 3; ../shared/specs/
// paper000-rest.md §4.12): a visual guess among the proto-objects that match what is seen, and,
// when it is ambiguous, a grasp whose hand posture is matched against the postures remembered
// per proto-object.
//
// Candidates [P "the list of PO candidates ... as well as a confidence level"; R]: every PO that
// shares a feature with the observed graph (N^c > 0), its confidence cPO = M (eq. 4, the only
// per-PO value the paper defines), by cPO descending (ties: the lower id); POs associated with
// the hand are left out unless the hand is where the graph is (hand_association.h).
//
// Eq. 5 [P]: ambiguous iff there are two or more candidates and cPO_2 / cPO_1 >= 0.8 (inclusive).
// One candidate (or one PO in memory) is suggested without ambiguity. The guess's certainty [O]
// is 1 - cPO_2 / cPO_1 (1 with one candidate): 0 when the two best are equally good.
//
// Alg. 3 [P; R repair]: diff_x = |g - meanGrippersInPerc(p_x)| for the two best candidates, with
// g the grasp's closure (%); a candidate with no remembered grasp, or associated only with the
// hand ("if p not hand"), has diff = infinity and so never wins. The smaller diff wins. On a tie
// (both infinite, or equal) the paper's return is undefined (cp_x unset) or p2 (diff1 < diff2
// fails): TieRule::kFirstCandidate [R, default] answers p1, TieRule::kLiteral answers p2; either
// way the grasp was uninformative and the answer counts as a guess.

#include <optional>
#include <string>
#include <vector>

#include "learning/proto_objects/proto_object_memory.h"
#include "learning/recognition/posture_memory.h"

namespace ontogeny::learning::recognition {

using proto_objects::Candidate;

enum class TieRule { kFirstCandidate, kLiteral };

struct RecognitionOptions {
  double ambiguity = 0.8;  // [P] eq. 5 and Table III
  TieRule posture_tie = TieRule::kFirstCandidate;
  std::string validate() const;  // "" or a message naming the field
};

// Ratios within this of the threshold count as reaching it (0.4 / 0.5 is 0.8 only to rounding).
inline constexpr double kAmbiguityTolerance = 1e-12;

// Eq. 5: whether cPO_2 / cPO_1 >= threshold. Needs cPO_1 > 0 and 0 <= cPO_2 <= cPO_1 (the two
// best, sorted); otherwise a failed check (core::InternalError).
bool ambiguity(double c_po_1, double c_po_2, double threshold = 0.8);

// The candidates for an observed graph's features (see above). `hand_there`: the hand is where
// the graph is seen, so hand-associated POs may answer.
std::vector<Candidate> recognition_candidates(const proto_objects::ProtoObjectMemory& memory,
                                              const std::vector<proto_objects::FeatureId>& features,
                                              bool hand_there);

struct VisualGuess {
  int po = -1;              // p1, the answer if nothing else is done
  double confidence = 0.0;  // cPO_1
  int runner_up = -1;       // p2; -1 with one candidate
  double runner_up_confidence = 0.0;
  double ratio = 0.0;  // cPO_2 / cPO_1 (0 with one candidate)
  bool ambiguous = false;
  double certainty = 1.0;  // 1 - ratio
  int candidates = 0;
};

// Eq. 5 on sorted candidates (as recognition_candidates gives them; unsorted is a failed
// check); nullopt with none ("nothing recognised").
std::optional<VisualGuess> visual_guess(const std::vector<Candidate>& candidates,
                                        const RecognitionOptions& options = {});

struct PostureMatch {
  int po = -1;               // the answer
  double diff1 = 0.0;        // |g - mean closure of p1|, or infinity
  double diff2 = 0.0;        // the same for p2
  bool informative = false;  // diff1 != diff2: the grasp decided
};

// Alg. 3 for candidates p1 and p2 with grasp closure g (%). Unknown POs are a failed check.
PostureMatch match_posture(double g, int p1, int p2, const PostureMemory& postures,
                           const proto_objects::ProtoObjectMemory& memory,
                           TieRule tie = TieRule::kFirstCandidate);

// How an answer came about (Fig. 11's colours): a confident visual decision (black), an
// educated guess under ambiguity (yellow), ambiguity resolved by reach and grasp (green).
enum class Resolution { kVisual, kGuess, kGrasp };
const char* resolution_name(Resolution r);  // "visual", "guess", "grasp"

struct Recognition {
  int po = -1;
  Resolution how = Resolution::kVisual;
  std::optional<PostureMatch> posture;  // when a grasp was matched
};

// The answer without a grasp: p1, visual if not ambiguous, else an educated guess.
Recognition recognise_by_sight(const VisualGuess& guess);
// The answer after a held grasp of closure g: not ambiguous stays visual; else Alg. 3 between
// p1 and p2, a grasp resolution if informative, else an educated guess (the tie rule's answer).
Recognition recognise_with_grasp(const VisualGuess& guess, double g, const PostureMemory& postures,
                                 const proto_objects::ProtoObjectMemory& memory,
                                 const RecognitionOptions& options = {});

}  // namespace ontogeny::learning::recognition
