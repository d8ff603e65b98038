// Developing vision against closed forms: the table's validation, the field mask's area (a disc
// of radius f tan(field / 2), clipped by the image), and the acuity blur's effect on sinusoidal
// gratings below, at and above the stage's cutoff.

#include "perception/developing_vision.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "core/check.h"

namespace ontogeny::perception {
namespace {

using ::testing::HasSubstr;

constexpr double kPi = 3.14159265358979323846;

// The iCub eye camera: 320x240, vertical field 50 deg.
body::CameraIntrinsics icub_camera() {
  body::CameraIntrinsics k;
  k.width = 320;
  k.height = 240;
  k.fy = 120.0 / std::tan(25.0 * kPi / 180.0);
  k.fx = k.fy;
  k.cx = 160;
  k.cy = 120;
  return k;
}

std::string problem_of(std::vector<VisionStage> stages) { return VisionTable::validate(stages); }

TEST(VisionTable, DefaultIsValidAndMonotone) {
  const VisionTable t = VisionTable::infant();
  ASSERT_EQ(t.stages().size(), 10u);
  for (int s = 1; s <= 10; ++s) {
    EXPECT_EQ(t.at(s).stage, s);
    if (s > 1) {
      EXPECT_GT(t.at(s).age_weeks, t.at(s - 1).age_weeks);
      EXPECT_GE(t.at(s).field_deg, t.at(s - 1).field_deg);
      EXPECT_GE(t.at(s).acuity_cpd, t.at(s - 1).acuity_cpd);
    }
  }
  // Literature anchors: ~1 cpd at 1 month, 8-9 cpd at 12 months (developing_vision.cc).
  EXPECT_NEAR(t.at(1).acuity_cpd, 1.0, 0.3);
  EXPECT_NEAR(t.at(10).acuity_cpd, 8.5, 1.0);
}

TEST(VisionTable, StageOutsideOneToTenIsAClearError) {
  const VisionTable t = VisionTable::infant();
  for (int bad : {0, 11, -3}) {
    try {
      t.at(bad);
      FAIL() << "no exception for " << bad;
    } catch (const core::InternalError& e) {
      EXPECT_THAT(e.what(), HasSubstr("vision stage " + std::to_string(bad) + " is outside 1..10"));
    }
  }
  DevelopingVision v(t, icub_camera());
  EXPECT_THROW(v.filter(11), core::InternalError);
  EXPECT_THROW(v.apply(0, body::ImageRGB(320, 240)), core::InternalError);
}

TEST(VisionTable, NonMonotoneTableNamesTheStageAndValue) {
  auto stages = VisionTable::infant().stages();
  stages[4].acuity_cpd = 2.0;  // stage 5 below stage 4's 2.8
  EXPECT_THAT(problem_of(stages), HasSubstr("stage 5 acuity_cpd = 2 is below stage 4's 2.8"));
  EXPECT_THROW(VisionTable{stages}, core::InternalError);
  stages = VisionTable::infant().stages();
  stages[7].field_deg = 10;
  EXPECT_THAT(problem_of(stages), HasSubstr("stage 8 field_deg = 10 is below stage 7's"));
  stages = VisionTable::infant().stages();
  stages[2].age_weeks = 1;
  EXPECT_THAT(problem_of(stages), HasSubstr("stage 3 age_weeks = 1"));
  stages = VisionTable::infant().stages();
  stages[0].acuity_cpd = -1;
  EXPECT_THAT(problem_of(stages), HasSubstr("stage 1 acuity_cpd = -1"));
  stages = VisionTable::infant().stages();
  stages[6].stage = 9;
  EXPECT_THAT(problem_of(stages), HasSubstr("stage 7 is numbered 9"));
  stages.pop_back();
  EXPECT_THAT(problem_of(stages), HasSubstr("expected 10 stages, got 9"));
  // Equal neighbours are monotone (never decreasing).
  stages = VisionTable::infant().stages();
  stages[5].field_deg = stages[4].field_deg;
  EXPECT_EQ(problem_of(stages), "");
}

// Area of the disc of radius r centred on a w x h image, clipped by the image: a closed form
// integrated numerically (an oracle independent of the pixel loop).
double clipped_disc_area(double r, double w, double h) {
  const int n = 200000;
  double area = 0;
  const double x_max = std::min(r, w / 2);
  for (int i = 0; i < n; ++i) {
    const double x = -x_max + (i + 0.5) * (2 * x_max / n);
    area += std::min(2 * std::sqrt(r * r - x * x), h) * (2 * x_max / n);
  }
  return area;
}

TEST(DevelopingVision, FieldMaskAreaMatchesTheClosedForm) {
  const auto k = icub_camera();
  DevelopingVision v(VisionTable::infant(), k);
  for (int stage : {1, 2, 3, 4}) {
    const StageFilter& f = v.filter(stage);
    const double r = k.fx * std::tan(0.5 * f.field_deg * kPi / 180);
    EXPECT_NEAR(f.field_radius_px, r, 1e-9);
    int inside = 0;
    for (auto m : v.field_mask(stage)) inside += m ? 1 : 0;
    const double expected = clipped_disc_area(r, k.width, k.height);
    // Counting pixel centres in a disc errs by much less than the perimeter in pixels.
    EXPECT_NEAR(inside, expected, 0.5 * r) << "stage " << stage << ", radius " << r;
    std::cout << "stage " << stage << ": field " << f.field_deg << " deg, radius " << r << " px, "
              << inside << " px inside (closed form " << expected << ")\n";
  }
  // Stage 10 (180 deg) leaves the whole image.
  int inside = 0;
  for (auto m : v.field_mask(10)) inside += m ? 1 : 0;
  EXPECT_EQ(inside, k.width * k.height);
}

TEST(DevelopingVision, OutsideTheFieldIsBlankedInsideIsKept) {
  const auto k = icub_camera();
  DevelopingVisionOptions o;
  o.outside_value = 7;
  DevelopingVision v(VisionTable::infant(), k, o);
  body::ImageRGB flat(k.width, k.height);
  std::fill(flat.pixels.begin(), flat.pixels.end(), 200);
  const DevelopedImage d = v.apply(1, flat);
  EXPECT_EQ(d.stage, 1);
  EXPECT_EQ(d.image.at(0, 0)[0], 7);             // a corner: outside 30 deg
  EXPECT_EQ(d.image.at(160, 120)[1], 200);       // the centre
  EXPECT_EQ(d.image.at(160 + 60, 120)[2], 200);  // 60 px < 68.9 px radius
  EXPECT_EQ(d.image.at(160 + 75, 120)[2], 7);    // beyond it
  EXPECT_EQ(d.field_mask[120 * k.width + 160], 255);
  EXPECT_EQ(d.field_mask[0], 0);
  // A dropped frame stays empty; a wrong size is an error.
  EXPECT_TRUE(v.apply(1, body::ImageRGB()).image.empty());
  EXPECT_THROW(v.apply(1, body::ImageRGB(160, 120)), core::InternalError);
}

// apply() filters only the field's box; the pixels must be those of the whole image filtered and
// then blanked outside the field (the literal reading), at every stage and both scalings.
TEST(DevelopingVision, FilteringTheFieldsBoxEqualsFilteringTheWholeImage) {
  const auto k = icub_camera();
  body::ImageRGB noise(k.width, k.height);
  std::uint32_t state = 12345;
  for (auto& p : noise.pixels) {
    state = state * 1664525u + 1013904223u;
    p = static_cast<std::uint8_t>(state >> 24);
  }
  int boxed = 0;
  for (const VisionScaling scaling : {VisionScaling::kPhysical, VisionScaling::kRelativeToMature}) {
    DevelopingVisionOptions o;
    o.scaling = scaling;
    o.outside_value = 9;
    const DevelopingVision v(VisionTable::infant(), k, o);
    for (int stage = 1; stage <= kVisionStageCount; ++stage) {
      SCOPED_TRACE("stage " + std::to_string(stage));
      const StageFilter& fl = v.filter(stage);
      const DevelopedImage d = v.apply(stage, noise);
      ASSERT_TRUE(d.field_box.has_value());
      DevelopedImage whole;
      v.apply_to_whole_image(stage, noise, &whole);
      EXPECT_TRUE(d.image.pixels == whole.image.pixels);
      // The box bounds the mask exactly.
      const auto& mask = v.field_mask(stage);
      int x0 = k.width, y0 = k.height, x1 = -1, y1 = -1;
      for (int y = 0; y < k.height; ++y) {
        for (int x = 0; x < k.width; ++x) {
          if (!mask[static_cast<std::size_t>(y) * k.width + x]) continue;
          x0 = std::min(x0, x), x1 = std::max(x1, x), y0 = std::min(y0, y), y1 = std::max(y1, y);
        }
      }
      EXPECT_EQ(d.field_box->x, x0);
      EXPECT_EQ(d.field_box->y, y0);
      EXPECT_EQ(d.field_box->width, x1 - x0 + 1);
      EXPECT_EQ(d.field_box->height, y1 - y0 + 1);
      if (x1 - x0 + 1 < k.width && fl.blur_sigma_px > 0 && fl.blur_sigma_px <= 3.0) ++boxed;
    }
  }
  EXPECT_GE(boxed, 5);  // stages blurred in their box only, a box smaller than the image
}

// A vertical sinusoidal grating of `cycles_per_px`, amplitude 100 around 128, on every channel.
body::ImageRGB grating(const body::CameraIntrinsics& k, double cycles_per_px) {
  body::ImageRGB img(k.width, k.height);
  for (int y = 0; y < k.height; ++y) {
    for (int x = 0; x < k.width; ++x) {
      const auto v = static_cast<std::uint8_t>(
          std::lround(128 + 100 * std::sin(2 * kPi * cycles_per_px * (x + 0.5))));
      std::uint8_t* p = img.at(x, y);
      p[0] = p[1] = p[2] = v;
    }
  }
  return img;
}

// Amplitude of the grating's frequency in the central 41x41 pixels (least-squares sine fit).
double amplitude(const body::ImageRGB& img, double cycles_per_px) {
  double s = 0, c = 0, ss = 0, cc = 0, sc = 0;
  for (int y = img.height / 2 - 20; y <= img.height / 2 + 20; ++y) {
    for (int x = img.width / 2 - 20; x <= img.width / 2 + 20; ++x) {
      const double phase = 2 * kPi * cycles_per_px * (x + 0.5);
      const double v = img.at(x, y)[1] - 128.0;
      s += v * std::sin(phase);
      c += v * std::cos(phase);
      ss += std::sin(phase) * std::sin(phase);
      cc += std::cos(phase) * std::cos(phase);
      sc += std::sin(phase) * std::cos(phase);
    }
  }
  // Solve [ss sc; sc cc] [a; b] = [s; c].
  const double det = ss * cc - sc * sc;
  const double a = (s * cc - c * sc) / det, b = (c * ss - s * sc) / det;
  return std::hypot(a, b);
}

TEST(DevelopingVision, GratingsFinerThanTheAcuityLoseTheirContrast) {
  const auto k = icub_camera();
  DevelopingVision v(VisionTable::infant(), k);
  for (int stage : {1, 2}) {
    const StageFilter& f = v.filter(stage);
    ASSERT_GT(f.blur_sigma_px, 0) << stage;
    const double cutoff = f.cutoff_cycles_per_px;
    EXPECT_NEAR(cutoff, f.acuity_cpd / (k.fx * kPi / 180), 1e-12);
    struct Probe {
      double factor;  // grating frequency / cutoff
      double lo, hi;  // kept contrast: expected 0.1^(factor^2)
    };
    for (const Probe& p : {Probe{0.5, 0.45, 0.7}, Probe{1.0, 0.05, 0.16}, Probe{2.0, 0.0, 0.03}}) {
      const double freq = p.factor * cutoff;
      if (freq >= 0.5) continue;  // beyond Nyquist the grating cannot be drawn
      const double kept = amplitude(v.apply(stage, grating(k, freq)).image, freq) / 100.0;
      std::cout << "stage " << stage << ": grating at " << p.factor << " x cutoff ("
                << freq / (k.fx * kPi / 180) * (k.fx * kPi / 180) << " c/px) keeps " << kept
                << " of its contrast (Gaussian MTF: " << std::pow(0.1, p.factor * p.factor)
                << ")\n";
      EXPECT_GT(kept, p.lo) << "stage " << stage << " factor " << p.factor;
      EXPECT_LT(kept, p.hi) << "stage " << stage << " factor " << p.factor;
    }
  }
  // Stage 10 on this camera: 8.5 cpd is beyond its ~2.2 cpd Nyquist limit; nothing is blurred.
  EXPECT_EQ(v.filter(10).blur_sigma_px, 0.0);
  const auto fine = grating(k, 0.4);
  EXPECT_EQ(v.apply(10, fine).image.pixels, fine.pixels);
}

// Relative scaling blurs the early stages widely (sigma > 3 px), which apply() does on a
// downsampled copy: the grating oracle must hold there as well.
TEST(DevelopingVision, WideBlursKeepTheGaussianTransfer) {
  const auto k = icub_camera();
  DevelopingVisionOptions o;
  o.scaling = VisionScaling::kRelativeToMature;
  DevelopingVision v(VisionTable::infant(), k, o);
  const StageFilter& f = v.filter(1);
  ASSERT_GT(f.blur_sigma_px, 3.0);
  for (double factor : {0.5, 1.0, 1.5}) {
    const double freq = factor * f.cutoff_cycles_per_px;
    const double kept = amplitude(v.apply(1, grating(k, freq)).image, freq) / 100.0;
    const double mtf = std::pow(0.1, factor * factor);
    std::cout << "relative stage 1 (sigma " << f.blur_sigma_px << " px): grating at " << factor
              << " x cutoff keeps " << kept << " (Gaussian MTF: " << mtf << ")\n";
    EXPECT_NEAR(kept, mtf, 0.05) << factor;
  }
}

TEST(DevelopingVision, FiltersImproveWithStage) {
  for (auto scaling : {VisionScaling::kPhysical, VisionScaling::kRelativeToMature}) {
    DevelopingVisionOptions o;
    o.scaling = scaling;
    DevelopingVision v(VisionTable::infant(), icub_camera(), o);
    for (int s = 2; s <= 10; ++s) {
      EXPECT_LE(v.filter(s).blur_sigma_px, v.filter(s - 1).blur_sigma_px) << s;
      EXPECT_GE(v.filter(s).field_radius_px, v.filter(s - 1).field_radius_px) << s;
    }
  }
}

// Relative to maturity: stage 10 is the camera as it is (field = the image diagonal, acuity =
// Nyquist), and every earlier stage is blurred and narrowed in proportion.
TEST(DevelopingVision, RelativeScalingMakesStageTenTheCamera) {
  const auto k = icub_camera();
  DevelopingVisionOptions o;
  o.scaling = VisionScaling::kRelativeToMature;
  DevelopingVision v(VisionTable::infant(), k, o);
  const double diagonal = 2 * std::atan(200.0 / k.fx) * 180 / kPi;
  EXPECT_NEAR(v.filter(10).field_deg, diagonal, 1e-9);
  EXPECT_NEAR(v.filter(10).field_radius_px, 200.0, 1e-6);
  EXPECT_EQ(v.filter(10).blur_sigma_px, 0.0);
  EXPECT_NEAR(v.filter(10).cutoff_cycles_per_px, 0.5, 1e-12);
  EXPECT_NEAR(v.filter(1).cutoff_cycles_per_px, 0.5 * 1.0 / 8.5, 1e-12);
  for (int s = 1; s < 10; ++s) EXPECT_GT(v.filter(s).blur_sigma_px, 0.0) << s;
}

TEST(DevelopingVision, BadOptionsAndCameraAreErrors) {
  DevelopingVisionOptions o;
  o.cutoff_contrast = 1.5;
  EXPECT_THAT(o.validate(), HasSubstr("cutoff_contrast"));
  EXPECT_THROW(DevelopingVision(VisionTable::infant(), icub_camera(), o), core::InternalError);
  EXPECT_THROW(DevelopingVision(VisionTable::infant(), body::CameraIntrinsics{}),
               core::InternalError);
}

}  // namespace
}  // namespace ontogeny::perception
