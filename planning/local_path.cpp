#include "planning/local_path.h"

#include <algorithm>
#include <cmath>

namespace eugene::planning {
namespace {

double object_motion(const Configuration& a, const Configuration& b, double object_radius) {
  return (b.object_position - a.object_position).norm() +
         object_radius * a.object_rotation.angularDistance(b.object_rotation);
}

// The carriers' mean floor frame [world]: their mean position, the
// direction of the sum of their headings.
core::Transform carriers_frame(const Configuration& c, const std::vector<int>& carriers) {
  core::Vec2 centre = core::Vec2::Zero(), heading = core::Vec2::Zero();
  for (int a : carriers) {
    centre += core::Vec2(c.actors[a].x, c.actors[a].y);
    heading += core::Vec2(std::cos(c.actors[a].theta), std::sin(c.actors[a].theta));
  }
  centre /= static_cast<double>(carriers.size());
  core::Transform t = core::Transform::Identity();
  t.linear() =
      Eigen::AngleAxisd(std::atan2(heading.y(), heading.x()), core::Vec3::UnitZ()).toRotationMatrix();
  t.translation() = core::Vec3(centre.x(), centre.y(), 0.0);
  return t;
}

}  // namespace

std::string PathSettings::validate() const {
  BezierSettings bezier{kappa_max, bending_weight};
  if (auto reason = bezier.validate(); !reason.empty()) return reason;
  if (!(resolution > 0) || !std::isfinite(resolution)) return "resolution must be positive";
  if (!(object_weight >= 0) || !std::isfinite(object_weight)) return "object_weight must be non-negative";
  if (!(max_edge_length > 0)) return "max_edge_length must be positive";
  if (!(max_end_angle > 0 && max_end_angle <= core::kPi)) return "max_end_angle must be in (0, pi]";
  return {};
}

Steering PathSettings::steering_of(int actor) const {
  return actor >= 0 && actor < static_cast<int>(steering.size()) ? steering[actor] : Steering::kForwardBezier;
}

std::optional<LocalPath> LocalPath::steer(const Configuration& from, const Configuration& to,
                                          const PathSettings& settings, double object_radius) {
  LocalPath path;
  path.from_ = from, path.to_ = to, path.object_radius_ = object_radius;
  for (int c : settings.object_carriers)
    if (c >= 0 && c < static_cast<int>(from.actors.size())) path.carriers_.push_back(c);
  const double min_cos = std::cos(settings.max_end_angle);
  for (std::size_t a = 0; a < from.actors.size(); ++a) {
    if (settings.steering_of(static_cast<int>(a)) != Steering::kForwardBezier) continue;
    const Pose2 &p = from.actors[a], &r = to.actors[a];
    const double dx = r.x - p.x, dy = r.y - p.y, chord = std::hypot(dx, dy);
    if (chord < 1e-9) {
      if (core::wrap_angle(r.theta - p.theta) != 0.0) return std::nullopt;
      continue;
    }
    if ((dx * std::cos(p.theta) + dy * std::sin(p.theta)) < min_cos * chord) return std::nullopt;
    if ((dx * std::cos(r.theta) + dy * std::sin(r.theta)) < min_cos * chord) return std::nullopt;
  }
  double actors = 0.0;
  for (std::size_t a = 0; a < from.actors.size(); ++a) {
    auto curve = steer_actor(settings.steering_of(static_cast<int>(a)), from.actors[a], to.actors[a],
                             settings.kappa_max, settings.bending_weight);
    if (!curve) return std::nullopt;
    actors += curve->length();
    path.extent_ = std::max(path.extent_, curve->length());
    path.curves_.push_back(std::move(*curve));
  }
  if (!path.carriers_.empty()) {
    for (int end = 0; end < 2; ++end) {
      const Configuration& c = end == 0 ? from : to;
      const core::Transform frame = carriers_frame(c, path.carriers_);
      path.object_in_carriers_[end] = frame.inverse() * c.object_position;
      path.rotation_in_carriers_[end] = core::Quat(frame.linear()).conjugate() * c.object_rotation;
    }
  }
  const double object = object_motion(from, to, object_radius);
  path.extent_ = std::max(path.extent_, object);
  path.cost_ = actors + settings.object_weight * object;
  return path;
}

Configuration LocalPath::at(double s) const {
  s = std::clamp(s, 0.0, 1.0);
  if (s == 0.0) return from_;
  if (s == 1.0) return to_;
  Configuration q;
  q.actors.reserve(curves_.size());
  for (const ActorCurve& curve : curves_) q.actors.push_back(curve.at_length(s * curve.length()));
  if (carriers_.empty()) {
    q.object_position = (1 - s) * from_.object_position + s * to_.object_position;
    q.object_rotation = from_.object_rotation.slerp(s, to_.object_rotation).normalized();
    return q;
  }
  // The object's pose in the carriers' floor frame, interpolated, carried along.
  const core::Transform here = carriers_frame(q, carriers_);
  q.object_position = here * ((1 - s) * object_in_carriers_[0] + s * object_in_carriers_[1]);
  q.object_rotation =
      (core::Quat(here.linear()) * rotation_in_carriers_[0].slerp(s, rotation_in_carriers_[1])).normalized();
  return q;
}

int LocalPath::steps(double resolution) const {
  return std::max(1, static_cast<int>(std::ceil(extent_ / resolution)));
}

double cost_lower_bound(const Configuration& a, const Configuration& b, const PathSettings& settings,
                        double object_radius) {
  double actors = 0.0;
  for (std::size_t i = 0; i < a.actors.size(); ++i) {
    actors += std::hypot(b.actors[i].x - a.actors[i].x, b.actors[i].y - a.actors[i].y);
  }
  return actors + settings.object_weight * object_motion(a, b, object_radius);
}

double largest_chord(const Configuration& a, const Configuration& b) {
  double chord = 0.0;
  for (std::size_t i = 0; i < a.actors.size(); ++i) {
    chord = std::max(chord, std::hypot(b.actors[i].x - a.actors[i].x, b.actors[i].y - a.actors[i].y));
  }
  return chord;
}

bool path_valid(ModelData& data, const LocalPath& path, double resolution) {
  const int n = path.steps(resolution);
  // Bisection order: n/2 first, then the quarters, ... (each interior index
  // once), so that a blocked path is usually found after a few samples.
  int top = 1;
  while (top * 2 < n) top *= 2;
  for (int k = top; k >= 1; k /= 2) {
    for (int i = k; i < n; i += 2 * k) {
      const Configuration q = path.at(static_cast<double>(i) / n);
      if (data.model().link_break(q) || data.collision(q)) return false;
    }
  }
  return true;
}

}  // namespace eugene::planning
