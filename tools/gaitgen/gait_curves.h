#pragma once
// Normative joint-angle curves of level walking over one gait cycle, as
// truncated Fourier series fitted to published mean values.
//
// Phase 0 is the limb's own heel strike; toe-off is at 0.60 (Perry &
// Burnfield, "Gait Analysis: Normal and Pathological Function", 2nd ed., SLACK
// 2010, ch. 1). Angles in degrees, signs as in clinical gait reports:
// flexion, adduction, dorsiflexion positive.
//
// Sources of the sampled values (every 5 % of the cycle, read from the mean
// curves of young adults at natural cadence):
//  - hip, knee and ankle flexion: D. A. Winter, "Biomechanics and Motor Control
//    of Human Movement", 4th ed., Wiley 2009, Appendix A (sagittal angles,
//    natural cadence), whose landmarks agree with Kadaba, Ramakrishnan &
//    Wootten, J. Orthop. Res. 8(3):383-392, 1990;
//  - hip ab/adduction and the pelvis (tilt, obliquity, rotation): Kadaba et
//    al. 1990, Fig. 3 (mean curves, 40 adults);
//  - arm swing (shoulder flexion, elbow flexion): Murray, Sepic & Barnard,
//    "Patterns of sagittal rotation of the upper limbs in walking", Phys. Ther.
//    47(4):272-284, 1967.

#include <array>

namespace eugene::gaitgen {

inline constexpr int kHarmonics = 6;

// a0 + sum_k a_k cos(2 pi k phase) + b_k sin(2 pi k phase).
struct FourierCurve {
  double a0 = 0.0;
  std::array<double, kHarmonics> a{}, b{};
  double operator()(double phase) const;  // [deg] at phase [0, 1)
};

// Least-squares fit (the truncated discrete Fourier transform) of N values
// sampled uniformly over the cycle, the first at phase 0.
template <std::size_t N>
FourierCurve fit_curve(const std::array<double, N>& samples);

struct NormativeCurves {
  FourierCurve hip_flexion;    // thigh relative to the pelvis
  FourierCurve hip_adduction;  // thigh relative to the pelvis
  FourierCurve knee_flexion;
  FourierCurve ankle_dorsiflexion;
};

// Fitted once from the tables in gait_curves.cpp.
const NormativeCurves& normative_curves();

// Mean anterior pelvic tilt of the cited data [deg]: the published hip angle
// is measured against an anatomically tilted pelvis, the mannequin's pelvis
// frame stands upright at rest.
inline constexpr double kMeanPelvicTilt = 8.0;

}  // namespace eugene::gaitgen
