#include "kinematics/seven_r_ik.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <span>
#include <string>

#include <Eigen/Geometry>

#include "kinematics/screw_geometry.h"

namespace eugene::kinematics {

namespace {

using core::Mat3;
using core::Transform;
using core::Vec3;
using screw::kAxisTolerance;
using screw::kEdge;
using screw::kMeetTolerance;
using screw::turn_about;
using screw::within;

constexpr double kRollStep = 0.25 * core::kPi / 180.0;  // [rad] joint-3 search grid

// Closest point of line (p, u) to x.
Vec3 foot_on(const Vec3& p, const Vec3& u, const Vec3& x) { return p + u * u.dot(x - p); }

double line_distance(const Vec3& p, const Vec3& u, const Vec3& x) { return (x - foot_on(p, u, x)).norm(); }

// Paden–Kahan subproblem 2 for unit directions: the (θ1, θ2) with
// R(w1, θ1)·R(w2, θ2)·p = q, up to two; w1 and w2 not parallel.
std::vector<std::array<double, 2>> two_rotations(const Vec3& w1, const Vec3& w2, const Vec3& p, const Vec3& q,
                                                 double theta1_if_free) {
  std::vector<std::array<double, 2>> found;
  const double c = w1.dot(w2), den = c * c - 1.0;
  const double alpha = (c * w2.dot(p) - w1.dot(q)) / den;
  const double beta = (c * w1.dot(q) - w2.dot(p)) / den;
  const Vec3 n = w1.cross(w2);
  const double gamma2 =
      (p.squaredNorm() - alpha * alpha - beta * beta - 2 * alpha * beta * c) / n.squaredNorm();
  if (gamma2 < -kEdge) return found;
  const double gamma = std::sqrt(std::max(0.0, gamma2));
  for (const double sign : {1.0, -1.0}) {
    const Vec3 z = alpha * w1 + beta * w2 + sign * gamma * n;
    const auto theta2 = turn_about(w2, p, z);
    const auto theta1 = turn_about(w1, z, q);
    // p along w2, or q along w1: one of the angles is free.
    found.push_back({theta1 ? *theta1 : theta1_if_free, theta2 ? *theta2 : 0.0});
    if (gamma == 0.0) break;
  }
  return found;
}

}  // namespace

core::Result<SevenRIk> SevenRIk::make(const SevenRArm& arm) {
  const auto refuse = [](const std::string& reason) {
    return core::fail(core::ErrorCode::kBadInput, "not a PR2-family 7R arm: " + reason);
  };
  SevenRIk ik;
  ik.arm_ = arm;
  if (const std::string problem = screw::joints_problem(arm.axis, arm.lower, arm.upper); !problem.empty())
    return refuse(problem);
  ik.z_ = arm.axis[0];
  ik.y_ = arm.axis[1];
  if (std::abs(ik.z_.dot(ik.y_)) > kAxisTolerance) return refuse("joint 2 is not perpendicular to joint 1");
  ik.x_ = ik.y_.cross(ik.z_);
  if (arm.axis[2].cross(ik.x_).norm() > kAxisTolerance)
    return refuse("joint 3 is not perpendicular to joints 1 and 2");
  if (arm.axis[3].cross(ik.y_).norm() > kAxisTolerance) return refuse("joint 4 is not parallel to joint 2");
  ik.sign3_ = arm.axis[2].dot(ik.x_) > 0 ? 1.0 : -1.0;
  ik.sign4_ = arm.axis[3].dot(ik.y_) > 0 ? 1.0 : -1.0;
  // S: joint 3's point nearest joint 2's line (they must meet).
  const Vec3 shoulder = foot_on(arm.point[2], arm.axis[2], arm.point[1]);
  if (line_distance(arm.point[1], arm.axis[1], shoulder) > kMeetTolerance)
    return refuse("joints 2 and 3 do not meet");
  const Vec3 elbow = foot_on(arm.point[2], arm.axis[2], arm.point[3]);
  if (line_distance(arm.point[3], arm.axis[3], elbow) > kMeetTolerance)
    return refuse("joints 3 and 4 do not meet");
  const Vec3 wrist = foot_on(arm.point[4], arm.axis[4], arm.point[5]);
  for (int i = 4; i < 7; ++i) {
    if (line_distance(arm.point[i], arm.axis[i], wrist) > kMeetTolerance)
      return refuse("joints 5, 6 and 7 do not meet");
  }
  if (line_distance(elbow, ik.x_, wrist) > kMeetTolerance)
    return refuse("the wrist centre is not on joint 3's line");
  if (arm.axis[4].cross(arm.axis[5]).norm() < kAxisTolerance ||
      arm.axis[5].cross(arm.axis[6]).norm() < kAxisTolerance)
    return refuse("neighbouring wrist joints are parallel");
  ik.foot_ = foot_on(arm.point[0], ik.z_, shoulder);
  if (line_distance(ik.foot_, ik.x_, shoulder) > kMeetTolerance)
    return refuse("the shoulder offset is not along joint 3");
  ik.offset_ = (shoulder - ik.foot_).dot(ik.x_);
  ik.upper_arm_ = (elbow - shoulder).dot(ik.x_);
  ik.forearm_ = (wrist - elbow).dot(ik.x_);
  if (std::abs(ik.upper_arm_) < kMeetTolerance || std::abs(ik.forearm_) < kMeetTolerance)
    return refuse("the upper arm or the forearm has no length");
  ik.wrist_tool_ = arm.tool_at_zero.inverse() * wrist;
  return ik;
}

Transform SevenRIk::forward(const SevenJoints& q) const {
  return screw::joints_motion(arm_.point, arm_.axis, q) * arm_.tool_at_zero;
}

std::vector<SevenJoints> SevenRIk::solve_at_roll(const Transform& target, double roll,
                                                 const SevenJoints& reference) const {
  std::vector<SevenJoints> solutions;
  if (!target.matrix().allFinite() || !std::isfinite(roll)) return solutions;
  const Vec3 to_wrist = target * wrist_tool_ - foot_;
  const Vec3 d(x_.dot(to_wrist), y_.dot(to_wrist), z_.dot(to_wrist));  // in joint 1's frame
  const double theta3 = sign3_ * roll;
  const double c3 = std::cos(theta3), s3 = std::sin(theta3);
  const double l1 = upper_arm_, l2 = forearm_, o = offset_;

  // cos θ4 candidates: from W's distance to S (o = 0) or the quadratic.
  std::vector<double> cosines;
  const double d2 = d.squaredNorm();
  if (std::abs(o) < 1e-9) {
    cosines.push_back((d2 - l1 * l1 - l2 * l2) / (2 * l1 * l2));
  } else {
    const double alpha = (d2 - o * o - l1 * l1 - l2 * l2) / (2 * o), beta = l1 * l2 / o;
    const double a = beta * beta - l2 * l2 + l2 * l2 * c3 * c3;
    const double b = -2 * alpha * beta - 2 * l1 * l2;
    const double c = alpha * alpha + d.z() * d.z() - l1 * l1 - l2 * l2 * c3 * c3;
    if (std::abs(a) < 1e-12) {
      if (std::abs(b) > 1e-12) cosines.push_back(-c / b);
    } else {
      const double discriminant = b * b - 4 * a * c;
      if (discriminant >= -kEdge * std::abs(b * b)) {
        const double root = std::sqrt(std::max(0.0, discriminant));
        cosines.push_back((-b + root) / (2 * a));
        if (root > 0) cosines.push_back((-b - root) / (2 * a));
      }
    }
  }

  const Mat3 tool_rotation = target.linear() * arm_.tool_at_zero.linear().transpose();
  for (const double cosine : cosines) {
    if (std::abs(cosine) > 1.0 + kEdge) continue;
    const double c4 = std::clamp(cosine, -1.0, 1.0);
    for (const double side : {1.0, -1.0}) {
      const double theta4 = side * std::acos(c4);
      const double s4 = std::sin(theta4);
      const double a4 = l1 + l2 * c4;
      // W − S in the rolled upper arm's frame: u = R_x(θ3)·(a4, 0, −l2 s4).
      const double uy = l2 * s4 * s3, uz = -l2 * s4 * c3;
      // X, W's reach along x in joint 1's turned frame: from the distance to S,
      // or (spherical shoulder) from the height alone, either sign.
      std::vector<double> reaches;
      if (std::abs(o) < 1e-9) {
        const double x2 = a4 * a4 + uz * uz - d.z() * d.z();
        if (x2 < -kEdge) continue;
        reaches = {std::sqrt(std::max(0.0, x2)), -std::sqrt(std::max(0.0, x2))};
      } else {
        reaches = {(d2 - o * o - l1 * l1 - l2 * l2 - 2 * l1 * l2 * c4) / (2 * o)};
      }
      for (const double big_x : reaches) {
        // R_y(θ2) turns (a4, uz) in the x–z plane onto (X, d_z).
        const double theta2 = std::atan2(uz, a4) - std::atan2(d.z(), big_x);
        const double theta1 = std::atan2(d.y(), d.x()) - std::atan2(uy, o + big_x);
        const SevenJoints arm_joints{theta1, theta2, roll, sign4_ * theta4, 0, 0, 0};
        Mat3 upper_rotation = Mat3::Identity();
        for (int i = 0; i < 4; ++i)
          upper_rotation = upper_rotation * Eigen::AngleAxisd(arm_joints[i], arm_.axis[i]).toRotationMatrix();
        // The position must hold (a stray root of the squared equations does not).
        const Vec3 wrist_reached =
            screw::joints_motion(arm_.point, arm_.axis, std::span(arm_joints).first(4)) *
            (arm_.tool_at_zero * wrist_tool_);
        if ((wrist_reached - (target * wrist_tool_)).norm() > 1e-7) continue;
        const Mat3 wrist_rotation = upper_rotation.transpose() * tool_rotation;
        for (const auto& [q5, q6] : two_rotations(arm_.axis[4], arm_.axis[5], arm_.axis[6],
                                                  wrist_rotation * arm_.axis[6], reference[4])) {
          const Mat3 r56 = Eigen::AngleAxisd(q5, arm_.axis[4]).toRotationMatrix() *
                           Eigen::AngleAxisd(q6, arm_.axis[5]).toRotationMatrix();
          const Mat3 r7 = r56.transpose() * wrist_rotation;
          const Vec3 across = arm_.axis[6].unitOrthogonal();
          const double q7 = *turn_about(arm_.axis[6], across, r7 * across);
          const SevenJoints raw{arm_joints[0], arm_joints[1], arm_joints[2], arm_joints[3], q5, q6, q7};
          SevenJoints q{};
          bool inside = true;
          for (int i = 0; i < 7 && inside; ++i) {
            const auto value = within(raw[i], reference[i], arm_.lower[i], arm_.upper[i]);
            inside = value.has_value();
            if (inside) q[i] = *value;
          }
          if (inside) solutions.push_back(q);
        }
      }
      if (theta4 == 0.0) break;
    }
  }
  return solutions;
}

std::optional<SevenJoints> SevenRIk::solve_nearest(const Transform& target,
                                                   const SevenJoints& previous) const {
  // Beyond the arm's full stretch no roll helps.
  const double stretch = std::abs(offset_) + std::abs(upper_arm_) + std::abs(forearm_);
  if (!target.matrix().allFinite() || !((target * wrist_tool_ - foot_).norm() <= stretch + 1e-9))
    return std::nullopt;
  // From the previous roll brought within the limits, a turn each way at most.
  const double start = std::clamp(previous[2], arm_.lower[2], arm_.upper[2]);
  const double lower = std::max(arm_.lower[2], start - 2 * core::kPi);
  const double upper = std::min(arm_.upper[2], start + 2 * core::kPi);
  // Outward from the previous roll; a pose whose feasible rolls are a sliver
  // narrower than the coarse step is found by the fine one.
  constexpr int kFine = 25;  // fine steps per coarse one
  for (const int per_coarse : {1, kFine}) {
    const double step = kRollStep / per_coarse;
    const int steps = static_cast<int>(std::ceil(std::max(start - lower, upper - start) / step));
    for (int k = 0; k <= steps; ++k) {
      if (per_coarse == kFine && k % kFine == 0) continue;  // tried on the coarse grid
      for (const double sign : {1.0, -1.0}) {
        if (k == 0 && sign < 0) continue;
        const double roll = start + sign * k * step;
        if (roll < lower || roll > upper) continue;
        std::optional<SevenJoints> best;
        double best_distance = std::numeric_limits<double>::infinity();
        for (const SevenJoints& q : solve_at_roll(target, roll, previous)) {
          double distance = 0.0;
          for (int i = 0; i < 7; ++i) distance += (q[i] - previous[i]) * (q[i] - previous[i]);
          if (distance < best_distance) {
            best_distance = distance;
            best = q;
          }
        }
        if (best) return best;
      }
    }
  }
  return std::nullopt;
}

}  // namespace eugene::kinematics
