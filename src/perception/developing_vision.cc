#include "perception/developing_vision.h"

#include <cmath>
#include <limits>
#include <opencv2/imgproc.hpp>
#include <sstream>

#include "core/check.h"
#include "core/profile.h"
#include "perception/opencv_threads.h"

namespace ontogeny::perception {

namespace {
// Above this blur (pixels), apply() blurs a downsampled copy (same result within a few percent
// of contrast, several times faster; the grating tests hold either way).
constexpr double kDownsampledBlurSigma = 3.0;
}  // namespace

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDegPerRad = 180.0 / kPi;

std::string number(double x) {
  std::ostringstream s;
  s << x;
  return s.str();
}

// The bounding box of a mask's set pixels (width 0 if none).
PixelBox bounding_box(const std::vector<std::uint8_t>& mask, int width, int height) {
  const cv::Rect r =
      cv::boundingRect(cv::Mat(height, width, CV_8UC1, const_cast<std::uint8_t*>(mask.data())));
  return {r.x, r.y, r.width, r.height};
}

// The half-width of the kernel cv::GaussianBlur makes for 8-bit images and `sigma` (its size is
// 2 round(3 sigma) + 1, made odd).
int blur_kernel_radius(double sigma) { return (cvRound(sigma * 3 * 2 + 1) | 1) / 2; }

// Sets every pixel of `image` outside `box` to `v` (a row at a time).
void fill_outside(cv::Mat& image, const cv::Rect& box, std::uint8_t v) {
  const cv::Scalar value(v, v, v);
  image(cv::Rect(0, 0, image.cols, box.y)).setTo(value);
  image(cv::Rect(0, box.y + box.height, image.cols, image.rows - box.y - box.height)).setTo(value);
  image(cv::Rect(0, box.y, box.x, box.height)).setTo(value);
  image(cv::Rect(box.x + box.width, box.y, image.cols - box.x - box.width, box.height))
      .setTo(value);
}

}  // namespace

// The default table. Stage ages follow paper 000: its Table II dates stages 1-7 (1-7 weeks, 8-9,
// 10-11, 12-13, 14-15, 16-17, 18+); we take the middle of each and extend the last three stages to
// 6, 9 and 12 months. The paper's vision timeline cites the literature ([9]-[14]) without numbers,
// so the values are ours, rounded from the published age norms:
//
// Acuity (grating acuity, cycles per degree, binocular preferential looking):
//   Dobson & Teller (1978), "Visual acuity in human infants: a review and comparison of
//     behavioral and electrophysiological studies", Vision Research 18:1469-1483: about 1 cpd at
//     1 month, 2 cpd at 2 months, 3 cpd at 3 months, 5-6 cpd at 6 months.
//   Courage & Adams (1990), "Visual acuity assessment from birth to three years using the acuity
//     card procedure", Optometry and Vision Science 67:713-718 (Teller Acuity Cards), and
//     Mayer et al. (1995), "Monocular acuity norms for the Teller Acuity Cards between ages one
//     month and four years", Investigative Ophthalmology & Visual Science 36:671-685: roughly
//     one octave from 1 to 4 months, 5-6 cpd at 6 months, 6-7 cpd at 9 months, 8-9 cpd at
//     12 months (adults 30+ cpd).
// Field (full horizontal width of the effective binocular visual field, degrees):
//   Tronick (1972), "Stimulus control and the growth of the infant's effective visual field",
//     Perception & Psychophysics 11:373-376: the field in which a peripheral target draws a
//     look widens from about 15 deg either side at 2 weeks to about 40 deg at 10 weeks.
//   Mohn & van Hof-van Duin (1986), "Development of the binocular and monocular visual fields of
//     human infants during the first year of life", Clinical Vision Sciences 1:51-64 (arc
//     perimetry): the field keeps widening through the first year, near adult extent (~180 deg
//     binocular horizontal) by 12 months.
// Both columns never decrease (VisionTable checks it).
VisionTable VisionTable::infant() {
  return VisionTable({
      {1, 4.0, 30.0, 1.0},
      {2, 8.5, 45.0, 1.8},
      {3, 10.5, 60.0, 2.3},
      {4, 12.5, 70.0, 2.8},
      {5, 14.5, 80.0, 3.2},
      {6, 16.5, 90.0, 3.6},
      {7, 20.0, 105.0, 4.2},
      {8, 26.0, 125.0, 5.5},
      {9, 39.0, 150.0, 6.8},
      {10, 52.0, 180.0, 8.5},
  });
}

VisionTable::VisionTable(std::vector<VisionStage> stages) : stages_(std::move(stages)) {
  // A table from the config is validated where it is read (a ConfigError naming the keys).
  const std::string problem = validate(stages_);
  ONTOGENY_CHECK(problem.empty(), "{}", problem);
}

std::string VisionTable::validate(const std::vector<VisionStage>& stages) {
  if (static_cast<int>(stages.size()) != kVisionStageCount) {
    return "vision table: expected " + std::to_string(kVisionStageCount) + " stages, got " +
           std::to_string(stages.size());
  }
  for (int i = 0; i < kVisionStageCount; ++i) {
    const VisionStage& s = stages[i];
    const std::string name = "vision table: stage " + std::to_string(i + 1);
    if (s.stage != i + 1) {
      return name + " is numbered " + std::to_string(s.stage) + "; stages must be 1..10 in order";
    }
    if (!(std::isfinite(s.field_deg) && s.field_deg > 0 && s.field_deg <= 360)) {
      return name + " field_deg = " + number(s.field_deg) + "; expected 0 < field_deg <= 360";
    }
    if (!(std::isfinite(s.acuity_cpd) && s.acuity_cpd > 0)) {
      return name + " acuity_cpd = " + number(s.acuity_cpd) + "; expected a positive number";
    }
    if (!std::isfinite(s.age_weeks) || s.age_weeks < 0) {
      return name + " age_weeks = " + number(s.age_weeks) + "; expected a number >= 0";
    }
    if (i == 0) continue;
    const VisionStage& p = stages[i - 1];
    const std::string prev = " stage " + std::to_string(i) + "'s ";
    if (!(s.age_weeks > p.age_weeks)) {
      return name + " age_weeks = " + number(s.age_weeks) + " is not after" + prev +
             number(p.age_weeks) + "; the table must be in age order";
    }
    if (s.field_deg < p.field_deg) {
      return name + " field_deg = " + number(s.field_deg) + " is below" + prev +
             number(p.field_deg) + "; vision must not get worse from one stage to the next";
    }
    if (s.acuity_cpd < p.acuity_cpd) {
      return name + " acuity_cpd = " + number(s.acuity_cpd) + " is below" + prev +
             number(p.acuity_cpd) + "; vision must not get worse from one stage to the next";
    }
  }
  return "";
}

void check_vision_stage(int stage) {
  ONTOGENY_CHECK(stage >= 1 && stage <= kVisionStageCount, "vision stage {} is outside 1..{}",
                 stage, kVisionStageCount);
}

const VisionStage& VisionTable::at(int stage) const {
  check_vision_stage(stage);
  return stages_[stage - 1];
}

std::string DevelopingVisionOptions::validate() const {
  if (!(cutoff_contrast > 0 && cutoff_contrast < 1)) {
    return "developing vision: cutoff_contrast = " + number(cutoff_contrast) +
           "; expected 0 < cutoff_contrast < 1";
  }
  return "";
}

DevelopingVision::DevelopingVision(VisionTable table, const body::CameraIntrinsics& camera,
                                   DevelopingVisionOptions options)
    : table_(std::move(table)), camera_(camera), options_(options) {
  opencv_in_calling_thread();
  const std::string problem = options_.validate();
  ONTOGENY_CHECK(problem.empty(), "{}", problem);
  ONTOGENY_CHECK(camera.width > 0 && camera.height > 0 && camera.fx > 0 && camera.fy > 0,
                 "developing vision: camera intrinsics must be positive (got {}x{}, fx {}, fy {})",
                 camera.width, camera.height, number(camera.fx), number(camera.fy));
  // Pixels per degree at the image centre, the camera's Nyquist acuity and its half-diagonal.
  const double f = 0.5 * (camera.fx + camera.fy);
  const double px_per_deg = f / kDegPerRad;
  const double nyquist_cpd = 0.5 * px_per_deg;
  const double diagonal_deg =
      2 * kDegPerRad * std::atan(std::hypot(camera.width / 2.0, camera.height / 2.0) / f);
  const VisionStage& mature = table_.at(kVisionStageCount);
  // Gaussian MTF exp(-2 pi^2 sigma^2 c^2) = cutoff_contrast at the cutoff c (cycles per pixel).
  const double sigma_times_cutoff =
      std::sqrt(-std::log(options_.cutoff_contrast) / (2 * kPi * kPi));

  for (const VisionStage& s : table_.stages()) {
    StageFilter fl;
    fl.stage = s.stage;
    if (options_.scaling == VisionScaling::kRelativeToMature) {
      fl.field_deg = s.field_deg * diagonal_deg / mature.field_deg;
      fl.acuity_cpd = s.acuity_cpd * nyquist_cpd / mature.acuity_cpd;
    } else {
      fl.field_deg = s.field_deg;
      fl.acuity_cpd = s.acuity_cpd;
    }
    fl.field_radius_px = fl.field_deg >= 180 ? std::numeric_limits<double>::infinity()
                                             : f * std::tan(0.5 * fl.field_deg / kDegPerRad);
    fl.cutoff_cycles_per_px = fl.acuity_cpd / px_per_deg;
    // At or beyond Nyquist (with rounding slack) the camera itself is the limit: no blur.
    fl.blur_sigma_px =
        fl.cutoff_cycles_per_px >= 0.5 - 1e-9 ? 0.0 : sigma_times_cutoff / fl.cutoff_cycles_per_px;
    filters_.push_back(fl);

    // Field mask: pixel centres whose ray is within field / 2 of the optical axis.
    std::vector<std::uint8_t> mask(static_cast<std::size_t>(camera.width) * camera.height, 255);
    if (fl.field_deg < 180) {
      const double tan_half = std::tan(0.5 * fl.field_deg / kDegPerRad);
      for (int y = 0; y < camera.height; ++y) {
        const double dy = (y + 0.5 - camera.cy) / camera.fy;
        for (int x = 0; x < camera.width; ++x) {
          const double dx = (x + 0.5 - camera.cx) / camera.fx;
          if (std::hypot(dx, dy) > tan_half) {
            mask[static_cast<std::size_t>(y) * camera.width + x] = 0;
          }
        }
      }
    }
    boxes_.push_back(bounding_box(mask, camera.width, camera.height));
    masks_.push_back(std::move(mask));
  }
}

const StageFilter& DevelopingVision::filter(int stage) const {
  check_vision_stage(stage);
  return filters_[stage - 1];
}

const std::vector<std::uint8_t>& DevelopingVision::field_mask(int stage) const {
  check_vision_stage(stage);
  return masks_[stage - 1];
}

void DevelopingVision::apply(int stage, const body::ImageRGB& in, DevelopedImage* out) const {
  develop(stage, in, false, out);
}

void DevelopingVision::apply_to_whole_image(int stage, const body::ImageRGB& in,
                                            DevelopedImage* out) const {
  develop(stage, in, true, out);
}

void DevelopingVision::develop(int stage, const body::ImageRGB& in, bool whole_image,
                               DevelopedImage* out) const {
  const core::ProfileScope scope(core::ProfileSection::kImageConversion);
  check_vision_stage(stage);
  out->stage = stage;
  out->field_mask = masks_[stage - 1];
  if (in.empty()) {
    out->image = body::ImageRGB();
    return;
  }
  ONTOGENY_CHECK(in.width == camera_.width && in.height == camera_.height &&
                     in.pixels.size() == static_cast<std::size_t>(in.width) * in.height * 3,
                 "developing vision: image is {}x{}, the camera's is {}x{}", in.width, in.height,
                 camera_.width, camera_.height);
  const StageFilter& fl = filters_[stage - 1];
  out->image.width = in.width;
  out->image.height = in.height;
  out->image.pixels.resize(in.pixels.size());
  // The const_cast is safe: OpenCV only reads through `src`.
  const cv::Mat src(in.height, in.width, CV_8UC3, const_cast<std::uint8_t*>(in.pixels.data()));
  cv::Mat dst(in.height, in.width, CV_8UC3, out->image.pixels.data());
  const PixelBox& b = boxes_[stage - 1];
  const cv::Rect box =
      whole_image ? cv::Rect(0, 0, in.width, in.height) : cv::Rect(b.x, b.y, b.width, b.height);
  out->field_box = b;
  // Acuity: remove detail finer than the stage's cutoff. Where the blur is not downsampled, only
  // the field's box and the kernel's reach are filtered, and the box's pixels are those of the
  // whole image filtered (a test checks it against apply_to_whole_image).
  if (fl.blur_sigma_px > kDownsampledBlurSigma) {
    // A wide blur is cheaper on a smaller image: area-downsample by k (a box of width k), blur
    // there, upsample bilinearly (a triangle of width 2k); the two add about k^2 / 4 to the
    // variance, taken off the blur so the whole keeps the stage's sigma.
    const int k = std::min(4, static_cast<int>(fl.blur_sigma_px / 1.5));
    const double sigma_small = std::sqrt(fl.blur_sigma_px * fl.blur_sigma_px - k * k / 4.0) / k;
    cv::Mat small;
    cv::resize(src, small, cv::Size((in.width + k - 1) / k, (in.height + k - 1) / k), 0, 0,
               cv::INTER_AREA);
    cv::GaussianBlur(small, small, cv::Size(0, 0), sigma_small, sigma_small, cv::BORDER_REFLECT);
    cv::resize(small, dst, dst.size(), 0, 0, cv::INTER_LINEAR);
  } else if (box.empty()) {
    // Nothing is inside the field; the blanking below covers the image.
  } else if (fl.blur_sigma_px > 0) {
    // The box and the kernel's reach, blurred on its own (BORDER_ISOLATED: OpenCV's bit-exact
    // fixed-point blur takes no sub-image otherwise); within the box the pixels are those of the
    // whole image blurred, and the reach beyond it is blanked below.
    const int reach = blur_kernel_radius(fl.blur_sigma_px) + 1;
    const cv::Rect region =
        cv::Rect(box.x - reach, box.y - reach, box.width + 2 * reach, box.height + 2 * reach) &
        cv::Rect(0, 0, in.width, in.height);
    cv::Mat blurred = dst(region);
    cv::GaussianBlur(src(region), blurred, cv::Size(0, 0), fl.blur_sigma_px, fl.blur_sigma_px,
                     cv::BORDER_REFLECT | cv::BORDER_ISOLATED);
  } else {
    src(box).copyTo(dst(box));
  }
  // Field: blank what lies outside.
  if (!std::isinf(fl.field_radius_px)) {
    const std::uint8_t v = options_.outside_value;
    if (box.empty()) {
      dst.setTo(cv::Scalar(v, v, v));
      return;
    }
    fill_outside(dst, box, v);
    const std::vector<std::uint8_t>& mask = masks_[stage - 1];
    for (int y = box.y; y < box.y + box.height; ++y) {
      const std::uint8_t* m = mask.data() + static_cast<std::size_t>(y) * in.width;
      std::uint8_t* px = dst.ptr<std::uint8_t>(y);
      for (int x = box.x; x < box.x + box.width; ++x) {
        if (!m[x]) px[3 * x] = px[3 * x + 1] = px[3 * x + 2] = v;
      }
    }
  }
}

DevelopedImage DevelopingVision::apply(int stage, const body::ImageRGB& in) const {
  DevelopedImage out;
  apply(stage, in, &out);
  return out;
}

}  // namespace ontogeny::perception
