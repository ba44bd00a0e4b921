#include "app/scene_job.h"

#include <charconv>
#include <cstdint>
#include <cstdio>
#include <sstream>

#include "core/files.h"
#include "core/hash.h"
#include "planning/roadmap_file.h"
#include "scenes/scene_loader.h"

namespace eugene::app {
namespace {

std::vector<std::filesystem::path> split_search_path(const std::string& text) {
  std::vector<std::filesystem::path> dirs;
  std::stringstream in(text);
  for (std::string dir; std::getline(in, dir, ':');)
    if (!dir.empty()) dirs.emplace_back(dir);
  return dirs;
}

nlohmann::ordered_json configuration_json(const planning::Configuration& q) {
  nlohmann::ordered_json actors = nlohmann::json::array();
  for (const planning::Pose2& p : q.actors) actors.push_back({p.x, p.y, p.theta});
  const core::Quat& r = q.object_rotation;
  return {{"actors", actors},
          {"object_position", {q.object_position.x(), q.object_position.y(), q.object_position.z()}},
          {"object_rotation_wxyz", {r.w(), r.x(), r.y(), r.z()}}};
}

}  // namespace

Progress::Progress(const Args& args) {
  if (args.flag("--quiet")) mode_ = Mode::kQuiet;
  if (args.flag("--json-progress")) mode_ = Mode::kJson;
}

void Progress::stage(const std::string& name, const std::string& detail) const {
  if (mode_ == Mode::kQuiet) return;
  if (mode_ == Mode::kJson) {
    std::fprintf(stderr, "%s\n", nlohmann::json({{"stage", name}, {"detail", detail}}).dump().c_str());
  } else {
    std::fprintf(stderr, "eugene: %s%s%s\n", name.c_str(), detail.empty() ? "" : ": ", detail.c_str());
  }
}

std::filesystem::path scene_file(const std::string& scene_arg) {
  std::filesystem::path file = scene_arg;
  // A bare name that is not a file is a built-in scene.
  std::error_code ec;
  if (!std::filesystem::exists(file, ec) && file.extension().empty() && !scene_arg.contains('/')) {
    file = std::filesystem::path(EUGENE_ASSETS_DIR) / "scenes" / (scene_arg + ".yaml");
  }
  return file;
}

core::Result<SceneJob> load_scene_job(const std::string& scene_arg, const Args& args,
                                      const Progress& progress) {
  const std::filesystem::path file = scene_file(scene_arg);
  // Before any work: --roadmap is read and rewritten, so it must be a roadmap.
  if (auto roadmap = args.value("--roadmap")) {
    if (auto usable = planning::check_roadmap_target(*roadmap); !usable)
      return std::unexpected(usable.error());
    if (auto distinct = core::check_not_input(*roadmap, file, "scene file"); !distinct)
      return std::unexpected(distinct.error());
  }
  scenes::SceneLoadOptions options;
  if (auto dirs = args.value("--search-path")) options.search_path = split_search_path(*dirs);
  auto scene = scenes::load_scene(file, options);
  if (!scene) return std::unexpected(scene.error());
  if (auto budget = args.value("--time-budget")) {
    auto seconds = parse_number("--time-budget", *budget);
    if (!seconds) return std::unexpected(seconds.error());
    if (!(*seconds > 0)) return core::fail(core::ErrorCode::kUsage, "--time-budget must be positive");
    scene->planning.time_budget = *seconds;
  }
  if (auto seed = args.value("--seed")) {
    std::uint64_t value = 0;
    const auto [end, error] = std::from_chars(seed->data(), seed->data() + seed->size(), value);
    if (error != std::errc{} || end != seed->data() + seed->size()) {
      return core::fail(core::ErrorCode::kUsage, "--seed: '" + *seed + "' is not a non-negative integer");
    }
    scene->seed = value;
  }
  progress.stage("scene", scene->name + ", " + std::to_string(scene->environment.size()) + " bodies, " +
                              std::to_string(scene->actors.size()) + " actor(s)");
  auto cast = pipeline::load_cast(*scene);
  if (!cast) return std::unexpected(cast.error());
  SceneJob job{std::move(*scene), {}, std::move(*cast), {}};
  if (auto text = core::read_file(file, std::size_t{64} << 20)) {
    char hex[17];
    std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(core::fnv1a(*text)));
    job.scene_hash = hex;
  }
  job.planner = pipeline::planner_settings(job.scene, job.cast);
  if (auto roadmap = args.value("--roadmap")) job.planner.roadmap_file = *roadmap;
  // One query needs the roadmap only until it joins start and goal; a roadmap
  // meant for many queries is grown to the Visibility PRM's stop rule.
  job.planner.learn_until_connected = !args.flag("--full-roadmap");
  return job;
}

nlohmann::ordered_json plan_json(const SceneJob& job, const planning::PlanOutcome& outcome,
                                 const planning::TimedPath* timed, double trajectory_seconds) {
  const planning::RoadmapStats& r = outcome.roadmap;
  nlohmann::ordered_json waypoints = nlohmann::json::array();
  for (const auto& q : outcome.path.waypoints) waypoints.push_back(configuration_json(q));
  nlohmann::ordered_json json = {{"scene", job.scene.name},
                                 {"seed", job.scene.seed},
                                 {"found", outcome.found},
                                 {"reason", outcome.reason},
                                 {"roadmap",
                                  {{"note", outcome.roadmap_note},
                                   {"nodes", r.nodes},
                                   {"edges", r.edges},
                                   {"guards", r.guards},
                                   {"connectors", r.connectors},
                                   {"cycle_nodes", r.cycles},
                                   {"components", r.components},
                                   {"samples", outcome.learning.samples}}},
                                 {"timings_s",
                                  {{"roadmap_load", outcome.timings.load},
                                   {"roadmap_learning", outcome.timings.learning},
                                   {"path", outcome.timings.query + outcome.timings.shortcut},
                                   {"trajectory", trajectory_seconds}}},
                                 {"curvature_bound_per_m", job.planner.path.kappa_max},
                                 {"path", {{"cost_m", outcome.path.cost}, {"waypoints", waypoints}}}};
  if (!timed) return json;
  nlohmann::ordered_json actors = nlohmann::json::array();
  for (std::size_t a = 0; a < timed->actors.size(); ++a) {
    nlohmann::ordered_json samples = nlohmann::json::array();
    for (const auto& s : timed->actors[a].samples)
      samples.push_back({s.position.x(), s.position.y(), s.heading, s.v, s.omega});
    const planning::ActorMotionFigures& f = timed->figures[a];
    actors.push_back({{"name", job.scene.actors[a].name},
                      {"max_speed_m_s", f.max_speed},
                      {"max_turn_rate_rad_s", f.max_turn_rate},
                      {"max_acceleration_m_s2", f.max_acceleration},
                      {"max_turn_acceleration_rad_s2", f.max_turn_acceleration},
                      {"max_junction_speed_jump_m_s", f.max_speed_jump},
                      {"max_junction_turn_rate_jump_rad_s", f.max_turn_rate_jump},
                      {"outside_hull_frames", f.outside_hull_frames},
                      {"samples", samples}});
  }
  nlohmann::ordered_json object = nlohmann::json::array();
  for (const auto& q : timed->frames) {
    const core::Quat& rot = q.object_rotation;
    object.push_back({q.object_position.x(), q.object_position.y(), q.object_position.z(), rot.w(), rot.x(),
                      rot.y(), rot.z()});
  }
  json["trajectory"] = {{"fps", timed->fps},
                        {"frames", timed->frames.size()},
                        {"duration_s", timed->duration()},
                        {"actor_columns", {"x_m", "y_m", "heading_rad", "v_m_s", "omega_rad_s"}},
                        {"object_columns", {"x_m", "y_m", "z_m", "qw", "qx", "qy", "qz"}},
                        {"actors", actors},
                        {"object", object}};
  return json;
}

}  // namespace eugene::app
