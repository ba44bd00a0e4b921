#include "kinematics/six_r_ik.h"

#include <cmath>
#include <limits>

#include <Eigen/Geometry>

#include "kinematics/screw_geometry.h"

namespace eugene::kinematics {

namespace {

using core::Transform;
using core::Vec3;
using screw::kAxisTolerance;
using screw::kMeetTolerance;
using screw::safe_acos;
using screw::turn_about;
using screw::within;

struct Meeting {
  Vec3 point;       // midway between the closest points
  double distance;  // between the lines [m]
};

// Closest approach of two non-parallel lines p + t·u.
Meeting meet(const Vec3& pa, const Vec3& ua, const Vec3& pb, const Vec3& ub) {
  const Vec3 w = pa - pb;
  const double b = ua.dot(ub), d = ua.dot(w), e = ub.dot(w);
  const double denominator = 1.0 - b * b;
  const double s = (b * e - d) / denominator, t = (e - b * d) / denominator;
  const Vec3 a_point = pa + s * ua, b_point = pb + t * ub;
  return {(a_point + b_point) / 2.0, (a_point - b_point).norm()};
}

std::string joint_name(int index) { return "joint " + std::to_string(index + 1); }

}  // namespace

core::Result<SixRIk> SixRIk::make(const SixRArm& arm) {
  const auto refuse = [](const std::string& reason) {
    return core::fail(core::ErrorCode::kBadInput, "not a UR-family 6R arm: " + reason);
  };
  SixRIk ik;
  ik.arm_ = arm;
  if (const std::string problem = screw::joints_problem(arm.axis, arm.lower, arm.upper); !problem.empty())
    return refuse(problem);
  ik.n_ = arm.axis[1];
  for (int i = 1; i <= 3; ++i) {
    if (arm.axis[i].cross(ik.n_).norm() > kAxisTolerance)
      return refuse(joint_name(i) + " is not parallel to joint 2");
    ik.sign_[i - 1] = arm.axis[i].dot(ik.n_) > 0 ? 1.0 : -1.0;
  }
  if (std::abs(arm.axis[0].dot(ik.n_)) > kAxisTolerance)
    return refuse("joint 1 is not perpendicular to joint 2");
  if (std::abs(arm.axis[4].dot(ik.n_)) > kAxisTolerance)
    return refuse("joint 5 is not perpendicular to joint 4");
  if (arm.axis[5].cross(arm.axis[4]).norm() < kAxisTolerance) return refuse("joint 6 is parallel to joint 5");
  const Meeting m45 = meet(arm.point[3], arm.axis[3], arm.point[4], arm.axis[4]);
  const Meeting m56 = meet(arm.point[4], arm.axis[4], arm.point[5], arm.axis[5]);
  if (m45.distance > kMeetTolerance) return refuse("joints 4 and 5 do not meet");
  if (m56.distance > kMeetTolerance) return refuse("joints 5 and 6 do not meet");
  // The planar two-link part must have two links.
  const auto in_plane = [&](const Vec3& v) { return v - ik.n_ * ik.n_.dot(v); };
  if (in_plane(arm.point[2] - arm.point[1]).norm() < kMeetTolerance ||
      in_plane(m45.point - arm.point[2]).norm() < kMeetTolerance)
    return refuse("joints 2, 3 and 4 are not apart");
  ik.w56_tool_ = arm.tool_at_zero.inverse() * m56.point;
  ik.w45_zero_ = m45.point;
  ik.w56_from_w45_ = m56.point - m45.point;
  ik.h_ = ik.n_.dot(m56.point - arm.point[0]);
  const Vec3& u5 = arm.axis[4];
  const Vec3& u6 = arm.axis[5];
  // Rodrigues: R(u, q)·v = v cos q + (u × v) sin q + u (u·v)(1 − cos q).
  ik.a5_ = ik.n_.dot(u6) - ik.n_.dot(u5) * u5.dot(u6);
  ik.b5_ = ik.n_.dot(u5.cross(u6));
  ik.c5_ = ik.n_.dot(u5) * u5.dot(u6);
  if (std::hypot(ik.a5_, ik.b5_) < kAxisTolerance)
    return refuse("joint 6 stays along joint 2 whatever joint 5");
  return ik;
}

Transform SixRIk::forward(const SixJoints& q) const {
  return screw::joints_motion(arm_.point, arm_.axis, q) * arm_.tool_at_zero;
}

std::vector<SixJoints> SixRIk::solve_all(const Transform& target, const SixJoints& reference) const {
  std::vector<SixJoints> solutions;
  if (!target.matrix().allFinite()) return solutions;
  const SixRArm& arm = arm_;
  const Vec3 e = arm.axis[0].cross(n_);
  const Vec3 w = target * w56_tool_;
  const Vec3 to_w = w - arm.point[0];
  const double a1 = n_.dot(to_w), b1 = e.dot(to_w);
  const auto spread1 = safe_acos(h_ / std::hypot(a1, b1));
  if (!spread1) return solutions;
  const core::Mat3 tool_rotation = target.linear() * arm.tool_at_zero.linear().transpose();
  const Vec3 axis6 = tool_rotation * arm.axis[5];

  // The plane of the two-link part: coordinates along e1, e2 with e1 × e2 = n.
  const Vec3 e1 = arm.axis[0], e2 = n_.cross(e1);
  const auto planar = [&](const Vec3& v) { return Eigen::Vector2d(e1.dot(v), e2.dot(v)); };
  const auto cross2 = [](const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return a.x() * b.y() - a.y() * b.x();
  };
  const Eigen::Vector2d p2 = planar(arm.point[1]), p3 = planar(arm.point[2]), q45 = planar(w45_zero_);
  const Eigen::Vector2d link1 = p3 - p2, link2 = q45 - p3;
  const double l1 = link1.norm(), l2 = link2.norm();
  const double offset3 = std::atan2(cross2(link1, link2), link1.dot(link2));

  for (const double side1 : {1.0, -1.0}) {
    const double q1 = std::atan2(b1, a1) + side1 * *spread1;
    const core::Mat3 r1 = Eigen::AngleAxisd(q1, arm.axis[0]).toRotationMatrix();
    const double c = (r1 * n_).dot(axis6) - c5_;
    const auto spread5 = safe_acos(c / std::hypot(a5_, b5_));
    if (!spread5) continue;
    for (const double side5 : {1.0, -1.0}) {
      const double q5 = std::atan2(b5_, a5_) + side5 * *spread5;
      const core::Mat3 r5 = Eigen::AngleAxisd(q5, arm.axis[4]).toRotationMatrix();
      // R1ᵀ·tool = R234·R5·R6, and R234 leaves n fixed: R6 turns (R1ᵀ tool)ᵀ n onto R5ᵀ n.
      const core::Mat3 rest = r1.transpose() * tool_rotation;
      const std::optional<double> turned6 =
          turn_about(arm.axis[5], rest.transpose() * n_, r5.transpose() * n_);
      const double q6 = turned6 ? *turned6 : reference[5];
      const core::Mat3 r6 = Eigen::AngleAxisd(q6, arm.axis[5]).toRotationMatrix();
      const core::Mat3 r234 = rest * r6.transpose() * r5.transpose();
      const double sum234 = *turn_about(n_, arm.axis[0], r234 * arm.axis[0]);

      // Axes 4 and 5 meet at a point of link 4; undo q1 about axis 1.
      const Vec3 w45 = w - r1 * r234 * w56_from_w45_;
      const Vec3 unturned = arm.point[0] + r1.transpose() * (w45 - arm.point[0]);
      const Eigen::Vector2d x = planar(unturned);
      const double reach = (x - p2).norm();
      const auto bend = safe_acos((reach * reach - l1 * l1 - l2 * l2) / (2.0 * l1 * l2));
      if (!bend) continue;
      for (const double side3 : {1.0, -1.0}) {
        const double turn3 = side3 * *bend - offset3;  // about n
        const Eigen::Rotation2Dd rot3(turn3);
        const Eigen::Vector2d elbow_point = p3 + rot3 * link2;
        const double turn2 = std::atan2(cross2(elbow_point - p2, x - p2), (elbow_point - p2).dot(x - p2));
        const double turn4 = sum234 - turn2 - turn3;
        const SixJoints raw{q1, turn2 * sign_[0], turn3 * sign_[1], turn4 * sign_[2], q5, q6};
        SixJoints q{};
        bool inside = true;
        for (int i = 0; i < 6 && inside; ++i) {
          const auto value = within(raw[i], reference[i], arm.lower[i], arm.upper[i]);
          inside = value.has_value();
          if (inside) q[i] = *value;
        }
        if (inside) solutions.push_back(q);
        if (*bend == 0.0) break;  // stretched: elbow up and down coincide
      }
    }
  }
  return solutions;
}

std::optional<SixJoints> SixRIk::solve_nearest(const Transform& target, const SixJoints& previous) const {
  std::optional<SixJoints> best;
  double best_distance = std::numeric_limits<double>::infinity();
  for (const SixJoints& q : solve_all(target, previous)) {
    double distance = 0.0;
    for (int i = 0; i < 6; ++i) distance += (q[i] - previous[i]) * (q[i] - previous[i]);
    if (distance < best_distance) {
      best_distance = distance;
      best = q;
    }
  }
  return best;
}

}  // namespace eugene::kinematics
