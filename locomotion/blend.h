#pragma once
// Blending of library cycles at a common normalised phase (DESIGN §4): joint
// rotations by a hemisphere-consistent normalised weighted quaternion sum,
// the pelvis's offset from the mean path, translations, contact votes, and
// the cycle period and stride.
//
// The normalised weighted sum is the first-order approximation of the
// weighted quaternion mean (Markley et al. 2007) and is exact for identical
// inputs; the cycles blended at one phase differ by a few tens of degrees at
// most, where its error is far below what the eye can see, and it is
// continuous in the weights, which the eigenvector method is not near ties.

#include <span>
#include <vector>

#include "locomotion/motion_library.h"

namespace eugene::locomotion {

struct CycleWeight {
  int cycle = 0;        // index into MotionLibrary::cycles()
  double weight = 0.0;  // >= 0; a blend's weights sum to 1
};

// Weighted average of unit quaternions: signs aligned to the largest-weight
// one, weighted sum, normalised. Weights >= 0, not all zero.
core::Quat weighted_average(std::span<const core::Quat> quaternions, std::span<const double> weights);

// One blended phase sample, in the cycle layout of LibraryCycle. Allocated
// once (per actor) and reused per frame.
struct BlendedSample {
  std::vector<core::Quat> rotations;              // per joint; the pelvis slot relative to the mean path
  std::vector<core::Vec3> translations;           // [m, parent frame] per joint
  core::Vec3 pelvis_offset = core::Vec3::Zero();  // [m, mean-path frame]
  // Weighted share [0, 1] of cycles with each ContactBit set, in bit order
  // (left heel, left toe, right heel, right toe).
  double contact_vote[4] = {0.0, 0.0, 0.0, 0.0};

  void resize(int joints);
};

// The cycles' samples at `phase` [0, 1) (linear between phase samples,
// wrapping), blended with the given weights.
void blend_cycles(const MotionLibrary& library, std::span<const CycleWeight> weights, double phase,
                  BlendedSample& out);

// Weighted period [s] and stride [m, per cycle] of the blend.
double blended_period(const MotionLibrary& library, std::span<const CycleWeight> weights);
double blended_stride(const MotionLibrary& library, std::span<const CycleWeight> weights);

}  // namespace eugene::locomotion
