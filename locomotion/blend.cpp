#include "locomotion/blend.h"

#include <algorithm>
#include <cmath>

namespace eugene::locomotion {

core::Quat weighted_average(std::span<const core::Quat> quaternions, std::span<const double> weights) {
  std::size_t best = 0;
  for (std::size_t i = 1; i < weights.size(); ++i) {
    if (weights[i] > weights[best]) best = i;
  }
  Eigen::Vector4d sum = Eigen::Vector4d::Zero();
  for (std::size_t i = 0; i < quaternions.size(); ++i) {
    const double sign = quaternions[i].dot(quaternions[best]) < 0.0 ? -1.0 : 1.0;
    sum += sign * weights[i] * quaternions[i].coeffs();
  }
  core::Quat result;
  result.coeffs() = sum.normalized();
  return result;
}

void BlendedSample::resize(int joints) {
  rotations.resize(static_cast<std::size_t>(joints));
  translations.resize(static_cast<std::size_t>(joints));
}

void blend_cycles(const MotionLibrary& library, std::span<const CycleWeight> weights, double phase,
                  BlendedSample& out) {
  const int joints = library.joint_count();
  const int n = library.phase_samples();
  const auto& cycles = library.cycles();
  out.resize(joints);

  double position = (phase - std::floor(phase)) * n;
  const int k0 = std::min(static_cast<int>(position), n - 1);
  const int k1 = (k0 + 1) % n;
  const double a = position - k0;

  // Signs are aligned per joint to the sample with the largest weight.
  std::size_t best = 0;
  for (std::size_t i = 1; i < weights.size(); ++i) {
    if (weights[i].weight > weights[best].weight) best = i;
  }
  const LibraryCycle& lead = cycles[weights[best].cycle];
  const core::Quat* reference = lead.rotations.data() + (a < 0.5 ? k0 : k1) * joints;

  for (int j = 0; j < joints; ++j) {
    out.rotations[j].coeffs().setZero();
    out.translations[j].setZero();
  }
  out.pelvis_offset.setZero();
  std::fill(std::begin(out.contact_vote), std::end(out.contact_vote), 0.0);
  for (const CycleWeight& w : weights) {
    const LibraryCycle& c = cycles[w.cycle];
    const double w0 = w.weight * (1.0 - a);
    const double w1 = w.weight * a;
    const core::Quat* q0 = c.rotations.data() + k0 * joints;
    const core::Quat* q1 = c.rotations.data() + k1 * joints;
    for (int j = 0; j < joints; ++j) {
      const double s0 = q0[j].dot(reference[j]) < 0.0 ? -w0 : w0;
      const double s1 = q1[j].dot(reference[j]) < 0.0 ? -w1 : w1;
      out.rotations[j].coeffs() += s0 * q0[j].coeffs() + s1 * q1[j].coeffs();
      out.translations[j] += w.weight * c.translations[j];
    }
    out.pelvis_offset += w0 * c.pelvis_offset[k0] + w1 * c.pelvis_offset[k1];
    // Contacts are discrete: take the nearer sample's.
    const unsigned char bits = c.contacts[a < 0.5 ? k0 : k1];
    for (int b = 0; b < 4; ++b) {
      if (bits & (1u << b)) out.contact_vote[b] += w.weight;
    }
  }
  for (int j = 0; j < joints; ++j) out.rotations[j].normalize();
}

double blended_period(const MotionLibrary& library, std::span<const CycleWeight> weights) {
  double period = 0.0;
  for (const CycleWeight& w : weights) period += w.weight * library.cycles()[w.cycle].period;
  return period;
}

double blended_stride(const MotionLibrary& library, std::span<const CycleWeight> weights) {
  double stride = 0.0;
  for (const CycleWeight& w : weights) stride += w.weight * library.cycles()[w.cycle].stride;
  return stride;
}

}  // namespace eugene::locomotion
