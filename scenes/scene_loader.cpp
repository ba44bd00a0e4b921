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
#include "scenes/scene_parts.h"
#include "scenes/yaml_fields.h"

namespace eugene::scenes {
namespace {

namespace fs = std::filesystem;
using core::Result;
using namespace scene_parts;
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

Result<PlanningSettings> read_planning(Fields& top, double metres_per_unit) {
  PlanningSettings settings;
  if (!top.has("planning")) return settings;
  auto fields = top.map("planning");
  if (!fields) return std::unexpected(fields.error());
  auto stop_after = fields->integer("stop_after", 1, 1'000'000, settings.stop_after);
  auto max_nodes = fields->integer("max_nodes", 2, 1'000'000, settings.max_nodes);
  auto budget = fields->number("time_budget", kTimeBudget, 1.0, settings.time_budget);
  auto resolution = fields->number("resolution", kResolution, metres_per_unit, settings.resolution);
  auto tries = fields->integer("max_tries", 1, 100, settings.max_tries);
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

// The scene's own search-path entries stay inside its folder tree: only the
// command line (--search-path) may widen where meshes come from.
Result<void> read_search_path(Loader& loader, Fields& top, const SceneLoadOptions& options) {
  if (const YAML::Node entries = top.take("search_path")) {
    if (!entries.IsSequence()) return top.error("search_path", "expected a list of folders");
    for (const auto& entry : entries) {
      if (!entry.IsScalar()) return key_error(loader.context, entry, "search_path", "expected a folder");
      const fs::path dir = loader.base_dir / entry.Scalar();
      if (fs::path(entry.Scalar()).is_absolute() || !lies_in(dir, loader.base_dir)) {
        return key_error(
            loader.context, entry, "search_path",
            "'" + entry.Scalar() +
                "' lies outside the scene's folder: give it on the command line (--search-path)");
      }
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
  if (environment && environment.size() > kMaxBodies)
    return top->error("environment", "more than " + std::to_string(kMaxBodies) + " bodies");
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
    auto actor = read_actor(loader, actors[i], static_cast<int>(i));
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