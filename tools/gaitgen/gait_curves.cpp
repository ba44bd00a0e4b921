#include "tools/gaitgen/gait_curves.h"

#include <cmath>

namespace eugene::gaitgen {

namespace {

constexpr double kTwoPi = 6.28318530717958647692;

// Mean curves at 0, 5, ..., 95 % of the cycle [deg] (sources in the header),
// entered by hand through the published curves' landmarks; not yet checked
// against the tables (assets/motion/README.md).
constexpr std::array<double, 20> kHipFlexion = {30,  28, 24, 19, 14, 9,  5,  1,  -3, -7,
                                                -10, -9, -4, 4,  13, 21, 27, 31, 32, 31};
constexpr std::array<double, 20> kKneeFlexion = {4,  12, 17, 18, 16, 12, 8,  6,  5,  7,
                                                 12, 22, 36, 51, 60, 61, 53, 35, 17, 5};
constexpr std::array<double, 20> kAnkleDorsiflexion = {0, -5, -3,  1,   4,   6,  8, 9, 10, 10,
                                                       8, 1,  -12, -17, -10, -3, 0, 1, 1,  0};
constexpr std::array<double, 20> kHipAdduction = {3, 6,  8,  8,  7,  6,  5,  4, 3, 2,
                                                  0, -3, -6, -7, -6, -4, -2, 0, 1, 2};

}  // namespace

double FourierCurve::operator()(double phase) const {
  double value = a0;
  for (int k = 1; k <= kHarmonics; ++k) {
    const double x = kTwoPi * k * phase;
    value += a[k - 1] * std::cos(x) + b[k - 1] * std::sin(x);
  }
  return value;
}

template <std::size_t N>
FourierCurve fit_curve(const std::array<double, N>& samples) {
  static_assert(N > 2 * kHarmonics, "too few samples for the harmonics");
  FourierCurve curve;
  for (std::size_t i = 0; i < N; ++i) curve.a0 += samples[i] / N;
  for (int k = 1; k <= kHarmonics; ++k) {
    for (std::size_t i = 0; i < N; ++i) {
      const double x = kTwoPi * k * static_cast<double>(i) / N;
      curve.a[k - 1] += 2.0 * samples[i] * std::cos(x) / N;
      curve.b[k - 1] += 2.0 * samples[i] * std::sin(x) / N;
    }
  }
  return curve;
}

template FourierCurve fit_curve<20>(const std::array<double, 20>&);

const NormativeCurves& normative_curves() {
  static const NormativeCurves curves{fit_curve(kHipFlexion), fit_curve(kHipAdduction),
                                      fit_curve(kKneeFlexion), fit_curve(kAnkleDorsiflexion)};
  return curves;
}

}  // namespace eugene::gaitgen
