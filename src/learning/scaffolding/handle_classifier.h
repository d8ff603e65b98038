#pragma once
// Graspable-part detection by distance histograms (paper 003, Sec. II-D, eq. 2) and the lookup
// table that picks a stored reach-grasp-lift trajectory for a new object placement (Sec. III-C).
//
// Each voxel of an object is described by the distances to the object's other voxels that lie
// within delta: the set ||x, O||_delta. On a surface (a mug's body, a box, a ball) the number of
// neighbours grows with the area of a disc, so the distances pile up near delta; along a thin
// part (a handle) it grows with the length of a curve, so they spread evenly. After guided lifts,
// the voxels the fingers touched first (H) and the rest of the object (B) give
//
//   p_H ~ hist(Omega_H1 u ... u Omega_HN),   p_B ~ hist(Omega_B1 u ... u Omega_BN)      (eq. 2)
//
// over s = distance / delta in [0, 1), pooled over the N interactions, and a voxel v of a new
// object is a handle voxel when its own histogram p_v is nearer to p_H than to p_B under the
// cumulative-distribution test:  max_s |F_H(s) - F_v(s)| < max_s |F_B(s) - F_v(s)|.
// (By default p_v pools the counts of the voxels within delta of v; see pool_radius.)
//
// Two readings of the paper, stated here because they change results:
//  - The printed Omega_H = {||h_i, B||_delta} and Omega_B = {||b_i, H||_delta} pair every handle
//    voxel with every body voxel both times, so p_H and p_B would be one and the same histogram.
//    We use the object's voxels as the neighbours, Omega_H = {||h_i, O||_delta : h_i in H} and
//    Omega_B = {||b_i, O||_delta : b_i in B} with O = H u B, which is what the paper's intuition
//    ("distances from the neighboring voxels that make up the object") and its test-time
//    p_v = hist(||v, O||_delta) describe. A voxel's distance to itself is left out.
//  - The printed test compares max_s (F_H - F_v) with max_s (F_B - F_v) without absolute values.
//    Both maxima are >= 0 (the CDFs agree at s = 0), so a voxel whose F_v lies above F_B
//    everywhere, the handle-like case, would always be called body. The default takes the
//    absolute value (the Kolmogorov-Smirnov distance); CdfTest::kSignedAsPrinted keeps the
//    printed form for comparison.
//
// The "voxels" are any 3D points: the paper writes "three dimensional points (i.e. voxels)".
// Experiment `scaffolding` gives it the perceived range points themselves and scores cubes of
// voxelize(); cube centres work too (classifier.on_points=false there), on a coarser grid.
//
// Frames and units: points in metres in any one frame (the robot frame, as perception delivers
// them); the classifier is invariant to rotations and translations of a cloud.

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

namespace ontogeny::learning::scaffolding {

using Points = std::vector<Eigen::Vector3d>;

// --- voxels -----------------------------------------------------------------------------------

// Points binned into cubes of `size` metres with a corner at the origin.
struct VoxelCloud {
  Points centres;             // one per occupied voxel: the cube's centre
  std::vector<int> voxel_of;  // for each input point, the index of its voxel in `centres`
  double size = 0.0;
};
// Voxels are ordered by their integer (x, y, z) cell, x slowest, so a cloud gives the same voxels
// in the same order whatever the order of its points. A size that is not positive or a non-finite
// point is a failed check (core::InternalError).
VoxelCloud voxelize(const Points& points, double size);

// A voxel label from point labels: a voxel is marked when at least one of its points is.
// A `point_marked` without one entry per point is a failed check (core::InternalError).
std::vector<bool> voxel_labels(const VoxelCloud& voxels, const std::vector<bool>& point_marked);

// --- the classifier ---------------------------------------------------------------------------

enum class CdfTest {
  kKolmogorovSmirnov,  // max_s |F_H - F_v| < max_s |F_B - F_v| (default; see above)
  kSignedAsPrinted,    // max_s (F_H - F_v) < max_s (F_B - F_v), the paper's formula as printed
};

struct HandleClassifierOptions {
  // Neighbourhood radius delta, metres. Not given in the paper. The test tells a curve from a
  // surface only where delta is well above the handle's thickness and below the body's size:
  // 2 cm suits 8 mm mug handles on 8 cm mugs at 5 mm voxels (measured on synthetic mugs in
  // handle_classifier_test.cc; 12 mm thick handles are found far less well at any delta).
  double delta = 0.02;
  int bins = 10;  // histogram bins over s in [0, 1)
  // A voxel needs this many neighbours within delta for a histogram worth testing; sparser
  // voxels (isolated noise) are called body.
  int min_neighbours = 5;
  CdfTest test = CdfTest::kKolmogorovSmirnov;
  // 0: each voxel's own histogram p_v, exactly as in the paper. > 0: the counts of the voxels
  // within this radius (metres) are pooled into p_v before the test. The paper notes that the
  // distribution "changes smoothly as one moves smoothly on the surface"; pooling averages out
  // the sampling noise of single voxels, which otherwise calls many body voxels handle
  // (precision about 0.6 instead of 0.95 on the synthetic mugs). One delta by default: on the
  // perceived range views (about 1 cm depth noise) a voxel's own ~40 distances scatter its CDF
  // by more than p_H and p_B differ; measured on the held-out seeds 11-15 of `scaffolding`
  // (median precision on the training mugs 0.42 at 1 cm, 0.78 at 2 cm; recall 0.63, 0.57).
  double pool_radius = 0.02;
  std::string validate() const;  // "" or a message naming the field
};

// One guided interaction: the object's voxels and which of them the fingers touched first.
struct LabelledObject {
  Points voxels;
  std::vector<bool> handle;  // one per voxel
  // Empty, or one per voxel: voxels whose neighbourhood the view cut off
  // (perception/neighbourhood_truncation.h). Their distances are no evidence of the part's shape
  // and join neither p_H nor p_B; they still count as the other voxels' neighbours.
  std::vector<bool> truncated = {};
};

// Per-voxel outcome on a new object.
struct VoxelDecision {
  bool handle = false;
  bool barred = false;     // its neighbourhood was cut off: body, untested
  int neighbours = 0;      // within delta, itself excluded
  double to_handle = 0.0;  // the test's distance to p_H
  double to_body = 0.0;    // the test's distance to p_B
};

// Learner state: pooled distance counts for p_H and p_B, and each interaction's own histograms
// (Fig. 4 b, c). add_interaction() changes it; everything else is const.
class HandleClassifier {
 public:
  // Options that fail validate() are a failed check (core::InternalError) with its message.
  explicit HandleClassifier(HandleClassifierOptions options = {});

  // Adds Omega_H and Omega_B of one interaction (eq. 2). Labels that do not match the voxels are a
  // failed check (core::InternalError). An interaction without handle (or without body) voxels adds
  // only to the other histogram.
  void add_interaction(const LabelledObject& object);

  // True once both p_H and p_B have at least one distance.
  bool trained() const;
  int interactions() const { return static_cast<int>(interaction_handle_.size()); }

  // Normalised histograms (shares summing to 1; all zero while empty), `bins` entries each.
  std::vector<double> p_handle() const;
  std::vector<double> p_body() const;
  // Interaction i's own normalised handle and body histograms.
  const std::vector<double>& interaction_handle_histogram(int i) const;
  const std::vector<double>& interaction_body_histogram(int i) const;

  // p_{v} for voxel `index` of `voxels`, normalised (all zero if it has no neighbours); the
  // voxel's own histogram, without pooling.
  std::vector<double> voxel_histogram(const Points& voxels, int index) const;

  // Labels every voxel of an object. `truncated` (empty, or one per voxel) bars voxels whose
  // neighbourhood the view cut off: they are called body, and their counts join no pooled p_v.
  // Not trained(), or a `truncated` of another size, is a failed check (core::InternalError).
  std::vector<VoxelDecision> classify(const Points& voxels,
                                      const std::vector<bool>& truncated = {}) const;
  // The same, labels only.
  std::vector<bool> handle_labels(const Points& voxels,
                                  const std::vector<bool>& truncated = {}) const;

  const HandleClassifierOptions& options() const { return options_; }

 private:
  HandleClassifierOptions options_;
  std::vector<double> handle_counts_, body_counts_;
  std::vector<std::vector<double>> interaction_handle_, interaction_body_;
};

// Distance histograms (raw counts, `bins` over [0, delta)) of every voxel of `voxels` against
// the others, itself excluded: row i is ||voxels[i], voxels||_delta binned. A spatial hash keeps
// this near-linear in the number of voxels.
std::vector<std::vector<int>> neighbour_distance_counts(const Points& voxels, double delta,
                                                        int bins);

// --- scoring ----------------------------------------------------------------------------------

struct LabelScore {
  int true_positive = 0, false_positive = 0, false_negative = 0, true_negative = 0;
  double precision() const;  // tp / (tp + fp); 1 when nothing was called handle
  double recall() const;     // tp / (tp + fn); 1 when there is nothing to find
  // Share of all voxels called handle that are not: fp / (all voxels); for objects without a
  // handle, the false_handle_fraction of issue 4.
  double false_fraction() const;
};
// Two lists of different lengths are a failed check (core::InternalError).
LabelScore score_labels(const std::vector<bool>& predicted, const std::vector<bool>& truth);

// --- regions and the lookup table -------------------------------------------------------------

// Groups the marked voxels into regions: two marked voxels join when they are within `link`
// metres. Regions are listed largest first (ties: by their first voxel index), each as voxel
// indices in increasing order.
std::vector<std::vector<int>> marked_regions(const Points& voxels, const std::vector<bool>& marked,
                                             double link);

// Where the largest marked region lies relative to the object: centroid of the region minus
// centroid of all voxels (Sec. III-C); nullopt when nothing is marked.
std::optional<Eigen::Vector3d> largest_region_offset(const Points& voxels,
                                                     const std::vector<bool>& marked, double link);

// The arm's recorded joint trajectory of one guided lift: set-points at a fixed period.
struct ArmTrajectory {
  double period = 0.0;             // s between set-points
  std::vector<Eigen::VectorXd> q;  // rad, one per set-point
};

enum class LookupKey {
  // Euclidean distance between relative positions (the paper's lookup).
  kRelativePosition,
  // Difference of the offsets' azimuths about the z axis, wrapped to [0, pi]: the placement's
  // orientation on the table, whatever the object's size (z up, as in the robot frame).
  kAzimuth,
};

struct LookupMatch {
  int index = -1;         // into the table's entries
  double distance = 0.0;  // metres (kRelativePosition) or radians (kAzimuth)
};

// Lookup table of guided experience: the largest touch region's offset from the object centre in
// one column, the arm trajectory that lifted the object in the other.
class GraspLookupTable {
 public:
  explicit GraspLookupTable(LookupKey key = LookupKey::kRelativePosition) : key_(key) {}
  // A non-finite offset is a failed check (core::InternalError).
  void add(const Eigen::Vector3d& offset, ArmTrajectory trajectory);
  // The entry nearest to `offset` (first one on ties); nullopt when the table is empty.
  std::optional<LookupMatch> nearest(const Eigen::Vector3d& offset) const;
  int size() const { return static_cast<int>(offsets_.size()); }
  const Eigen::Vector3d& offset(int i) const { return offsets_.at(static_cast<std::size_t>(i)); }
  const ArmTrajectory& trajectory(int i) const {
    return trajectories_.at(static_cast<std::size_t>(i));
  }
  LookupKey key() const { return key_; }

 private:
  LookupKey key_;
  std::vector<Eigen::Vector3d> offsets_;
  std::vector<ArmTrajectory> trajectories_;
};

// |a - b| wrapped into [0, pi], radians.
double angle_between_azimuths(double a, double b);

}  // namespace ontogeny::learning::scaffolding
