#include "scenes/scene_parts.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>
#include <string>

#include "scenes/mesh_check.h"
#include "scenes/mesh_import.h"
#include "scenes/resource_path.h"

namespace eugene::scenes::scene_parts {

namespace fs = std::filesystem;
using core::Result;
using core::Transform;
using core::Vec3;

Result<Transform> read_pose(Loader& loader, Fields& parent, const std::string& key, bool required) {
  if (!parent.has(key)) {
    parent.take(key);
    if (required) return parent.error(key, "missing required field");
    return Transform::Identity();
  }
  auto fields = parent.map(key);
  if (!fields) return std::unexpected(fields.error());
  auto position = fields->numbers("position", 3, kCoordinate, loader.metres_per_unit);
  if (!position) return std::unexpected(position.error());
  std::vector<double> rpy{0.0, 0.0, 0.0};
  if (fields->has("rpy")) {
    auto angles = fields->numbers("rpy", 3, kAngle);
    if (!angles) return std::unexpected(angles.error());
    rpy = *angles;
  }
  if (auto done = fields->finish(); !done) return std::unexpected(done.error());
  Transform pose = Transform::Identity();
  pose.translation() = Vec3((*position)[0], (*position)[1], (*position)[2]);
  // Roll about X, then pitch about Y, then yaw about Z, all in the world frame.
  pose.linear() = (Eigen::AngleAxisd(core::deg_to_rad(rpy[2]), Vec3::UnitZ()) *
                   Eigen::AngleAxisd(core::deg_to_rad(rpy[1]), Vec3::UnitY()) *
                   Eigen::AngleAxisd(core::deg_to_rad(rpy[0]), Vec3::UnitX()))
                      .toRotationMatrix();
  return pose;
}

namespace {

Result<Shape> read_mesh(Loader& loader, Fields& fields) {
  auto file = fields.text("file");
  if (!file) return std::unexpected(file.error());
  auto path =
      resolve_resource(*file, ResourceRoots{loader.base_dir, "scene", loader.search_path}, "mesh file");
  if (!path) return fields.error("file", path.error());
  auto scale = fields.number("scale", kMeshScale, 1.0, 1.0);
  if (!scale) return std::unexpected(scale.error());
  auto up = fields.text("up", "auto");
  if (!up) return std::unexpected(up.error());
  MeshImportSettings settings;
  if (*up == "y") {
    settings.up_axis = MeshUpAxis::kY;
  } else if (*up == "z") {
    settings.up_axis = MeshUpAxis::kZ;
  } else if (*up != "auto") {
    return fields.error("up", "expected auto, y or z");
  }
  settings.metres_per_unit = *scale;
  settings.max_coordinate = kCoordinate.max;
  settings.max_triangles = std::min(settings.max_triangles, kMaxSceneTriangles - loader.triangles);
  if (auto done = fields.finish(); !done) return std::unexpected(done.error());
  settings.triangle_cap_note = "a scene's meshes may hold " + std::to_string(kMaxSceneTriangles) + " in all";
  std::error_code ec;
  const auto key =
      std::tuple{fs::weakly_canonical(*path, ec).string(), *scale, static_cast<int>(settings.up_axis)};
  auto known = loader.imported.find(key);
  if (known == loader.imported.end()) {
    if (loader.imported.size() >= kMaxMeshFiles)
      return fields.error("file", "more than " + std::to_string(kMaxMeshFiles) + " mesh files in one scene");
    auto mesh = import_mesh(*path, settings);
    if (!mesh) return fields.error("file", "'" + path->string() + "': " + mesh.error().message);
    known = loader.imported.emplace(key, std::move(*mesh)).first;
  }
  if (known->second.triangles.size() > kMaxSceneTriangles - loader.triangles)
    return fields.error("file", "'" + path->string() + "': the scene's meshes would hold more than " +
                                    std::to_string(kMaxSceneTriangles) + " triangles");
  loader.triangles += known->second.triangles.size();
  return Shape(known->second);
}

// Exactly one of box, cylinder, sphere, capsule, mesh.

Result<Shape> read_shape(Loader& loader, Fields& fields) {
  static const char* const kKinds[] = {"box", "cylinder", "sphere", "capsule", "mesh"};
  std::string kind;
  for (const char* candidate : kKinds) {
    if (!fields.has(candidate)) continue;
    if (!kind.empty()) return fields.error(candidate, "a body has one shape; " + kind + " is already given");
    kind = candidate;
  }
  if (kind.empty())
    return fields.error("box", "missing shape: give one of box, cylinder, sphere, capsule, mesh");
  auto shape_fields = fields.map(kind);
  if (!shape_fields) return std::unexpected(shape_fields.error());
  Fields& f = *shape_fields;
  const double unit = loader.metres_per_unit;
  Shape shape;
  if (kind == "mesh") {
    return read_mesh(loader, f);
  } else if (kind == "box") {
    auto size = f.numbers("size", 3, kSize, unit);
    if (!size) return std::unexpected(size.error());
    shape = Box{0.5 * Vec3((*size)[0], (*size)[1], (*size)[2])};
  } else {
    auto radius = f.number("radius", kSize, unit);
    if (!radius) return std::unexpected(radius.error());
    if (kind == "sphere") {
      shape = Sphere{*radius};
    } else if (kind == "cylinder") {
      auto height = f.number("height", kSize, unit);
      if (!height) return std::unexpected(height.error());
      shape = Cylinder{*radius, *height};
    } else {
      auto length = f.number("length", kSize, unit);
      if (!length) return std::unexpected(length.error());
      shape = Capsule{*radius, *length};
    }
  }
  if (auto done = f.finish(); !done) return std::unexpected(done.error());
  return shape;
}

}  // namespace

Result<Body> read_body(Loader& loader, const YAML::Node& node, const std::string& path, bool name_required) {
  auto fields = Fields::of(loader.context, node, path);
  if (!fields) return std::unexpected(fields.error());
  Body body;
  auto name = fields->text("name", name_required ? std::nullopt : std::optional<std::string>(path));
  if (!name) return std::unexpected(name.error());
  body.name = *name;
  auto shape = read_shape(loader, *fields);
  if (!shape) return std::unexpected(shape.error());
  body.shape = std::move(*shape);
  auto pose = read_pose(loader, *fields, "pose", false);
  if (!pose) return std::unexpected(pose.error());
  body.pose = *pose;
  if (auto done = fields->finish(); !done) return std::unexpected(done.error());
  return body;
}

namespace {

Result<PlanarPose> read_planar(Loader& loader, Fields& fields, const std::string& key) {
  // x and y in the file's length unit, the heading in degrees whatever it is.
  constexpr Range kFinite{-std::numeric_limits<double>::max(), std::numeric_limits<double>::max(), ""};
  auto values = fields.numbers(key, 3, kFinite);
  if (!values) return std::unexpected(values.error());
  const double x = (*values)[0] * loader.metres_per_unit, y = (*values)[1] * loader.metres_per_unit;
  const double heading = (*values)[2];
  if (!(std::abs(x) <= kCoordinate.max && std::abs(y) <= kCoordinate.max))
    return fields.error(key, "x and y must be within -1e+06 .. 1e+06 m");
  if (!(std::abs(heading) <= kAngle.max))
    return fields.error(key, "the heading must be within -3600 .. 3600 deg");
  return PlanarPose{x, y, core::wrap_angle(core::deg_to_rad(heading))};
}

}  // namespace

Result<Actor> read_actor(Loader& loader, const YAML::Node& node, int index) {
  const std::string path = "actors[" + std::to_string(index) + "]";
  auto fields = Fields::of(loader.context, node, path);
  if (!fields) return std::unexpected(fields.error());
  Actor actor;
  actor.line = fields->line();
  auto name = fields->text("name");
  if (!name) return std::unexpected(name.error());
  // Exports name an actor's joints "<actor>:<joint>".
  if (name->find(':') != std::string::npos) return fields->error("name", "must not contain ':'");
  // It also names the actor's BVH file in the output folder: a plain file
  // name, never a path.
  if (name->empty() || name->find_first_of("/\\") != std::string::npos || name->front() == '.')
    return fields->error("name", "must be a plain file name (no '/', '\\', no leading '.')");
  actor.name = *name;
  auto kind = fields->text("kind", "human");
  if (!kind) return std::unexpected(kind.error());
  if (*kind != "human") return fields->error("kind", "'" + *kind + "' is not supported (human)");
  auto library = fields->text("motion_library");
  if (!library) return std::unexpected(library.error());
  std::error_code ec;
  actor.motion_library = fs::weakly_canonical(loader.base_dir / *library, ec);
  if (ec) return fields->error("motion_library", "folder '" + *library + "': " + ec.message());
  if (!fs::is_directory(actor.motion_library, ec)) {
    return fields->error("motion_library", "folder '" + actor.motion_library.string() + "' does not exist");
  }
  const double unit = loader.metres_per_unit;
  auto radius = fields->number("radius", kActorRadius, unit, actor.radius);
  auto height = fields->number("height", kActorHeight, unit, actor.height);
  if (!radius) return std::unexpected(radius.error());
  if (!height) return std::unexpected(height.error());
  actor.radius = *radius;
  actor.height = *height;
  auto phase = fields->number("gait_phase", kGaitPhase, 1.0, default_gait_phase(index));
  if (!phase) return std::unexpected(phase.error());
  actor.gait_phase = *phase - std::floor(*phase);
  if (fields->has("limits")) {
    auto limits = fields->map("limits");
    if (!limits) return std::unexpected(limits.error());
    ActorLimits& l = actor.limits;
    auto speed = limits->number("max_speed", kSpeed, unit, l.max_speed);
    auto accel = limits->number("max_acceleration", kAcceleration, unit, l.max_acceleration);
    auto turn = limits->number("max_turn_rate", kTurnRate, 1.0, core::rad_to_deg(l.max_turn_rate));
    auto turn_accel = limits->number("max_turn_acceleration", kTurnAcceleration, 1.0,
                                     core::rad_to_deg(l.max_turn_acceleration));
    for (const auto* value : {&speed, &accel, &turn, &turn_accel}) {
      if (!*value) return std::unexpected(value->error());
    }
    l = ActorLimits{*speed, *accel, core::deg_to_rad(*turn), core::deg_to_rad(*turn_accel)};
    if (auto done = limits->finish(); !done) return std::unexpected(done.error());
  }
  auto start = read_planar(loader, *fields, "start");
  if (!start) return std::unexpected(start.error());
  auto goal = read_planar(loader, *fields, "goal");
  if (!goal) return std::unexpected(goal.error());
  actor.start = *start;
  actor.goal = *goal;
  if (auto done = fields->finish(); !done) return std::unexpected(done.error());
  return actor;
}

Result<CarriedObject> read_object(Loader& loader, Fields& top, const std::vector<Actor>& actors) {
  auto fields = top.map("object");
  if (!fields) return std::unexpected(fields.error());
  CarriedObject object;
  object.line = fields->line();
  auto name = fields->text("name");
  if (!name) return std::unexpected(name.error());
  object.name = *name;
  const YAML::Node parts = fields->take("parts");
  if (!parts || !parts.IsSequence() || parts.size() == 0) {
    return fields->error("parts", "expected a non-empty list of bodies");
  }
  if (parts.size() > kMaxBodies)
    return fields->error("parts", "more than " + std::to_string(kMaxBodies) + " bodies");
  for (std::size_t i = 0; i < parts.size(); ++i) {
    auto part = read_body(loader, parts[i], fields->path("parts") + "[" + std::to_string(i) + "]", false);
    if (!part) return std::unexpected(part.error());
    object.parts.push_back(std::move(*part));
  }
  auto start = read_pose(loader, *fields, "start", true);
  if (!start) return std::unexpected(start.error());
  auto goal = read_pose(loader, *fields, "goal", true);
  if (!goal) return std::unexpected(goal.error());
  object.start = *start;
  object.goal = *goal;
  if (const YAML::Node constraints = fields->take("constraints")) {
    if (!constraints.IsSequence()) return fields->error("constraints", "expected a list");
    for (const auto& item : constraints) {
      if (!item.IsScalar() || item.Scalar() != "keep_horizontal") {
        return key_error(loader.context, item, fields->path("constraints"),
                         "unknown constraint (known: keep_horizontal)");
      }
      object.keep_horizontal = true;
    }
  }
  if (object.keep_horizontal) {
    for (const auto* pose : {&object.start, &object.goal}) {
      const Vec3 up = pose->linear() * Vec3::UnitZ();
      if (up.z() < 1.0 - 1e-9) {
        return fields->error(pose == &object.start ? "start" : "goal",
                             "keep_horizontal needs zero roll and pitch");
      }
    }
  }
  const YAML::Node grasps = fields->take("grasps");
  if (!grasps || !grasps.IsSequence() || grasps.size() == 0) {
    return fields->error("grasps", "expected a list with one grasp per hand of each carrier");
  }
  std::set<std::pair<int, int>> hands;
  for (std::size_t i = 0; i < grasps.size(); ++i) {
    auto grasp_fields =
        Fields::of(loader.context, grasps[i], fields->path("grasps") + "[" + std::to_string(i) + "]");
    if (!grasp_fields) return std::unexpected(grasp_fields.error());
    Grasp grasp;
    auto actor = grasp_fields->text("actor");
    if (!actor) return std::unexpected(actor.error());
    grasp.actor = -1;
    for (std::size_t a = 0; a < actors.size(); ++a) {
      if (actors[a].name == *actor) grasp.actor = static_cast<int>(a);
    }
    if (grasp.actor < 0) return grasp_fields->error("actor", "no actor named '" + *actor + "'");
    auto hand = grasp_fields->text("hand");
    if (!hand) return std::unexpected(hand.error());
    if (*hand != "left" && *hand != "right") return grasp_fields->error("hand", "expected left or right");
    grasp.hand = *hand == "left" ? Hand::kLeft : Hand::kRight;
    if (!hands.insert({grasp.actor, static_cast<int>(grasp.hand)}).second) {
      return grasp_fields->error("hand", "this hand of '" + *actor + "' already holds the object");
    }
    auto frame = read_pose(loader, *grasp_fields, "frame", true);
    if (!frame) return std::unexpected(frame.error());
    grasp.frame = *frame;
    if (auto done = grasp_fields->finish(); !done) return std::unexpected(done.error());
    object.grasps.push_back(grasp);
  }
  if (auto done = fields->finish(); !done) return std::unexpected(done.error());
  return object;
}

}  // namespace eugene::scenes::scene_parts
