#include "jobs/plan_job.h"

#include "core/files.h"
#include "exporters/top_view.h"
#include "jobs/reports.h"

namespace eugene::jobs {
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

core::Result<PlanResult> run_plan_job(const SceneJob& job, const PlanFiles& files,
                                      core::StageContext& context) {
  auto planner = planning::Planner::make(job.model, job.planner);
  if (!planner) return std::unexpected(planner.error());
  context.progress("plan", "learning the roadmap or loading it, then the query");
  auto outcome = planner->plan(job.scene.seed, context);
  if (!outcome) return std::unexpected(outcome.error());
  PlanResult result{std::move(*outcome), std::nullopt};
  if (result.outcome.found) {
    const auto timer = context.time("trajectory");
    auto timed =
        planning::time_path(result.outcome.path, job.scene, pipeline::timing_settings(job.scene, job.cast));
    if (!timed) return std::unexpected(timed.error());
    result.timed = std::move(*timed);
  }
  const planning::TimedPath* timed = result.timed ? &*result.timed : nullptr;
  const auto json = plan_json(job, result.outcome, timed, context);
  if (files.top_png) {
    auto saved =
        exporters::save_top_view(*files.top_png, job.scene, top_view_content(job, planner->roadmap(), timed));
    if (!saved) return std::unexpected(saved.error());
  }
  if (auto written = core::write_file_atomic(files.plan_json, json.dump(1) + "\n"); !written)
    return std::unexpected(written.error());
  return result;
}

}  // namespace eugene::jobs
