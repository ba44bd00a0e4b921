#pragma once
// The JSON files of a run: plan.json (path, roadmap, trajectory),
// object.json (the object's track) and report.json (status, stage timings
// in the rows of the thesis' Tables 4.2–4.6, quality figures, tuning).

#include <string>

#include <nlohmann/json.hpp>

#include "core/stage.h"
#include "jobs/scene_job.h"
#include "locomotion/naturalness.h"
#include "locomotion/settling_step.h"
#include "pipeline/run.h"

namespace eugene::jobs {

// The walking figures of report.json and of `eugene locomotion --report`:
// the output's stance knee and pelvis height against the source cycles'.
nlohmann::ordered_json gait_json(const locomotion::GaitShape& output, const locomotion::GaitShape& source);
// Feet sliding at floor height, the worst run named by joint and frames.
nlohmann::ordered_json floor_slide_json(const locomotion::FloorSlide& slide, const mocap::Skeleton& skeleton);
// The standing frames' figures (feet flat, feet apart) and the steps that
// brought the feet together (distance null: a foot off the floor at rest).
nlohmann::ordered_json rest_json(const locomotion::RestPoses& rest,
                                 const std::vector<locomotion::SettlingStep>& steps);
// The arms against the rest of the body (pipeline/body_model.h).
nlohmann::ordered_json self_penetration_json(const pipeline::SelfContact& self);

// The plan: path, roadmap, stage timings [s] (the context's rows) and, when
// timed, the trajectory per frame.
nlohmann::ordered_json plan_json(const SceneJob& job, const planning::PlanOutcome& outcome,
                                 const planning::TimedPath* timed, const core::StageContext& context);

// The object's pose per frame [m, world, Z up].
nlohmann::ordered_json object_json(const pipeline::Animation& animation, const std::string& name);

// The run's status, timings (the context's rows, "export" included) and,
// when it succeeded, each actor's quality figures.
nlohmann::ordered_json report_json(const SceneJob& job, const pipeline::RunResult& run,
                                   const core::StageContext& context);

}  // namespace eugene::jobs
