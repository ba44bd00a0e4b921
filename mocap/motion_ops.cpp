// Resampling and mirroring of clips (declared in mocap/skeleton.h).

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <optional>
#include <utility>

#include <Eigen/Eigenvalues>

#include "mocap/roles.h"
#include "mocap/skeleton.h"

namespace eugene::mocap {
namespace {

Pose interpolate(const Pose& a, const Pose& b, double alpha) {
  Pose out;
  out.translations.resize(a.translations.size());
  out.rotations.resize(a.rotations.size());
  for (std::size_t j = 0; j < a.translations.size(); ++j) {
    out.translations[j] = (1.0 - alpha) * a.translations[j] + alpha * b.translations[j];
  }
  // Eigen's slerp takes the shorter arc (it flips b when a·b < 0).
  for (std::size_t j = 0; j < a.rotations.size(); ++j) {
    out.rotations[j] = a.rotations[j].slerp(alpha, b.rotations[j]).normalized();
  }
  return out;
}

// Frame positions computed from times land a rounding error away from whole
// frames; snapping them keeps "sample at a frame's time" exactly that frame.
double snap_to_whole(double f) {
  const double nearest = std::round(f);
  return std::abs(f - nearest) <= 1e-9 * std::max(1.0, nearest) ? nearest : f;
}

// A reflection I - 2 n nᵀ whose normal n is the direction in which the
// offset pairs differ most, or nullopt when they do not differ. Nearly
// axis-aligned normals snap to the axis so symmetric skeletons mirror without
// rounding.
std::optional<core::Mat3> reflection_across(const std::vector<std::pair<Vec3, Vec3>>& offset_pairs) {
  core::Mat3 scatter = core::Mat3::Zero();
  for (const auto& [a, b] : offset_pairs) scatter += (a - b) * (a - b).transpose();
  if (!(scatter.trace() > 1e-18)) return std::nullopt;
  const Eigen::SelfAdjointEigenSolver<core::Mat3> solver(scatter);
  Vec3 normal = solver.eigenvectors().col(2);
  const double kSnapCos = std::cos(core::deg_to_rad(5.0));
  for (int axis = 0; axis < 3; ++axis) {
    if (std::abs(normal[axis]) >= kSnapCos) normal = Vec3::Unit(axis);
  }
  return core::Mat3::Identity() - 2.0 * normal * normal.transpose();
}

// Each joint's frame has its own plane of left/right symmetry, a reflection
// M_j of that frame. Where the rest pose is a standing human (CMU, Eugene) it
// is one plane for all joints, but rigs whose bones lie along their local X
// at rest (Bandai Namco) have different ones, and their right-side frames may
// be the left ones reflected and turned half a turn about the bone (Maya's
// "behaviour" mirroring), which the offsets alone cannot tell apart. So:
//  - candidates are the axis reflections, the point reflection -I and the
//    plane the children's offsets define;
//  - a candidate must map j's paired children's offsets onto each other and
//    keep its centre children's, up to capture noise;
//  - the root takes the plane all pairs agree on best (the body's symmetry
//    when the rest pose stands), falling back to the world's;
//  - below it, among the admissible, the one whose mirrored local rotations
//    M_parent R_pair(j) M_j match j's own on average over the clip, so that
//    mirrored and original clips can be blended; ties keep the parent's.
std::vector<core::Mat3> symmetry_reflections(const Clip& clip, const std::vector<int>& pair) {
  const Skeleton& skeleton = clip.skeleton;
  const int n = skeleton.size();
  using OffsetPairs = std::vector<std::pair<Vec3, Vec3>>;
  OffsetPairs all;
  std::vector<OffsetPairs> children(static_cast<std::size_t>(n));
  for (int c = 0; c < n; ++c) {
    const int parent = skeleton.joints[c].parent;
    if (parent < 0 || pair[c] < c) continue;
    const std::pair<Vec3, Vec3> offsets(skeleton.joints[c].offset, skeleton.joints[pair[c]].offset);
    if (pair[c] != c) all.push_back(offsets);
    children[parent].push_back(offsets);
    if (const int other = skeleton.joints[pair[c]].parent; other != parent)
      children[other].push_back(offsets);
  }
  constexpr double kNoise = 0.25;  // relative mismatch of mirrored offsets taken as capture noise
  auto mismatch = [](const core::Mat3& m, const OffsetPairs& pairs) {
    double miss = 0.0, size = 0.0;
    for (const auto& [a, b] : pairs) {
      miss += (m * b - a).squaredNorm();
      size += 0.5 * (a.squaredNorm() + b.squaredNorm());
    }
    return size > 0.0 ? std::sqrt(miss / size) : 0.0;
  };
  // Sum over the clip of each joint's local rotation matrix.
  std::vector<core::Mat3> mean_rotation(static_cast<std::size_t>(n), core::Mat3::Zero());
  for (const Pose& pose : clip.frames) {
    for (int j = 0; j < n; ++j) mean_rotation[j] += pose.rotations[j].toRotationMatrix();
  }
  const core::Mat3 world = Vec3(1.0, -1.0, 1.0).asDiagonal();
  std::vector<core::Mat3> m(static_cast<std::size_t>(n), world);
  for (int j = 0; j < n; ++j) {
    if (pair[j] < j) continue;  // a pair shares one reflection, chosen at its first joint
    const int parent = skeleton.joints[j].parent;
    std::vector<core::Mat3> candidates;
    if (parent < 0) {
      if (auto body = reflection_across(all)) candidates.push_back(*body);
    } else {
      candidates.push_back(m[parent]);
    }
    if (auto own = reflection_across(children[j])) candidates.push_back(*own);
    for (const Vec3& diagonal : {Vec3(1, -1, 1), Vec3(-1, 1, 1), Vec3(1, 1, -1), Vec3(-1, -1, -1)}) {
      candidates.push_back(diagonal.asDiagonal());
    }
    auto cost = [&](const core::Mat3& c) {
      if (parent < 0) return 0.0;
      return (m[parent] * mean_rotation[pair[j]] * c - mean_rotation[j]).norm();
    };
    int best = -1;
    for (int k = 0; k < static_cast<int>(candidates.size()); ++k) {
      if (mismatch(candidates[k], children[j]) > kNoise) continue;
      if (best < 0 || cost(candidates[k]) < cost(candidates[best]) - 1e-9 * (1.0 + clip.frame_count()))
        best = k;
    }
    if (best < 0) {  // nothing fits: the skeleton is not symmetric here, take the closest
      best = 0;
      for (int k = 1; k < static_cast<int>(candidates.size()); ++k) {
        if (mismatch(candidates[k], children[j]) < mismatch(candidates[best], children[j])) best = k;
      }
    }
    m[j] = m[pair[j]] = candidates[best];
  }
  return m;
}

// M R M for a reflection M as a quaternion: a rotation by θ about a becomes a
// rotation by -θ about M a, i.e. (w, v) -> (w, -M v).
Quat reflect(const Quat& q, const core::Mat3& m) {
  const Vec3 v = -(m * q.vec());
  return Quat(q.w(), v.x(), v.y(), v.z());
}

}  // namespace

Pose sample(const Clip& clip, double t) {
  if (clip.frames.empty()) return rest_pose(clip.skeleton);
  const double last = clip.frame_count() - 1;
  double f = snap_to_whole(t * clip.fps);
  if (!(f > 0.0)) f = 0.0;  // also catches NaN
  if (f > last) f = last;
  const int i = static_cast<int>(std::floor(f));
  const double alpha = f - i;
  if (alpha == 0.0) return clip.frames[static_cast<std::size_t>(i)];
  return interpolate(clip.frames[static_cast<std::size_t>(i)], clip.frames[static_cast<std::size_t>(i) + 1],
                     alpha);
}

Clip resample(const Clip& clip, double fps) {
  Clip out;
  out.name = clip.name;
  out.skeleton = clip.skeleton;
  out.fps = fps;
  if (clip.frames.empty()) return out;
  const long count = static_cast<long>(std::floor(snap_to_whole(clip.duration() * fps))) + 1;
  out.frames.reserve(static_cast<std::size_t>(count));
  for (long k = 0; k < count; ++k) out.frames.push_back(sample(clip, static_cast<double>(k) / fps));
  return out;
}

std::vector<int> mirror_pairs(const Skeleton& skeleton) {
  std::vector<int> pair(static_cast<std::size_t>(skeleton.size()));
  std::iota(pair.begin(), pair.end(), 0);
  // pattern -> joints of each side with it; only one-to-one matches pair up.
  std::map<std::string, std::vector<int>> left, right;
  for (int j = 0; j < skeleton.size(); ++j) {
    const JointNameParts parts = parse_joint_name(skeleton.joints[j].name);
    if (parts.side == Side::kLeft) left[parts.pattern].push_back(j);
    if (parts.side == Side::kRight) right[parts.pattern].push_back(j);
  }
  for (const auto& [pattern, lefts] : left) {
    const auto it = right.find(pattern);
    if (lefts.size() == 1 && it != right.end() && it->second.size() == 1) {
      pair[lefts[0]] = it->second[0];
      pair[it->second[0]] = lefts[0];
    }
  }
  return pair;
}

// The mirrored clip's world transforms are W'_j = S W_pair(j) M_j, with S
// the world reflection y -> -y and M_j the symmetry of j's frame (all their
// own inverses). In local terms L'_root = S L_root M_root and, below it,
// L'_j = M_parent L_pair(j) M_j: rotations M_parent R M_j (proper, two
// reflections) and translations M_parent t. Joints whose translation the clip
// does not animate keep their own rest offset instead, so the poses stay
// consistent with the skeleton; for mirror-image offsets both agree.
Clip mirror(const Clip& clip) {
  const Skeleton& skeleton = clip.skeleton;
  const int n = skeleton.size();
  const std::vector<int> pair = mirror_pairs(skeleton);
  const std::vector<core::Mat3> m = symmetry_reflections(clip, pair);
  const core::Mat3 s = Vec3(1.0, -1.0, 1.0).asDiagonal();

  std::vector<core::Mat3> before(static_cast<std::size_t>(n));  // M_parent, or S for the root
  std::vector<Quat> turn(static_cast<std::size_t>(n));          // M_parent M_j as a rotation
  // Files that put position channels on every joint repeat the offsets up to
  // their print precision; a micron apart is not animation.
  constexpr double kStill = 1e-6;  // [m]
  std::vector<bool> translated(static_cast<std::size_t>(n), false);
  for (int j = 0; j < n; ++j) {
    const int parent = skeleton.joints[j].parent;
    before[j] = parent < 0 ? s : m[parent];
    turn[j] = Quat(core::Mat3(before[j] * m[j]));
    for (const Pose& pose : clip.frames) {
      translated[j] =
          translated[j] || parent < 0 || (pose.translations[j] - skeleton.joints[j].offset).norm() > kStill;
    }
  }
  for (int j = 0; j < n; ++j) translated[j] = translated[j] || translated[pair[j]];

  Clip out;
  out.name = clip.name + "_mirrored";
  out.skeleton = skeleton;
  out.fps = clip.fps;
  out.frames.reserve(clip.frames.size());
  for (const Pose& pose : clip.frames) {
    Pose mirrored = pose;
    for (int j = 0; j < n; ++j) {
      const auto from = static_cast<std::size_t>(pair[j]);
      mirrored.translations[j] =
          translated[j] ? Vec3(before[j] * pose.translations[from]) : skeleton.joints[j].offset;
      // M_parent R M_j = (M_parent M_j)(M_j R M_j).
      mirrored.rotations[j] = (turn[j] * reflect(pose.rotations[from], m[j])).normalized();
    }
    out.frames.push_back(std::move(mirrored));
  }
  return out;
}

}  // namespace eugene::mocap
