// eugene plan: the planning stage alone — roadmap, path and trajectory of
// the reduced model, as JSON and optionally a top view.

#include <chrono>
#include <cstdio>

#include "app/commands.h"
#include "app/scene_job.h"
#include "core/files.h"
#include "exporters/top_view.h"

namespace eugene::app {
namespace {

exporters::TopViewContent top_view_content(const SceneJob& job, const planning::Roadmap& roadmap,
                                           const planning::TimedPath* timed) {
  exporters::TopViewContent content;
  for (const planning::Edge& e : roadmap.edges()) {
    const auto& a = roadmap.nodes()[e.from].q.actors[0];
    const auto& b = roadmap.nodes()[e.to].q.actors[0];
    content.roadmap_edges.push_back({core::Vec2(a.x, a.y), core::Vec2(b.x, b.y)});
  }
  if (!timed) return content;
  for (std::size_t a = 0; a < timed->actors.size(); ++a) {
    exporters::TopViewPath path;
    path.radius = job.scene.actors[a].radius;
    for (const auto& s : timed->actors[a].samples) {
      path.points.push_back(s.position);
      path.headings.push_back(s.heading);
    }
    content.actors.push_back(std::move(path));
  }
  for (const auto& q : timed->frames) {
    core::Transform pose = core::Transform::Identity();
    pose.linear() = q.object_rotation.toRotationMatrix();
    pose.translation() = q.object_position;
    content.object_poses.push_back(pose);
  }
  return content;
}

}  // namespace

core::Result<int> run_plan(const Argv& argv) {
  auto args = parse_args(argv, {"-o", "--png", "--roadmap", "--search-path", "--time-budget", "--seed"},
                         {"--quiet", "--json-progress", "--full-roadmap"});
  if (!args) return std::unexpected(args.error());
  const auto output = args->value("-o");
  if (args->positional.size() != 1 || !output) {
    return core::fail(core::ErrorCode::kUsage,
                      "usage: eugene plan SCENE [--roadmap FILE] [--search-path DIRS] [--time-budget S] "
                      "[--seed N] -o PLAN.json "
                      "[--png TOP.png]");
  }
  // Before any work: outputs that cannot be written, or would replace an input.
  std::vector<std::string> outputs{*output};
  if (const auto png = args->value("--png")) outputs.push_back(*png);
  std::vector<std::filesystem::path> inputs{scene_file(args->positional[0])};
  if (const auto roadmap = args->value("--roadmap")) inputs.emplace_back(*roadmap);
  if (auto usable = check_output_files(outputs, inputs); !usable) return std::unexpected(usable.error());
  const Progress progress(*args);
  auto job = load_scene_job(args->positional[0], *args, progress);
  if (!job) return std::unexpected(job.error());
  auto planner = planning::Planner::make(job->scene, pipeline::reach_models(job->cast), job->planner);
  if (!planner) return std::unexpected(planner.error());
  progress.stage("plan", "learning the roadmap or loading it, then the query");
  auto outcome = planner->plan();
  if (!outcome) return std::unexpected(outcome.error());

  std::optional<planning::TimedPath> timed;
  double trajectory_seconds = 0.0;
  if (outcome->found) {
    const auto begin = std::chrono::steady_clock::now();
    auto t = planning::time_path(outcome->path, job->scene, pipeline::timing_settings(job->scene, job->cast));
    if (!t) return std::unexpected(t.error());
    trajectory_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
    timed = std::move(*t);
  }
  const auto json = plan_json(*job, *outcome, timed ? &*timed : nullptr, trajectory_seconds);
  if (auto png = args->value("--png")) {
    auto saved = exporters::save_top_view(
        *png, job->scene, top_view_content(*job, planner->roadmap(), timed ? &*timed : nullptr));
    if (!saved) return std::unexpected(saved.error());
  }
  if (auto written = core::write_file_atomic(*output, json.dump(1) + "\n"); !written)
    return std::unexpected(written.error());
  if (!outcome->found) {
    std::fprintf(stderr, "eugene plan: no path: %s\n", outcome->reason.c_str());
    return 1;
  }
  if (!progress.quiet()) {
    std::printf("path found: %zu waypoints, %.2f m; roadmap %d nodes (%s); %zu frames, %.2f s at %g fps\n",
                outcome->path.waypoints.size(), outcome->path.cost, outcome->roadmap.nodes,
                outcome->roadmap_note.c_str(), timed->frames.size(), timed->duration(), timed->fps);
    std::printf("learning %.3f s, path %.4f s, trajectory %.4f s -> %s\n", outcome->timings.learning,
                outcome->timings.query + outcome->timings.shortcut, trajectory_seconds, output->c_str());
  }
  return 0;
}

}  // namespace eugene::app
