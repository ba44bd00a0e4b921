#include "planning/reduced_model.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "scenes/floor_footprint.h"

namespace eugene::planning {
namespace {

// [m] the shortest lever a hold's turn is measured on (a grasp at the object's centre).
constexpr double kMinLever = 0.1;

using core::Transform;
using core::Vec3;
using scenes::Shape;

Shape inflated(const Shape& shape, double margin) {
  return std::visit(
      [&](const auto& s) -> Shape {
        using T = std::decay_t<decltype(s)>;
        if constexpr (std::is_same_v<T, scenes::Box>) {
          return scenes::Box{s.half_extents + Vec3::Constant(margin)};
        } else if constexpr (std::is_same_v<T, scenes::Cylinder>) {
          return scenes::Cylinder{s.radius + margin, s.height + 2 * margin};
        } else if constexpr (std::is_same_v<T, scenes::Sphere>) {
          return scenes::Sphere{s.radius + margin};
        } else if constexpr (std::is_same_v<T, scenes::Capsule>) {
          return scenes::Capsule{s.radius + margin, s.length};
        } else {
          return s;  // a mesh surface cannot be offset cheaply; it is checked as given
        }
      },
      shape);
}

// Corners of the shape's local bounding box [m, local].
std::vector<Vec3> local_corners(const Shape& shape) {
  Vec3 half = std::visit(
      [](const auto& s) -> Vec3 {
        using T = std::decay_t<decltype(s)>;
        if constexpr (std::is_same_v<T, scenes::Box>) return s.half_extents;
        if constexpr (std::is_same_v<T, scenes::Cylinder>) return Vec3(s.radius, s.radius, s.height / 2);
        if constexpr (std::is_same_v<T, scenes::Sphere>) return Vec3::Constant(s.radius);
        if constexpr (std::is_same_v<T, scenes::Capsule>)
          return Vec3(s.radius, s.radius, s.length / 2 + s.radius);
        return Vec3::Zero();
      },
      shape);
  Vec3 lo = -half, hi = half;
  if (const auto* mesh = std::get_if<scenes::TriangleMesh>(&shape)) {
    const scenes::Bounds b = scenes::bounds(*mesh);
    lo = b.min, hi = b.max;
  }
  std::vector<Vec3> corners;
  for (int i = 0; i < 8; ++i) {
    corners.emplace_back(i & 1 ? hi.x() : lo.x(), i & 2 ? hi.y() : lo.y(), i & 4 ? hi.z() : lo.z());
  }
  return corners;
}

Transform cylinder_pose(const Pose2& pose, double height) {
  Transform placed = Transform::Identity();
  placed.translation() = Vec3(pose.x, pose.y, 0.5 * height);
  return placed;
}

}  // namespace

std::string LinkBreak::describe(const scenes::Scene& scene) const {
  const std::string name =
      actor >= 0 && actor < static_cast<int>(scene.actors.size()) ? scene.actors[actor].name : "?";
  if (drop > 0.0)
    return "'" + name + "' holds the object " + std::to_string(drop) + " m lower than its hold allows";
  if (shift > 0.0) {
    return "'" + name + "' holds the object " + std::to_string(shift) +
           " m further from its start hold than planning allows";
  }
  if (turn > 0.0) {
    return "'" + name + "' holds the object turned " + std::to_string(core::rad_to_deg(turn)) +
           " deg beyond its start hold";
  }
  return "'" + name + "' " + (hand == scenes::Hand::kLeft ? "left" : "right") + " hand is " +
         std::to_string(-margin) + " m outside its reach";
}

std::string ModelSettings::validate() const {
  if (!(collision_margin >= 0 && collision_margin < 0.1)) return "collision_margin must be in [0, 0.1) m";
  if (!(max_tilt >= 0 && max_tilt <= core::kPi)) return "max_tilt must be in [0, pi]";
  if (!(max_hold_turn > 0 && max_hold_turn <= core::kPi)) return "max_hold_turn must be in (0, pi]";
  if (!(max_hold_shift >= 0)) return "max_hold_shift must be >= 0 m";
  if (!(max_hold_drop >= 0)) return "max_hold_drop must be >= 0 m";
  return {};
}

struct ReducedModel::Impl {
  scenes::Scene scene;
  std::vector<ReachModel> reach;
  ModelSettings settings;
  scenes::CollisionWorld world;
  // The actors' cylinders are checked on the environment's floor footprint
  // (one per distinct actor height) and, for the bodies it does not slice,
  // on a world of those alone: the cylinder check is the planner's most
  // frequent query, and GJK against every nearby mesh triangle dominated it.
  std::vector<scenes::FloorFootprint> footprints;
  std::vector<int> footprint_of_actor;
  scenes::CollisionWorld unsliced;
  std::vector<int> carriers;
  std::vector<char> is_carrier;
  // Per actor, the object's yaw [rad] and horizontal position [m] relative
  // to its base frame at the start: its rest hold.
  std::vector<double> rest_hold_yaw;
  std::vector<core::Vec2> rest_hold;
  Vec3 bounds_min, bounds_max;
  double object_radius = 0.0;
};

// [0] nominal geometry, [1] inflated by the collision margin.
struct ModelData::Probes {
  std::array<std::vector<scenes::Probe>, 2> actors, parts;
  std::optional<std::string_view> actor_hit(const ReducedModel::Impl& m, int actor, const Pose2& base,
                                            int variant);
};

std::optional<std::string_view> ModelData::Probes::actor_hit(const ReducedModel::Impl& m, int actor,
                                                             const Pose2& base, int variant) {
  const scenes::Actor& a = m.scene.actors[actor];
  const double radius = a.radius + (variant == 1 ? m.settings.collision_margin : 0.0);
  if (auto body = m.footprints[m.footprint_of_actor[actor]].disc_hits(core::Vec2(base.x, base.y), radius)) {
    return m.scene.environment[*body].name;
  }
  if (m.unsliced.size() == 0) return std::nullopt;
  return m.unsliced.collides(actors[variant][actor], cylinder_pose(base, a.height));
}

ReducedModel::ReducedModel(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
ReducedModel::ReducedModel(ReducedModel&&) noexcept = default;
ReducedModel& ReducedModel::operator=(ReducedModel&&) noexcept = default;
ReducedModel::~ReducedModel() = default;

core::Result<std::shared_ptr<const ReducedModel>> ReducedModel::make(const scenes::Scene& scene,
                                                                     std::vector<ReachModel> reach,
                                                                     const ModelSettings& settings) {
  if (auto reason = settings.validate(); !reason.empty()) {
    return core::fail(core::ErrorCode::kBadInput, "model settings: " + reason);
  }
  if (reach.size() != scene.actors.size()) {
    return core::fail(core::ErrorCode::kBadInput, "reduced model: one reach model per actor is needed");
  }
  for (const ReachModel& r : reach) {
    if (auto reason = r.validate(); !reason.empty()) {
      return core::fail(core::ErrorCode::kBadInput, "reach model: " + reason);
    }
  }
  if (scene.object.parts.empty())
    return core::fail(core::ErrorCode::kBadInput, "reduced model: object has no parts");
  auto world = scenes::CollisionWorld::build(scene.environment);
  if (!world) return std::unexpected(world.error());
  std::vector<scenes::FloorFootprint> footprints;
  std::vector<int> footprint_of_actor;
  std::vector<double> heights;
  for (const scenes::Actor& actor : scene.actors) {
    auto known = std::find(heights.begin(), heights.end(), actor.height);
    if (known == heights.end()) {
      heights.push_back(actor.height);
      footprints.push_back(scenes::FloorFootprint::build(scene.environment, 0.0, actor.height));
      known = heights.end() - 1;
    }
    footprint_of_actor.push_back(static_cast<int>(known - heights.begin()));
  }
  std::vector<scenes::Body> unsliced_bodies;
  if (!footprints.empty()) {
    for (std::size_t b : footprints.front().not_sliced()) unsliced_bodies.push_back(scene.environment[b]);
  }
  auto unsliced = scenes::CollisionWorld::build(std::move(unsliced_bodies));
  if (!unsliced) return std::unexpected(unsliced.error());
  auto impl = std::make_unique<Impl>(Impl{scene,
                                          std::move(reach),
                                          settings,
                                          std::move(*world),
                                          std::move(footprints),
                                          std::move(footprint_of_actor),
                                          std::move(*unsliced),
                                          {},
                                          {},
                                          {},
                                          {},
                                          {},
                                          {},
                                          0.0});

  impl->is_carrier.assign(scene.actors.size(), 0);
  for (const scenes::Grasp& grasp : scene.object.grasps) {
    if (grasp.actor < 0 || grasp.actor >= static_cast<int>(scene.actors.size())) {
      return core::fail(core::ErrorCode::kBadInput, "reduced model: a grasp names an unknown actor");
    }
    impl->is_carrier[grasp.actor] = 1;
  }
  const double object_yaw = yaw_of(core::Quat(scene.object.start.rotation()));
  for (int a = 0; a < static_cast<int>(scene.actors.size()); ++a) {
    if (impl->is_carrier[a]) impl->carriers.push_back(a);
    const scenes::PlanarPose& base = scene.actors[a].start;
    impl->rest_hold_yaw.push_back(core::wrap_angle(object_yaw - base.heading));
    const Vec3 d = scene.object.start.translation() - Vec3(base.x, base.y, 0.0);
    const double c = std::cos(base.heading), s = std::sin(base.heading);
    impl->rest_hold.emplace_back(c * d.x() + s * d.y(), -s * d.x() + c * d.y());
  }

  Vec3 lo = Vec3::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
  const auto include = [&](const Vec3& p) { lo = lo.cwiseMin(p), hi = hi.cwiseMax(p); };
  for (const scenes::Body& body : scene.environment) {
    for (const Vec3& c : local_corners(body.shape)) include(body.pose * c);
  }
  for (const scenes::Actor& actor : scene.actors) {
    include(Vec3(actor.start.x, actor.start.y, 0.0));
    include(Vec3(actor.goal.x, actor.goal.y, actor.height));
  }
  include(scene.object.start.translation());
  include(scene.object.goal.translation());
  impl->bounds_min = lo, impl->bounds_max = hi;

  for (const scenes::Body& part : scene.object.parts) {
    for (const Vec3& c : local_corners(part.shape)) {
      impl->object_radius = std::max(impl->object_radius, (part.pose * c).norm());
    }
  }
  std::shared_ptr<const ReducedModel> model(new ReducedModel(std::move(impl)));
  // The shapes are checked here, where the model is made, not at its first query.
  if (auto data = ModelData::make(*model); !data) return std::unexpected(data.error());
  return model;
}

ModelData::ModelData(const ReducedModel& model, std::unique_ptr<Probes> probes)
    : model_(&model), probes_(std::move(probes)) {}
ModelData::ModelData(ModelData&&) noexcept = default;
ModelData& ModelData::operator=(ModelData&&) noexcept = default;
ModelData::~ModelData() = default;

core::Result<ModelData> ModelData::make(const ReducedModel& model) {
  const scenes::Scene& scene = model.scene();
  auto probes = std::make_unique<Probes>();
  for (int variant = 0; variant < 2; ++variant) {
    const double margin = variant == 0 ? 0.0 : model.settings().collision_margin;
    for (const scenes::Actor& actor : scene.actors) {
      auto probe = scenes::Probe::make(scenes::Cylinder{actor.radius + margin, actor.height});
      if (!probe) return std::unexpected(probe.error());
      probes->actors[variant].push_back(std::move(*probe));
    }
    for (const scenes::Body& part : scene.object.parts) {
      auto probe = scenes::Probe::make(inflated(part.shape, margin));
      if (!probe) return std::unexpected(probe.error());
      probes->parts[variant].push_back(std::move(*probe));
    }
  }
  return ModelData(model, std::move(probes));
}

const scenes::Scene& ReducedModel::scene() const { return impl_->scene; }
const std::vector<ReachModel>& ReducedModel::reach() const { return impl_->reach; }
const ModelSettings& ReducedModel::settings() const { return impl_->settings; }
bool ReducedModel::keep_horizontal() const { return impl_->scene.object.keep_horizontal; }
int ReducedModel::actor_count() const { return static_cast<int>(impl_->scene.actors.size()); }
double ReducedModel::object_radius() const { return impl_->object_radius; }
const std::vector<int>& ReducedModel::carriers() const { return impl_->carriers; }
const core::Vec2& ReducedModel::rest_hold(int actor) const { return impl_->rest_hold[actor]; }
double ReducedModel::rest_hold_yaw(int actor) const { return impl_->rest_hold_yaw[actor]; }
const Vec3& ReducedModel::bounds_min() const { return impl_->bounds_min; }
const Vec3& ReducedModel::bounds_max() const { return impl_->bounds_max; }
const scenes::CollisionWorld& ReducedModel::world() const { return impl_->world; }

namespace {
Configuration from_scene(const scenes::Scene& scene, bool goal) {
  Configuration q;
  for (const scenes::Actor& actor : scene.actors) {
    const scenes::PlanarPose& p = goal ? actor.goal : actor.start;
    q.actors.push_back(Pose2{p.x, p.y, core::wrap_angle(p.heading)});
  }
  const Transform& t = goal ? scene.object.goal : scene.object.start;
  q.object_position = t.translation();
  q.object_rotation = core::Quat(t.rotation()).normalized();
  return q;
}
}  // namespace

Configuration ReducedModel::start() const { return from_scene(impl_->scene, false); }
Configuration ReducedModel::goal() const { return from_scene(impl_->scene, true); }

Transform ReducedModel::object_pose(const Configuration& q) const {
  Transform pose = Transform::Identity();
  pose.linear() = q.object_rotation.toRotationMatrix();
  pose.translation() = q.object_position;
  return pose;
}

Vec3 ReducedModel::grasp_position(const Configuration& q, const scenes::Grasp& grasp) const {
  return object_pose(q) * grasp.frame.translation();
}

std::optional<Contact> ModelData::collision(const Configuration& q, bool with_margin) {
  const ReducedModel::Impl& m = *model_->impl_;
  Probes& probes = *probes_;
  const int variant = with_margin ? 1 : 0;
  const double margin = with_margin ? m.settings.collision_margin : 0.0;
  const auto& actors = m.scene.actors;
  for (std::size_t a = 0; a < actors.size(); ++a) {
    if (auto hit = probes.actor_hit(m, static_cast<int>(a), q.actors[a], variant)) {
      return Contact{actors[a].name, std::string(*hit)};
    }
  }
  for (std::size_t a = 0; a < actors.size(); ++a) {
    for (std::size_t b = a + 1; b < actors.size(); ++b) {
      const double d = std::hypot(q.actors[a].x - q.actors[b].x, q.actors[a].y - q.actors[b].y);
      if (d < actors[a].radius + actors[b].radius + 2 * margin)
        return Contact{actors[a].name, actors[b].name};
    }
  }
  const Transform object = model_->object_pose(q);
  const auto& parts = m.scene.object.parts;
  for (std::size_t p = 0; p < parts.size(); ++p) {
    const Transform placed = object * parts[p].pose;
    const auto part_name = [&] {
      return m.scene.object.name + (parts[p].name.empty() ? "" : "/" + parts[p].name);
    };
    if (auto hit = m.world.collides(probes.parts[variant][p], placed)) {
      return Contact{part_name(), std::string(*hit)};
    }
    for (std::size_t a = 0; a < actors.size(); ++a) {
      if (m.is_carrier[a]) continue;  // carriers hold the object: contact with them is the grasp
      if (scenes::collide(probes.parts[variant][p], placed, probes.actors[variant][a],
                          cylinder_pose(q.actors[a], actors[a].height))) {
        return Contact{part_name(), actors[a].name};
      }
    }
  }
  return std::nullopt;
}

bool ModelData::actor_collides(int actor, const Pose2& base) {
  return probes_->actor_hit(*model_->impl_, actor, base, 1).has_value();
}

std::optional<LinkBreak> ReducedModel::link_break(const Configuration& q) const {
  std::optional<LinkBreak> worst;
  const Transform object = object_pose(q);
  for (const scenes::Grasp& grasp : impl_->scene.object.grasps) {
    const Pose2& base = q.actors[grasp.actor];
    const Vec3 palm = object * grasp.frame.translation();
    const double c = std::cos(base.theta), s = std::sin(base.theta);
    const double dx = palm.x() - base.x, dy = palm.y() - base.y;
    const Vec3 local(c * dx + s * dy, -s * dx + c * dy, palm.z());
    const double margin = impl_->reach[grasp.actor].hand(grasp.hand).margin(local);
    if (margin < 0 && (!worst || margin < worst->margin)) worst = LinkBreak{grasp.actor, grasp.hand, margin};
    // The hold's turn as a distance: how far the palm would move turning back.
    const double turn = std::abs(core::wrap_angle(yaw_of(q.object_rotation) - base.theta -
                                                  impl_->rest_hold_yaw[grasp.actor])) -
                        impl_->settings.max_hold_turn;
    const Vec3 lever = grasp.frame.translation();
    const double turn_margin = -turn * std::max(kMinLever, std::hypot(lever.x(), lever.y()));
    if (turn > 0 && (!worst || turn_margin < worst->margin))
      worst = LinkBreak{grasp.actor, grasp.hand, turn_margin, turn};
    const double ox = q.object_position.x() - base.x, oy = q.object_position.y() - base.y;
    const double shift = std::hypot(c * ox + s * oy - impl_->rest_hold[grasp.actor].x(),
                                    -s * ox + c * oy - impl_->rest_hold[grasp.actor].y()) -
                         impl_->settings.max_hold_shift;
    if (shift > 0 && (!worst || -shift < worst->margin))
      worst = LinkBreak{grasp.actor, grasp.hand, -shift, 0.0, shift};
    const double drop =
        impl_->scene.object.start.translation().z() - impl_->settings.max_hold_drop - q.object_position.z();
    if (drop > 0 && (!worst || -drop < worst->margin))
      worst = LinkBreak{grasp.actor, grasp.hand, -drop, 0.0, 0.0, drop};
  }
  return worst;
}

double yaw_of(const core::Quat& rotation) {
  const Vec3 x = rotation * Vec3::UnitX();
  return std::atan2(x.y(), x.x());
}

}  // namespace eugene::planning
