#include "scenes/scene_loader.h"

#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <set>
#include <sstream>
#include <vector>

#include "core/files.h"
#include "scenes/collision_world.h"
#include "scenes/mesh_check.h"
#include "scenes/mesh_import.h"
#include "scenes/yaml_fields.h"

namespace eugene::scenes {
namespace {

namespace fs = std::filesystem;
using core::Result;
using core::Transform;
using core::Vec3;

// First pass over the YAML events: bounds node count and depth, refuses
// aliases (an alias bomb expands exponentially) and keys given twice in one
// mapping (yaml-cpp would keep the first silently), before a tree is built.
class EventGuard : public YAML::EventHandler {
 public:
  explicit EventGuard(const SceneLimits& limits) : limits_(limits) {}

  std::string problem;
  int problem_line = 0;
  int document_line = 0;  // where the last document started, 1-based

  void OnDocumentStart(const YAML::Mark& mark) override { document_line = mark.line + 1; }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark& mark, YAML::anchor_t) override { node(mark, nullptr); }
  void OnAlias(const YAML::Mark& mark, YAML::anchor_t) override {
    flag(mark, "YAML aliases are not allowed in scene files");
  }
  void OnScalar(const YAML::Mark& mark, const std::string&, YAML::anchor_t,
                const std::string& value) override {
    node(mark, &value);
  }
  void OnSequenceStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t,
                       YAML::EmitterStyle::value) override {
    open(mark, false);
  }
  void OnSequenceEnd() override { levels_.pop_back(); }
  void OnMapStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t,
                  YAML::EmitterStyle::value) override {
    open(mark, true);
  }
  void OnMapEnd() override { levels_.pop_back(); }

 private:
  struct Level {
    bool map = false;
    bool key_next = true;             // in a map: the next node is a key
    std::map<std::string, int> keys;  // in a map: each key's line
  };

  void flag(const YAML::Mark& mark, const std::string& reason) {
    if (problem.empty()) {
      problem = reason;
      problem_line = mark.line + 1;
    }
  }
  // Every node: counted, and in a map every other one is a key.
  void node(const YAML::Mark& mark, const std::string* scalar) {
    if (++nodes_ > limits_.max_nodes)
      flag(mark, "more than " + std::to_string(limits_.max_nodes) + " YAML nodes");
    if (levels_.empty() || !levels_.back().map) return;
    Level& level = levels_.back();
    if (level.key_next && scalar != nullptr) {
      const auto [it, fresh] = level.keys.emplace(*scalar, mark.line + 1);
      if (!fresh)
        flag(mark, "key '" + *scalar + "' is given twice in one mapping (first on line " +
                       std::to_string(it->second) + ")");
    }
    level.key_next = !level.key_next;
  }
  void open(const YAML::Mark& mark, bool map) {
    node(mark, nullptr);
    levels_.push_back({map, true, {}});
    if (levels_.size() > static_cast<std::size_t>(limits_.max_depth))
      flag(mark, "nested deeper than " + std::to_string(limits_.max_depth) + " levels");
  }

  const SceneLimits& limits_;
  std::size_t nodes_ = 0;
  std::vector<Level> levels_;
};

// The range of every number of the schema (docs/scene-format.md), in SI.
// Coordinates stay far below where FCL's bounding-volume arithmetic
// overflows (~1e154), and rates keep trajectories to a bounded frame count.
constexpr Range kCoordinate{-1e6, 1e6, " m"};
constexpr Range kSize{1e-6, 1e5, " m"};
constexpr Range kAngle{-3600.0, 3600.0, " deg"};
constexpr Range kMeshScale{1e-9, 1e6, ""};
constexpr Range kFps{1.0, 240.0, " frames/s"};
constexpr Range kActorRadius{0.05, 5.0, " m"};
constexpr Range kActorHeight{0.3, 5.0, " m"};
constexpr Range kSpeed{0.05, 10.0, " m/s"};
constexpr Range kAcceleration{0.05, 50.0, " m/s^2"};
constexpr Range kTurnRate{1.0, 3600.0, " deg/s"};
constexpr Range kTurnAcceleration{1.0, 36000.0, " deg/s^2"};
constexpr Range kTimeBudget{0.01, 86400.0, " s"};
constexpr Range kResolution{0.001, 0.5, " m"};
constexpr Range kFov{1.0, 170.0, " deg"};
constexpr std::size_t kMaxActors = 16;
// All meshes of a scene together: FCL's bounding-volume trees take some
// 700 bytes a triangle, so this keeps a scene within about 1.5 GB.
constexpr std::size_t kMaxSceneTriangles = 2'000'000;

struct Loader {
  YamlContext context;
  fs::path base_dir;
  std::vector<fs::path> search_path;
  double metres_per_unit = 1.0;
  std::size_t triangles = 0;  // in the meshes read so far
};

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

// Whether `path` (absolute, normal) lies in `dir` or below it, lexically.
bool lies_in(const fs::path& path, const fs::path& dir) {
  std::error_code ec;
  const fs::path root = fs::absolute(dir, ec).lexically_normal();
  const auto [r, p] = std::mismatch(root.begin(), root.end(), path.begin(), path.end());
  return !ec && (r == root.end() || (std::next(r) == root.end() && r->empty()));
}

// An existing file, or why not; never throws (a symbolic-link loop is a reason).
std::string file_problem(const fs::path& path) {
  std::error_code ec;
  const fs::file_status status = fs::status(path, ec);
  if (ec && ec != std::errc::no_such_file_or_directory) return ec.message();
  if (!fs::exists(status)) return "does not exist";
  if (!fs::is_regular_file(status)) return "is not a regular file";
  return {};
}

// Mesh paths stay inside the scene file's folder tree or a search-path
// folder: a scene (perhaps someone else's) names meshes, not arbitrary files.
Result<fs::path> resolve_mesh_path(const Loader& loader, const Fields& fields, const std::string& key,
                                   const std::string& uri) {
  for (const std::string scheme : {"package://", "model://"}) {
    if (!uri.starts_with(scheme)) continue;
    const std::string rest = uri.substr(scheme.size());
    if (!reference_inside(rest)) return fields.error(key, "'" + uri + "' leaves the search path");
    for (const fs::path& dir : loader.search_path) {
      const fs::path candidate = dir / rest;
      const std::string problem = file_problem(candidate);
      if (problem.empty()) return candidate;
      if (problem != "does not exist") return fields.error(key, "'" + candidate.string() + "' " + problem);
    }
    return fields.error(key, "'" + uri + "' not found in the search path (" +
                                 std::to_string(loader.search_path.size()) + " folders)");
  }
  if (uri.find("://") != std::string::npos)
    return fields.error(key, "unsupported URI scheme in '" + uri + "'");
  std::error_code ec;
  const fs::path path = fs::absolute(fs::path(uri).is_absolute() ? fs::path(uri) : loader.base_dir / uri, ec)
                            .lexically_normal();
  bool inside = lies_in(path, loader.base_dir);
  for (const fs::path& dir : loader.search_path) inside = inside || lies_in(path, dir);
  if (!inside) {
    return fields.error(key, "mesh file '" + uri +
                                 "' lies outside the scene's folder and the search path (add its folder to "
                                 "search_path)");
  }
  if (const std::string problem = file_problem(path); !problem.empty())
    return fields.error(key, "mesh file '" + path.string() + "' " + problem);
  return path;
}

Result<Shape> read_mesh(Loader& loader, Fields& fields) {
  auto file = fields.text("file");
  if (!file) return std::unexpected(file.error());
  auto path = resolve_mesh_path(loader, fields, "file", *file);
  if (!path) return std::unexpected(path.error());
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
  auto mesh = import_mesh(*path, settings);
  if (!mesh) return fields.error("file", "'" + path->string() + "': " + mesh.error().message);
  loader.triangles += mesh->triangles.size();
  return Shape(std::move(*mesh));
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

Result<Actor> read_actor(Loader& loader, const YAML::Node& node, const std::string& path) {
  auto fields = Fields::of(loader.context, node, path);
  if (!fields) return std::unexpected(fields.error());
  Actor actor;
  actor.line = fields->line();
  auto name = fields->text("name");
  if (!name) return std::unexpected(name.error());
  // Exports name an actor's joints "<actor>:<joint>".
  if (name->find(':') != std::string::npos) return fields->error("name", "must not contain ':'");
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

Result<PlanningSettings> read_planning(Fields& top, double metres_per_unit) {
  PlanningSettings settings;
  if (!top.has("planning")) return settings;
  auto fields = top.map("planning");
  if (!fields) return std::unexpected(fields.error());
  auto stop_after = fields->integer("stop_after", 1, 1'000'000, settings.stop_after);
  auto max_nodes = fields->integer("max_nodes", 2, 1'000'000, settings.max_nodes);
  auto budget = fields->number("time_budget", kTimeBudget, 1.0, settings.time_budget);
  auto resolution = fields->number("resolution", kResolution, metres_per_unit, settings.resolution);
  auto tries = fields->integer("max_tries", 1, 1000, settings.max_tries);
  if (!stop_after) return std::unexpected(stop_after.error());
  if (!max_nodes) return std::unexpected(max_nodes.error());
  if (!budget) return std::unexpected(budget.error());
  if (!resolution) return std::unexpected(resolution.error());
  if (!tries) return std::unexpected(tries.error());
  settings = PlanningSettings{static_cast<int>(*stop_after), static_cast<int>(*max_nodes), *budget,
                              *resolution, static_cast<int>(*tries)};
  if (auto done = fields->finish(); !done) return std::unexpected(done.error());
  return settings;
}

Result<void> read_cameras(Loader& loader, Fields& top, Scene& scene) {
  const YAML::Node cameras = top.take("cameras");
  if (!cameras) return {};
  if (!cameras.IsSequence()) return top.error("cameras", "expected a list");
  for (std::size_t i = 0; i < cameras.size(); ++i) {
    auto fields = Fields::of(loader.context, cameras[i], "cameras[" + std::to_string(i) + "]");
    if (!fields) return std::unexpected(fields.error());
    Camera camera;
    auto name = fields->text("name");
    auto eye = fields->numbers("eye", 3, kCoordinate, loader.metres_per_unit);
    auto target = fields->numbers("target", 3, kCoordinate, loader.metres_per_unit);
    auto fov = fields->number("fov", kFov, 1.0, 50.0);
    if (!name) return std::unexpected(name.error());
    if (!eye) return std::unexpected(eye.error());
    if (!target) return std::unexpected(target.error());
    if (!fov) return std::unexpected(fov.error());
    // Exports hold cameras as nodes named after them, beside every other node.
    const auto taken = [&](const std::string& n) {
      if (n == "environment" || n == scene.name || n.find(':') != std::string::npos) return true;
      for (const Body& body : scene.environment)
        if (body.name == n) return true;
      for (const Actor& actor : scene.actors)
        if (actor.name == n) return true;
      for (const Camera& other : scene.cameras)
        if (other.name == n) return true;
      return scene.object.name == n;
    };
    if (taken(*name))
      return fields->error("name",
                           "'" + *name + "' is taken (by another node of the export) or contains ':'");
    camera.name = *name;
    camera.eye = Vec3((*eye)[0], (*eye)[1], (*eye)[2]);
    camera.target = Vec3((*target)[0], (*target)[1], (*target)[2]);
    if ((camera.target - camera.eye).norm() < 1e-6)
      return fields->error("target", "is the eye: nothing to look at");
    camera.fov = core::deg_to_rad(*fov);
    if (auto done = fields->finish(); !done) return std::unexpected(done.error());
    scene.cameras.push_back(camera);
  }
  return {};
}

Result<void> read_search_path(Loader& loader, Fields& top, const SceneLoadOptions& options) {
  if (const YAML::Node entries = top.take("search_path")) {
    if (!entries.IsSequence()) return top.error("search_path", "expected a list of folders");
    for (const auto& entry : entries) {
      if (!entry.IsScalar()) return key_error(loader.context, entry, "search_path", "expected a folder");
      const fs::path dir = fs::path(entry.Scalar()).is_absolute() ? fs::path(entry.Scalar())
                                                                  : loader.base_dir / entry.Scalar();
      loader.search_path.push_back(dir);
    }
  }
  for (const fs::path& dir : options.search_path) loader.search_path.push_back(dir);
  return {};
}

// The start and goal of every actor and of the object must be free.
Result<void> check_free(const Loader& loader, const Scene& scene) {
  auto world = CollisionWorld::build(scene.environment);
  if (!world) return std::unexpected(world.error());
  for (std::size_t i = 0; i < scene.actors.size(); ++i) {
    const Actor& actor = scene.actors[i];
    for (const auto& [label, pose] : {std::pair{"start", actor.start}, std::pair{"goal", actor.goal}}) {
      Transform placed = Transform::Identity();
      placed.translation() = Vec3(pose.x, pose.y, 0.5 * actor.height);
      auto hit = world->collides(Cylinder{actor.radius, actor.height}, placed);
      if (!hit) return std::unexpected(hit.error());
      if (*hit) {
        return core::bad_input(loader.context.file, actor.line,
                               "actors[" + std::to_string(i) + "]." + label + ": actor '" + actor.name +
                                   "' collides with '" + std::string(**hit) + "'");
      }
    }
  }
  const CarriedObject& object = scene.object;
  for (const auto& [label, pose] : {std::pair{"start", object.start}, std::pair{"goal", object.goal}}) {
    for (const Body& part : object.parts) {
      auto hit = world->collides(part.shape, pose * part.pose);
      if (!hit) return std::unexpected(hit.error());
      if (*hit) {
        return core::bad_input(loader.context.file, object.line,
                               std::string("object.") + label + ": object '" + object.name + "' (part '" +
                                   part.name + "') collides with '" + std::string(**hit) + "'");
      }
    }
  }
  return {};
}

Result<Scene> read_scene(Loader& loader, const YAML::Node& root, const fs::path& file,
                         const SceneLoadOptions& options) {
  auto top = Fields::of(loader.context, root, "");
  if (!top) return std::unexpected(top.error());
  Scene scene;
  scene.file = file;
  auto format = top->text("format");
  if (!format) return std::unexpected(format.error());
  if (*format != "eugene-scene/1")
    return top->error("format", "expected eugene-scene/1, got '" + *format + "'");
  auto name = top->text("name", file.stem().string());
  if (!name) return std::unexpected(name.error());
  scene.name = *name;
  auto units = top->text("units", "m");
  if (!units) return std::unexpected(units.error());
  static const std::map<std::string, double> kUnits{{"m", 1.0}, {"cm", 0.01}, {"mm", 0.001}};
  const auto unit = kUnits.find(*units);
  if (unit == kUnits.end()) return top->error("units", "expected m, cm or mm");
  loader.metres_per_unit = unit->second;
  auto fps = top->number("fps", kFps, 1.0, 30.0);
  if (!fps) return std::unexpected(fps.error());
  scene.fps = *fps;
  auto seed = top->integer("seed", 0, (1L << 53), 1);
  if (!seed) return std::unexpected(seed.error());
  scene.seed = static_cast<std::uint64_t>(*seed);
  if (auto ok = read_search_path(loader, *top, options); !ok) return std::unexpected(ok.error());

  const YAML::Node environment = top->take("environment");
  if (environment && !environment.IsSequence()) return top->error("environment", "expected a list of bodies");
  std::set<std::string> names;
  for (std::size_t i = 0; environment && i < environment.size(); ++i) {
    const std::string path = "environment[" + std::to_string(i) + "]";
    auto body = read_body(loader, environment[i], path, true);
    if (!body) return std::unexpected(body.error());
    if (!names.insert(body->name).second) {
      return key_error(loader.context, environment[i], path + ".name", "'" + body->name + "' is used twice");
    }
    scene.environment.push_back(std::move(*body));
  }

  const YAML::Node actors = top->take("actors");
  if (!actors || !actors.IsSequence() || actors.size() == 0) {
    return top->error("actors", "expected a non-empty list of actors");
  }
  if (actors.size() > kMaxActors)
    return top->error("actors", "more than " + std::to_string(kMaxActors) + " actors");
  for (std::size_t i = 0; i < actors.size(); ++i) {
    auto actor = read_actor(loader, actors[i], "actors[" + std::to_string(i) + "]");
    if (!actor) return std::unexpected(actor.error());
    for (const Actor& other : scene.actors) {
      if (other.name == actor->name) {
        return key_error(loader.context, actors[i], "actors[" + std::to_string(i) + "].name",
                         "'" + actor->name + "' is used twice");
      }
    }
    scene.actors.push_back(std::move(*actor));
  }
  auto object = read_object(loader, *top, scene.actors);
  if (!object) return std::unexpected(object.error());
  scene.object = std::move(*object);
  auto planning = read_planning(*top, loader.metres_per_unit);
  if (!planning) return std::unexpected(planning.error());
  scene.planning = *planning;
  if (auto ok = read_cameras(loader, *top, scene); !ok) return std::unexpected(ok.error());
  if (auto done = top->finish(); !done) return std::unexpected(done.error());
  if (auto free = check_free(loader, scene); !free) return std::unexpected(free.error());
  return scene;
}

}  // namespace

Result<Scene> parse_scene(std::string_view yaml, const fs::path& file, const SceneLoadOptions& options) {
  Loader loader;
  loader.context.file = file.string();
  loader.base_dir = file.has_parent_path() ? file.parent_path() : fs::path(".");
  if (yaml.size() > options.limits.max_file_bytes) {
    // The line the limit falls on, so a user sees where the file grows too large.
    const auto line =
        1 + std::count(yaml.begin(), yaml.begin() + static_cast<long>(options.limits.max_file_bytes), '\n');
    return core::bad_input(loader.context.file, static_cast<int>(line),
                           "file over " + std::to_string(options.limits.max_file_bytes) + " bytes");
  }
  try {
    const std::string text(yaml);
    {
      std::istringstream in(text);
      YAML::Parser parser(in);
      EventGuard guard(options.limits);
      int documents = 0;
      while (parser.HandleNextDocument(guard)) {
        if (++documents > 1)
          return core::bad_input(loader.context.file, guard.document_line, "more than one YAML document");
        if (!guard.problem.empty()) break;
      }
      if (!guard.problem.empty())
        return core::bad_input(loader.context.file, guard.problem_line, guard.problem);
      if (documents == 0) return core::bad_input(loader.context.file, 1, "empty scene file");
    }
    const YAML::Node root = YAML::Load(text);
    return read_scene(loader, root, file, options);
  } catch (const YAML::Exception& e) {
    return core::bad_input(loader.context.file, e.mark.line + 1, "YAML syntax: " + e.msg);
  }
}

Result<Scene> load_scene(const fs::path& file, const SceneLoadOptions& options) {
  // The head only: parse_scene says on which line an oversized file passes the limit.
  auto text = core::read_file_head(file, options.limits.max_file_bytes);
  if (!text) return std::unexpected(text.error());
  return parse_scene(*text, file, options);
}

}  // namespace eugene::scenes
