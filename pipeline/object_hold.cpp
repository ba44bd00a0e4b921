#include "pipeline/object_hold.h"

#include <algorithm>
#include <cmath>

#include "planning/reduced_model.h"

namespace eugene::pipeline {
namespace {

struct Hold {
  core::Vec3 position;  // [m, base frame]
  double yaw = 0.0;     // [rad]
};

Hold hold_of(const core::Transform& object, const core::Vec2& base, double heading) {
  const core::Vec3 d = object.translation() - core::Vec3(base.x(), base.y(), 0.0);
  const double c = std::cos(heading), s = std::sin(heading);
  return {core::Vec3(c * d.x() + s * d.y(), -s * d.x() + c * d.y(), d.z()),
          core::wrap_angle(planning::yaw_of(core::Quat(object.linear())) - heading)};
}

}  // namespace

ObjectHold object_hold(const Animation& animation, const planning::TimedPath& timed,
                       const scenes::Scene& scene, int actor) {
  ObjectHold figure;
  const scenes::PlanarPose& start = scene.actors[actor].start;
  const Hold rest = hold_of(scene.object.start, core::Vec2(start.x, start.y), start.heading);
  for (int f = 0; f < animation.frame_count(); ++f) {
    const locomotion::TrajectorySample& base = timed.actors[actor].samples[f];
    const Hold now = hold_of(animation.object[f], base.position, base.heading);
    const double shift = (now.position - rest.position).head<2>().norm();
    const double rise = now.position.z() - rest.position.z();
    const double turn = core::rad_to_deg(std::abs(core::wrap_angle(now.yaw - rest.yaw)));
    figure.max_shift_m = std::max(figure.max_shift_m, shift);
    figure.max_rise_m = std::max(figure.max_rise_m, rise);
    figure.max_drop_m = std::max(figure.max_drop_m, -rise);
    figure.max_turn_deg = std::max(figure.max_turn_deg, turn);
    if (shift <= kRestHoldShift && std::abs(rise) <= kRestHoldShift && turn <= kRestHoldTurnDeg) continue;
    ++figure.frames_off_rest;
    if (!figure.runs_off_rest.empty() && figure.runs_off_rest.back()[1] == f - 1) {
      figure.runs_off_rest.back()[1] = f;
    } else {
      figure.runs_off_rest.push_back({f, f});
    }
  }
  return figure;
}

}  // namespace eugene::pipeline
