#include "planning/sampler.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace eugene::planning {
namespace {

using core::Quat;
using core::Vec3;

constexpr int kBridgeTries = 20;              // bridge segments tried per gap sample
constexpr double kBridgeReach = 0.5;          // [m] a gap is at most 2 (radius + this) wide
constexpr double kBridgeHeadingSpread = 0.3;  // [rad] around the gap's direction

Quat yaw_rotation(double yaw) { return Quat(Eigen::AngleAxisd(yaw, Vec3::UnitZ())); }

Quat draw_rotation(const ReducedModel& model, const Quat& start_tilt, core::Rng& rng) {
  const Quat yaw = yaw_rotation(rng.uniform(-core::kPi, core::kPi));
  if (model.keep_horizontal()) return yaw;
  Vec3 axis(rng.normal(), rng.normal(), rng.normal());
  if (axis.norm() < 1e-9) axis = Vec3::UnitZ();
  const Quat tilt(Eigen::AngleAxisd(rng.uniform(0.0, model.settings().max_tilt), axis.normalized()));
  return (yaw * tilt * start_tilt).normalized();
}

}  // namespace

std::string SamplerSettings::validate() const {
  if (!(heading_spread >= 0 && heading_spread <= core::kPi)) return "heading_spread must be in [0, pi]";
  if (attempts < 1) return "attempts must be at least 1";
  if (!(bridge_fraction >= 0 && bridge_fraction <= 1)) return "bridge_fraction must be in [0, 1]";
  return {};
}

namespace {

// A base pose inside a narrow gap of the environment (bridge test, Hsu et
// al. 2003): the actor's cylinder is free at the midpoint of a short segment
// whose two ends collide; the heading runs along the gap, across the segment.
std::optional<Pose2> bridge_pose(ModelData& data, int actor, const Vec3& lo, const Vec3& hi, core::Rng& rng) {
  const double radius = data.model().scene().actors[actor].radius;
  for (int i = 0; i < kBridgeTries; ++i) {
    const double x = rng.uniform(lo.x(), hi.x()), y = rng.uniform(lo.y(), hi.y());
    const double across = rng.uniform(-core::kPi, core::kPi);
    const double half = radius + rng.uniform(0.0, kBridgeReach);
    const double dx = half * std::cos(across), dy = half * std::sin(across);
    if (!data.actor_collides(actor, Pose2{x - dx, y - dy, 0.0})) continue;
    if (!data.actor_collides(actor, Pose2{x + dx, y + dy, 0.0})) continue;
    if (data.actor_collides(actor, Pose2{x, y, 0.0})) continue;
    const double along = across + (rng.uniform() < 0.5 ? 0.5 : -0.5) * core::kPi;
    return Pose2{x, y, core::wrap_angle(along + rng.uniform(-kBridgeHeadingSpread, kBridgeHeadingSpread))};
  }
  return std::nullopt;
}

}  // namespace

Configuration sample_between(const ReducedModel& model, const Configuration& a, const Configuration& b,
                             core::Rng& rng) {
  constexpr double kPositionSpread = 0.25;  // [m]
  constexpr double kHeadingSpread = 0.3;    // [rad]
  std::vector<int> group = model.carriers();
  if (group.empty()) group = {0};
  const auto centre = [&](const Configuration& c) {
    core::Vec2 sum = core::Vec2::Zero();
    for (int i : group) sum += core::Vec2(c.actors[i].x, c.actors[i].y);
    return core::Vec2(sum / static_cast<double>(group.size()));
  };
  const core::Vec2 from = centre(a), to = centre(b);
  const core::Vec2 chord = to - from;
  const core::Vec2 target = 0.5 * (from + to) + core::Vec2(rng.uniform(-kPositionSpread, kPositionSpread),
                                                           rng.uniform(-kPositionSpread, kPositionSpread));
  // The group's mean heading at a turned onto the line a → b (the object's
  // yaw when the group faces opposite ways and has no mean heading).
  double heading = yaw_of(a.object_rotation);
  {
    core::Vec2 sum = core::Vec2::Zero();
    for (int i : group) sum += core::Vec2(std::cos(a.actors[i].theta), std::sin(a.actors[i].theta));
    if (sum.squaredNorm() > 1e-12) heading = std::atan2(sum.y(), sum.x());
  }
  const double along = chord.squaredNorm() > 0 ? std::atan2(chord.y(), chord.x()) : heading;
  const double turn = core::wrap_angle(along - heading + rng.uniform(-kHeadingSpread, kHeadingSpread));
  const Eigen::Rotation2Dd rotation(turn);
  // Only the group and the object move; other actors stay where a has them.
  Configuration q = a;
  for (int i : group) {
    Pose2& actor = q.actors[i];
    const core::Vec2 p = target + rotation * (core::Vec2(actor.x, actor.y) - from);
    actor = Pose2{p.x(), p.y(), core::wrap_angle(actor.theta + turn)};
  }
  const core::Vec2 o = target + rotation * (a.object_position.head<2>() - from);
  q.object_position = Vec3(o.x(), o.y(), a.object_position.z());
  q.object_rotation = (yaw_rotation(turn) * a.object_rotation).normalized();
  return q;
}

std::optional<Configuration> sample_linked(ModelData& data, const SamplerSettings& settings, core::Rng& rng) {
  const ReducedModel& model = data.model();
  const scenes::Scene& scene = model.scene();
  const Configuration start = model.start();
  const double start_yaw = yaw_of(start.object_rotation);
  const Quat start_tilt = (yaw_rotation(-start_yaw) * start.object_rotation).normalized();
  const Vec3& lo = model.bounds_min();
  const Vec3& hi = model.bounds_max();
  const auto relative_heading = [&](int a) { return -model.rest_hold_yaw(a); };
  // [m] the lowest a carried object is held (and its palms, per grasp).
  const double lowest_object = start.object_position.z() - model.settings().max_hold_drop;
  const auto lowest_palm = [&](const scenes::Grasp& grasp) {
    return lowest_object + (start.object_rotation * grasp.frame.translation()).z();
  };
  // Within the turn a carrier may hold the object at (the shared offset and
  // a carrier's own, below, add up to 1.25 times this).
  const double heading_spread = std::min(settings.heading_spread, model.settings().max_hold_turn / 1.25);
  const auto spread = [&] { return rng.uniform(-heading_spread, heading_spread); };
  // The object [m, base frame of carrier a] near its rest hold.
  const auto held_at = [&](int a) {
    const double r = model.settings().max_hold_shift * std::sqrt(rng.uniform());
    const double angle = rng.uniform(-core::kPi, core::kPi);
    return core::Vec2(model.rest_hold(a) + r * core::Vec2(std::cos(angle), std::sin(angle)));
  };
  // Several carriers walk side by side: their headings relative to the
  // object share one offset and each departs from it by at most a quarter
  // of the spread (independent offsets put porters at angles to each other
  // that local paths rarely join).
  const bool several = model.carriers().size() > 1;
  const auto own_offset = [&] { return rng.uniform(-heading_spread / 4, heading_spread / 4); };

  for (int attempt = 0; attempt < settings.attempts; ++attempt) {
    Configuration q;
    q.actors.resize(scene.actors.size());
    int anchored = -1;    // a carrier placed first, in a gap, when the bridge draw is taken
    double shared = 0.0;  // [rad] the carriers' common heading offset, when several
    if (!model.carriers().empty() && rng.uniform() < settings.bridge_fraction) {
      anchored = model.carriers()[rng.below(model.carriers().size())];
      const auto base = bridge_pose(data, anchored, lo, hi, rng);
      if (!base) continue;
      q.actors[anchored] = *base;
      // The object follows the anchored carrier: its yaw and horizontal
      // position near the rest hold, its height from a palm height drawn
      // inside the shell.
      const double offset = spread();
      shared = -offset;
      const Quat yaw = yaw_rotation(base->theta - relative_heading(anchored) + offset);
      // A tilted object keeps the drawn tilt, about the yaw tied to the carrier.
      const auto tilted = [&] {
        const Quat drawn = draw_rotation(model, start_tilt, rng);
        return (yaw * (yaw_rotation(-yaw_of(drawn)) * drawn)).normalized();
      };
      q.object_rotation = model.keep_horizontal() ? yaw : tilted();
      const auto grasp = std::find_if(scene.object.grasps.begin(), scene.object.grasps.end(),
                                      [&](const scenes::Grasp& g) { return g.actor == anchored; });
      const HandShell& shell = model.reach()[anchored].hand(grasp->hand);
      const core::Vec2 held = Eigen::Rotation2Dd(base->theta) * held_at(anchored);
      const double palm_z = rng.uniform(std::max(shell.z_min, lowest_palm(*grasp)), shell.z_max);
      q.object_position = Vec3(base->x + held.x(), base->y + held.y(),
                               palm_z - (q.object_rotation * grasp->frame.translation()).z());
    } else {
      q.object_rotation = draw_rotation(model, start_tilt, rng);
      double z_lo = -std::numeric_limits<double>::infinity(), z_hi = std::numeric_limits<double>::infinity();
      for (const scenes::Grasp& grasp : scene.object.grasps) {
        const double dz = (q.object_rotation * grasp.frame.translation()).z();
        const HandShell& shell = model.reach()[grasp.actor].hand(grasp.hand);
        z_lo = std::max(z_lo, shell.z_min - dz);
        z_hi = std::min(z_hi, shell.z_max - dz);
      }
      if (!scene.object.grasps.empty()) z_lo = std::max(z_lo, lowest_object);
      if (scene.object.grasps.empty()) z_lo = lo.z(), z_hi = hi.z();
      if (!(z_lo < z_hi)) continue;
      q.object_position =
          Vec3(rng.uniform(lo.x(), hi.x()), rng.uniform(lo.y(), hi.y()), rng.uniform(z_lo, z_hi));
    }
    const double yaw = yaw_of(q.object_rotation);
    if (several && anchored < 0) shared = spread();

    for (int a = 0; a < static_cast<int>(scene.actors.size()); ++a) {
      if (a == anchored) continue;
      const auto grasp = std::find_if(scene.object.grasps.begin(), scene.object.grasps.end(),
                                      [&](const scenes::Grasp& g) { return g.actor == a; });
      if (grasp == scene.object.grasps.end()) {
        const double r = scene.actors[a].radius;
        q.actors[a] = Pose2{rng.uniform(lo.x() + r, std::max(lo.x() + r, hi.x() - r)),
                            rng.uniform(lo.y() + r, std::max(lo.y() + r, hi.y() - r)),
                            rng.uniform(-core::kPi, core::kPi)};
        continue;
      }
      // The heading it had relative to the object at the start faces its
      // grasp points; the base then holds the object near its rest hold.
      const double theta =
          core::wrap_angle(yaw + relative_heading(a) + (several ? shared + own_offset() : spread()));
      const core::Vec2 held = Eigen::Rotation2Dd(theta) * held_at(a);
      q.actors[a] = Pose2{q.object_position.x() - held.x(), q.object_position.y() - held.y(), theta};
    }
    if (model.link_break(q)) continue;
    return q;
  }
  return std::nullopt;
}

}  // namespace eugene::planning
