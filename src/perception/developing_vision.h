#pragma once
// Developing vision (paper 000, Sec. II-C and Fig. 2): the field of view and the acuity of an
// infant at developmental stages 1-10, applied to a camera image. Outside the stage's field the
// image is blanked; inside, detail finer than the stage's acuity is removed by a Gaussian blur.
//
// Units: degrees of visual angle, cycles per degree (cpd), pixels. The field is a disc centred on
// the optical axis (the fovea): a pixel is inside when the angle between its ray and the axis is
// at most field_deg / 2, i.e. within f tan(field_deg / 2) pixels of the principal point.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "body/image.h"
#include "perception/pixel_box.h"

namespace ontogeny::perception {

// One developmental stage of infant vision.
struct VisionStage {
  int stage = 0;            // 1..10
  double age_weeks = 0.0;   // representative age (documentation and reports)
  double field_deg = 0.0;   // full width of the effective visual field, degrees
  double acuity_cpd = 0.0;  // grating acuity, cycles per degree
};

inline constexpr int kVisionStageCount = 10;

// The ten stages, validated: stages 1..10 in order, ages increasing, field and acuity positive,
// finite and never decreasing from one stage to the next.
class VisionTable {
 public:
  // The default table, from the infant-vision literature (sources in developing_vision.cc).
  static VisionTable infant();
  // A failed check (core::InternalError) with validate()'s message if `stages` is not a valid
  // table; a table from user input is validated first, where it is read.
  explicit VisionTable(std::vector<VisionStage> stages);

  // "" if `stages` is a valid table, else a message naming the stage and the value at fault.
  static std::string validate(const std::vector<VisionStage>& stages);

  // Stage `stage` (1..10); a failed check naming the stage if out of range.
  const VisionStage& at(int stage) const;
  const std::vector<VisionStage>& stages() const { return stages_; }

 private:
  std::vector<VisionStage> stages_;
};

// A failed check (core::InternalError) "vision stage N is outside 1..10" unless 1 <= stage <= 10.
void check_vision_stage(int stage);

// How the infant's degrees map onto the camera.
enum class VisionScaling {
  // Literal: the stage's field and acuity in the camera's own degrees. A 320x240 camera with a
  // 50 deg vertical field resolves at most ~2.2 cpd (Nyquist), so later stages are not limited
  // by acuity, and fields wider than the camera's diagonal leave the whole image.
  kPhysical,
  // Relative to maturity: stage 10's field spans the image diagonal and stage 10's acuity is the
  // camera's Nyquist limit; other stages scale in proportion (what paper 000's Fig. 2 shows: all
  // ten stages differ).
  kRelativeToMature,
};

struct DevelopingVisionOptions {
  VisionScaling scaling = VisionScaling::kPhysical;
  // The Gaussian blur leaves this fraction of a grating's contrast at the acuity limit; finer
  // gratings keep less (a grating twice as fine keeps cutoff_contrast^4). 0.1: "not resolved".
  double cutoff_contrast = 0.1;
  // Value (0-255) of each channel outside the field.
  std::uint8_t outside_value = 0;

  std::string validate() const;  // "" or a message naming the field
};

// What one stage does to images of one camera.
struct StageFilter {
  int stage = 0;
  double field_deg = 0.0;             // effective field on this camera, degrees (after scaling)
  double acuity_cpd = 0.0;            // effective acuity on this camera, cpd (after scaling)
  double field_radius_px = 0.0;       // f tan(field / 2); infinite beyond 180 deg
  double cutoff_cycles_per_px = 0.0;  // acuity / (pixels per degree at the image centre)
  double blur_sigma_px = 0.0;         // 0: the camera already cannot resolve the acuity limit
};

// A camera image as the infant of a stage sees it.
struct DevelopedImage {
  int stage = 0;
  body::ImageRGB image;
  // 255 inside the field, 0 outside; width * height bytes, row-major (detectors use it to ignore
  // the field's rim).
  std::vector<std::uint8_t> field_mask;
  // The field mask's bounding box (width 0: the field holds no pixel). Set by apply(), which
  // leaves every pixel outside the field at one value, so that the detectors need look only
  // within this box and a margin; unset (an image made by hand), they look at the whole image.
  std::optional<PixelBox> field_box;
};

// Applies the stages of a table to images of one camera (fixed intrinsics). The field masks for
// all ten stages are made once, in the constructor. apply() is const and thread-compatible.
class DevelopingVision {
 public:
  // A failed check (core::InternalError) if the options are invalid or the intrinsics are not
  // positive.
  DevelopingVision(VisionTable table, const body::CameraIntrinsics& camera,
                   DevelopingVisionOptions options = {});

  const VisionTable& table() const { return table_; }
  const body::CameraIntrinsics& camera() const { return camera_; }
  // A failed check for a stage outside 1..10.
  const StageFilter& filter(int stage) const;
  const std::vector<std::uint8_t>& field_mask(int stage) const;

  // `in` as stage `stage` sees it, into `out` (its buffers are reused). A failed
  // check (core::InternalError) for a stage outside 1..10 or an image whose size is not the
  // camera's; an empty image (a dropped frame) gives an empty out->image.
  void apply(int stage, const body::ImageRGB& in, DevelopedImage* out) const;
  DevelopedImage apply(int stage, const body::ImageRGB& in) const;
  // The reference for tests: the whole image filtered, then blanked outside the field (apply()
  // filters only the field's box, and must give the same pixels).
  void apply_to_whole_image(int stage, const body::ImageRGB& in, DevelopedImage* out) const;

 private:
  VisionTable table_;
  body::CameraIntrinsics camera_;
  DevelopingVisionOptions options_;
  std::vector<StageFilter> filters_;
  std::vector<std::vector<std::uint8_t>> masks_;
  std::vector<PixelBox> boxes_;  // each mask's bounding box

  void develop(int stage, const body::ImageRGB& in, bool whole_image, DevelopedImage* out) const;
};

}  // namespace ontogeny::perception
