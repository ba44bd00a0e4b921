#pragma once
// Golden-frame comparison (issue 6): how many pixels differ noticeably, the
// largest difference, and SSIM (Wang, Bovik, Sheikh, Simoncelli 2004) on luma
// with an 11x11 Gaussian window, sigma 1.5, K1 = 0.01, K2 = 0.03, L = 255,
// averaged over the windows that fit inside the picture. OpenCV's contrib
// quality module is not installed (DESIGN §6 is wrong there), so SSIM is
// computed here with core/imgproc.

#include <optional>
#include <string>

#include "core/error.h"
#include "render/image.h"

namespace eugene::render {

struct CompareThresholds {
  double pixel_tolerance = 4.0 / 255.0;  // a pixel "differs" above this in any channel [0, 1]
  double max_differing = 0.01;           // fail above this fraction of differing pixels
  double max_difference = 26.0 / 255.0;  // fail when any channel of any pixel differs more [0, 1]
  double min_ssim = 0.99;                // fail below
};

struct CompareResult {
  double differing = 0.0;       // fraction of pixels differing by more than pixel_tolerance
  double max_difference = 0.0;  // largest channel difference [0, 1]
  double ssim = 1.0;            // mean SSIM of luma, 1 for identical pictures
  bool pass = true;
  std::string reason;  // why it failed ("; "-separated), empty on pass
};

// kBadInput when the sizes differ.
core::Result<CompareResult> compare_images(const Image& a, const Image& b,
                                           const CompareThresholds& thresholds = {});

// Per pixel the largest channel difference, amplified 8x and drawn in red over
// a faded grey copy of `a`, so small differences show.
Image diff_image(const Image& a, const Image& b);

// SSIM of two equal-sized pictures' luma (Rec. 601 weights) [-1, 1].
double ssim(const Image& a, const Image& b);

}  // namespace eugene::render
