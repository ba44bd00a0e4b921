#include "pipeline/run.h"

#include <chrono>

namespace eugene::pipeline {
namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point begin) {
  return std::chrono::duration<double>(Clock::now() - begin).count();
}

}  // namespace

core::Result<RunResult> run(const scenes::Scene& scene, const Cast& cast,
                            const planning::PlannerSettings& planner_settings, const ProgressFn& progress,
                            const TuningSettings& tuning) {
  auto say = [&](const std::string& stage, const std::string& detail) {
    if (progress) progress(stage, detail);
  };
  auto planner = planning::Planner::make(scene, reach_models(cast), planner_settings);
  if (!planner) return std::unexpected(planner.error());
  auto checker = ResidualChecker::make(scene, cast);
  if (!checker) return std::unexpected(checker.error());
  core::Rng rng = core::Rng::stream(scene.seed, "tune");

  RunResult result;
  planning::Forbidden forbidden;
  say("plan", "roadmap and path");
  auto outcome = planner->plan();
  for (int attempt = 1;; ++attempt) {
    if (!outcome) return std::unexpected(outcome.error());
    result.tries = attempt;
    result.plan = std::move(*outcome);
    result.seconds.roadmap_load += result.plan.timings.load;
    result.seconds.roadmap_learning += result.plan.timings.learning;
    result.seconds.path += result.plan.timings.query + result.plan.timings.shortcut;
    if (!result.plan.found) {
      result.failed_stage = "plan";
      result.reason = result.plan.reason;
      result.notes.push_back("try " + std::to_string(attempt) + ": " + result.plan.reason);
      return result;
    }
    auto begin = Clock::now();
    auto timed = time_path(result.plan.path, scene, timing_settings(scene, cast));
    if (!timed) return std::unexpected(timed.error());
    result.timed = std::move(*timed);
    result.seconds.trajectory += seconds_since(begin);
    say("animate", std::to_string(result.timed.frames.size()) + " frames");

    StageSeconds animation_seconds;
    auto animation = animate(result.timed, scene, cast, &animation_seconds);
    if (!animation) return std::unexpected(animation.error());
    result.animation = std::move(*animation);
    result.seconds.locomotion += animation_seconds.locomotion;
    result.seconds.manipulation += animation_seconds.manipulation;

    say("tune", "residual collisions");
    begin = Clock::now();
    result.tuning = tune(result.animation, result.timed, cast, *checker, rng, tuning);
    result.seconds.residual_collisions += seconds_since(begin);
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
    outcome = planner->replan(forbidden);
  }
  result.failed_stage = "tune";
  result.reason = "residual collisions remain after " + std::to_string(result.tries) +
                  " tries (planning.max_tries): " + std::to_string(result.tuning.colliding_frames_after) +
                  " colliding frames in the last";
  return result;
}

}  // namespace eugene::pipeline
