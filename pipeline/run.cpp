#include "pipeline/run.h"

#include "locomotion/locomotion.h"

namespace eugene::pipeline {

core::Result<RunResult> run(const scenes::Scene& scene, const Cast& cast,
                            std::shared_ptr<const planning::ReducedModel> model,
                            const planning::PlannerSettings& planner_settings, core::StageContext& context,
                            const TuningSettings& tuning) {
  auto say = [&](const std::string& stage, const std::string& detail) { context.progress(stage, detail); };
  auto planner = planning::Planner::make(model, planner_settings);
  if (!planner) return std::unexpected(planner.error());
  auto checker = ResidualChecker::make(cast, model);
  if (!checker) return std::unexpected(checker.error());
  core::Rng rng = core::Rng::stream(scene.seed, "tune");

  RunResult result;
  planning::Forbidden forbidden;
  say("plan", "roadmap and path");
  auto outcome = planner->plan(scene.seed, context);
  for (int attempt = 1;; ++attempt) {
    if (!outcome) return std::unexpected(outcome.error());
    result.tries = attempt;
    result.plan = std::move(*outcome);
    if (!result.plan.found) {
      result.failed_stage = "plan";
      result.reason = result.plan.reason;
      result.notes.push_back("try " + std::to_string(attempt) + ": " + result.plan.reason);
      return result;
    }
    {
      const auto timer = context.time("trajectory");
      auto timed = time_path(result.plan.path, scene, timing_settings(scene, cast));
      if (!timed) return std::unexpected(timed.error());
      result.timed = std::move(*timed);
    }
    say("animate", std::to_string(result.timed.frames.size()) + " frames");

    auto animation = animate(result.timed, scene, cast, context);
    if (!animation) return std::unexpected(animation.error());
    result.animation = std::move(*animation);
    result.warnings.clear();
    for (std::size_t a = 0; a < result.animation.actors.size(); ++a) {
      const auto& walked = result.animation.actors[a].locomotion;
      if (!walked) continue;
      if (std::string warning = locomotion::hull_coverage_warning(walked->report); !warning.empty())
        result.warnings.push_back(scene.actors[a].name + ": " + warning);
    }

    say("tune", "residual collisions");
    {
      const auto timer = context.time("residual_collisions");
      result.tuning = tune(result.animation, result.timed, cast, *checker, rng, tuning);
    }
    const TuningReport& t = result.tuning;
    std::string note = "try " + std::to_string(attempt) + ": " + std::to_string(result.timed.frames.size()) +
                       " frames, " + std::to_string(t.colliding_frames_before) +
                       " colliding before tuning, " + std::to_string(t.colliding_frames_after) + " after";
    if (t.solved()) {
      result.notes.push_back(note);
      result.ok = true;
      return result;
    }
    note += "; " + std::to_string(t.unsolved_pieces.size()) + " path piece(s) forbidden";
    result.notes.push_back(note);
    if (attempt >= scene.planning.max_tries) break;
    // Failure recovery: the stretches of the path under unsolved blocks.
    for (int piece : t.unsolved_pieces) {
      forbidden.insert({result.plan.path.nodes[piece], result.plan.path.nodes[piece + 1]});
    }
    say("recover", "planning again without " + std::to_string(forbidden.size()) + " edge(s)");
    outcome = planner->replan(forbidden, scene.seed, context);
  }
  result.failed_stage = "tune";
  result.reason = "residual collisions remain after " + std::to_string(result.tries) +
                  " tries (planning.max_tries): " + std::to_string(result.tuning.colliding_frames_after) +
                  " colliding frames in the last";
  return result;
}

}  // namespace eugene::pipeline
