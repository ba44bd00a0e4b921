#include "render/image_compare.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

namespace eugene::render {
namespace {

constexpr int kWindow = 11;  // [px] side of the Gaussian window

// Luma in double precision; Rec. 601 weights as in Wang et al.'s reference code.
cv::Mat luma(const Image& image) {
  cv::Mat out(image.height, image.width, CV_64F);
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) {
      const std::uint8_t* p = image.at(x, y);
      out.at<double>(y, x) = 0.299 * p[0] + 0.587 * p[1] + 0.114 * p[2];
    }
  return out;
}

// Gaussian-weighted local mean over the windows fully inside the picture
// ("valid" filtering, as the reference implementation's filter2(..., 'valid')).
cv::Mat local_mean(const cv::Mat& image, const cv::Mat& kernel) {
  cv::Mat full;
  cv::filter2D(image, full, CV_64F, kernel, cv::Point(-1, -1), 0.0, cv::BORDER_CONSTANT);
  const int rx = kernel.cols / 2, ry = kernel.rows / 2;
  return full(cv::Rect(rx, ry, image.cols - 2 * rx, image.rows - 2 * ry)).clone();
}

}  // namespace

double ssim(const Image& a, const Image& b) {
  constexpr double kSigma = 1.5, kC1 = (0.01 * 255) * (0.01 * 255), kC2 = (0.03 * 255) * (0.03 * 255);
  const cv::Mat x = luma(a), y = luma(b);
  // Pictures smaller than a window: the largest odd window that fits.
  const auto window = [](int size) { return std::min(kWindow, size % 2 == 1 ? size : size - 1); };
  const cv::Mat gx = cv::getGaussianKernel(window(a.width), kSigma, CV_64F);
  const cv::Mat gy = cv::getGaussianKernel(window(a.height), kSigma, CV_64F);
  const cv::Mat kernel = gy * gx.t();
  const cv::Mat mx = local_mean(x, kernel), my = local_mean(y, kernel);
  const cv::Mat sxx = local_mean(x.mul(x), kernel) - mx.mul(mx);
  const cv::Mat syy = local_mean(y.mul(y), kernel) - my.mul(my);
  const cv::Mat sxy = local_mean(x.mul(y), kernel) - mx.mul(my);
  const cv::Mat numerator = (2.0 * mx.mul(my) + kC1).mul(2.0 * sxy + kC2);
  const cv::Mat denominator = (mx.mul(mx) + my.mul(my) + kC1).mul(sxx + syy + kC2);
  cv::Mat map;
  cv::divide(numerator, denominator, map);
  return cv::mean(map)[0];
}

core::Result<CompareResult> compare_images(const Image& a, const Image& b,
                                           const CompareThresholds& thresholds) {
  if (a.width != b.width || a.height != b.height || a.width <= 0 || a.height <= 0)
    return core::fail(core::ErrorCode::kBadInput,
                      "pictures differ in size: " + std::to_string(a.width) + "x" + std::to_string(a.height) +
                          " vs " + std::to_string(b.width) + "x" + std::to_string(b.height));
  CompareResult result;
  const int tolerance = static_cast<int>(std::floor(thresholds.pixel_tolerance * 255.0 + 1e-9));
  std::size_t differing = 0;
  int largest = 0;
  for (std::size_t i = 0; i < a.rgb.size(); i += 3) {
    int d = 0;
    for (std::size_t c = 0; c < 3; ++c) d = std::max(d, std::abs(int{a.rgb[i + c]} - int{b.rgb[i + c]}));
    largest = std::max(largest, d);
    if (d > tolerance) ++differing;
  }
  result.differing = static_cast<double>(differing) / (static_cast<double>(a.width) * a.height);
  result.max_difference = largest / 255.0;
  result.ssim = a == b ? 1.0 : ssim(a, b);
  char text[160];
  const auto add_reason = [&](const char* what) {
    if (!result.reason.empty()) result.reason += "; ";
    result.reason += what;
  };
  if (result.differing > thresholds.max_differing) {
    std::snprintf(text, sizeof text, "%.3f %% of pixels differ by more than %d/255 (limit %.3f %%)",
                  100.0 * result.differing, tolerance, 100.0 * thresholds.max_differing);
    add_reason(text);
  }
  if (result.max_difference > thresholds.max_difference + 1e-12) {
    std::snprintf(text, sizeof text, "a pixel differs by %d/255 (limit %.0f/255)", largest,
                  thresholds.max_difference * 255.0);
    add_reason(text);
  }
  if (result.ssim < thresholds.min_ssim) {
    std::snprintf(text, sizeof text, "SSIM %.5f below %.5f", result.ssim, thresholds.min_ssim);
    add_reason(text);
  }
  result.pass = result.reason.empty();
  return result;
}

Image diff_image(const Image& a, const Image& b) {
  Image out(a.width, a.height);
  for (int y = 0; y < a.height; ++y)
    for (int x = 0; x < a.width; ++x) {
      const std::uint8_t *p = a.at(x, y), *q = b.at(x, y);
      int d = 0;
      for (int c = 0; c < 3; ++c) d = std::max(d, std::abs(int{p[c]} - int{q[c]}));
      const int grey = 160 + (0.299 * p[0] + 0.587 * p[1] + 0.114 * p[2]) * 95.0 / 255.0;
      const int red = std::min(255, 8 * d);
      std::uint8_t* o = out.at(x, y);
      o[0] = static_cast<std::uint8_t>(d > 0 ? std::max(grey, red) : grey);
      o[1] = static_cast<std::uint8_t>(d > 0 ? grey * (255 - red) / 255 : grey);
      o[2] = static_cast<std::uint8_t>(d > 0 ? grey * (255 - red) / 255 : grey);
    }
  return out;
}

}  // namespace eugene::render
