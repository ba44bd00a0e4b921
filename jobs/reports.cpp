#include "jobs/reports.h"

#include <cmath>

#include "pipeline/object_hold.h"

namespace eugene::jobs {
namespace {

nlohmann::ordered_json configuration_json(const planning::Configuration& q) {
  nlohmann::ordered_json actors = nlohmann::json::array();
  for (const planning::Pose2& p : q.actors) actors.push_back({p.x, p.y, p.theta});
  const core::Quat& r = q.object_rotation;
  return {{"actors", actors},
          {"object_position", {q.object_position.x(), q.object_position.y(), q.object_position.z()}},
          {"object_rotation_wxyz", {r.w(), r.x(), r.y(), r.z()}}};
}

}  // namespace

nlohmann::ordered_json gait_json(const locomotion::GaitShape& output, const locomotion::GaitShape& source) {
  return {{"frames", output.frames},
          {"stance_knee_flexion_min_deg",
           {{"output", output.min_stance_knee_deg}, {"source", source.min_stance_knee_deg}}},
          {"pelvis_height_median_m",
           {{"output", output.median_pelvis_height_m}, {"source", source.median_pelvis_height_m}}}};
}

nlohmann::ordered_json floor_slide_json(const locomotion::FloorSlide& slide,
                                        const mocap::Skeleton& skeleton) {
  return {{"runs", slide.runs},
          {"runs_over_3cm", slide.runs_over_limit},
          {"worst_cm", slide.worst_cm},
          {"worst_joint", slide.worst_joint >= 0 ? skeleton.joints[slide.worst_joint].name : ""},
          {"worst_frames", {slide.worst_first, slide.worst_last}}};
}

nlohmann::ordered_json rest_json(const locomotion::RestPoses& rest,
                                 const std::vector<locomotion::SettlingStep>& steps) {
  nlohmann::ordered_json settling = nlohmann::json::array();
  for (const locomotion::SettlingStep& step : steps) {
    settling.push_back(
        {{"foot", step.foot == 0 ? "left" : "right"},
         {"frames", {step.first, step.last}},
         {"distance_m", std::isfinite(step.distance) ? nlohmann::json(step.distance) : nullptr}});
  }
  return {{"frames", rest.frames},
          {"frames_not_flat", rest.frames_not_flat},
          {"worst_lift_m", rest.worst_lift_m},
          {"feet_apart_m", {{"min", rest.min_feet_apart_m}, {"max", rest.max_feet_apart_m}}},
          {"settling_steps", settling}};
}

nlohmann::ordered_json self_penetration_json(const pipeline::SelfContact& self) {
  return {{"frames_over_5mm", self.frames_over},
          {"max_mm", 1000.0 * self.max_overlap_m},
          {"worst_frame", self.worst_frame},
          {"worst_pair", self.worst_pair}};
}

namespace {

nlohmann::ordered_json quality_json(const pipeline::ActorAnimation& actor,
                                    const pipeline::ActorFigures& figures) {
  nlohmann::ordered_json json = nlohmann::ordered_json::object();
  if (figures.feet) {
    const pipeline::ActorFigures::Feet& feet = *figures.feet;
    json["foot_skate_mm_per_frame"] = {{"mean", feet.skate.mean_mm}, {"max", feet.skate.max_mm}};
    json["foot_skate_design_contacts_mm_per_frame"] = {{"mean", feet.design_skate.mean_mm},
                                                       {"max", feet.design_skate.max_mm}};
  }
  json["path_error_cm"] = {{"rms", figures.path.rms_cm}, {"max", figures.path.max_cm}};
  json["heading_error_deg"] = figures.path.max_heading_deg;
  if (figures.feet) json["contact_height_error_m"] = figures.feet->contact_height_error;
  const locomotion::Continuity& jumps = figures.continuity;
  json["continuity"] = {
      {"max_joint_step_rad", jumps.max_joint_step_rad},
      {"max_angular_speed_rad_s", jumps.max_angular_speed},
      {"worst_joint", jumps.worst_joint >= 0 ? actor.clip.skeleton.joints[jumps.worst_joint].name : ""},
      {"worst_frame", jumps.worst_frame}};
  json["self_penetration"] = self_penetration_json(figures.self_contact);
  json["grasp_error_mm"] = 1000.0 * actor.max_grasp_error();
  json["arm_frames_beyond_joint_limits"] = {{"left", actor.hands[0].frames_beyond_limits()},
                                            {"right", actor.hands[1].frames_beyond_limits()}};
  json["outside_hull_frames"] = figures.outside_hull_frames;
  json["uncovered_hull_frames"] = figures.uncovered_hull_frames;
  if (figures.feet) {
    const pipeline::ActorFigures::Feet& feet = *figures.feet;
    json["walking"] = gait_json(feet.gait, feet.source_gait);
    json["floor_slide"] = floor_slide_json(feet.floor_slide, actor.clip.skeleton);
    json["rest_poses"] = rest_json(feet.rest, actor.locomotion ? actor.locomotion->settling_steps
                                                               : std::vector<locomotion::SettlingStep>{});
  }
  return json;
}

}  // namespace

nlohmann::ordered_json plan_json(const SceneJob& job, const planning::PlanOutcome& outcome,
                                 const planning::TimedPath* timed, const core::StageContext& context) {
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
                                  {{"roadmap_load", context.seconds("roadmap_load")},
                                   {"roadmap_learning", context.seconds("roadmap_learning")},
                                   {"path", context.seconds("path")},
                                   {"trajectory", context.seconds("trajectory")}}},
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

nlohmann::ordered_json object_json(const pipeline::Animation& animation, const std::string& name) {
  nlohmann::ordered_json frames = nlohmann::json::array();
  for (const core::Transform& pose : animation.object) {
    const core::Quat q(pose.linear());
    frames.push_back(
        {pose.translation().x(), pose.translation().y(), pose.translation().z(), q.w(), q.x(), q.y(), q.z()});
  }
  return {{"name", name},
          {"fps", animation.fps},
          {"frame", "object -> world, metres, Z up"},
          {"columns", {"x_m", "y_m", "z_m", "qw", "qx", "qy", "qz"}},
          {"frames", frames}};
}

nlohmann::ordered_json report_json(const SceneJob& job, const pipeline::RunResult& run,
                                   const core::StageContext& context) {
  const auto s = [&](const char* row) { return context.seconds(row); };
  double thesis_rows = 0.0;  // every row of Tables 4.2-4.6 but the roadmap's learning
  for (const char* row :
       {"roadmap_load", "path", "trajectory", "locomotion", "manipulation", "residual_collisions", "export"})
    thesis_rows += s(row);
  nlohmann::ordered_json actors = nlohmann::json::array();
  if (run.ok) {
    for (std::size_t a = 0; a < run.animation.actors.size(); ++a) {
      nlohmann::ordered_json entry = {{"name", job.scene.actors[a].name}};
      const pipeline::ActorAnimation& actor = run.animation.actors[a];
      entry["quality"] =
          quality_json(actor, job.cast.actor(static_cast<int>(a)).figures(actor, run.timed.actors[a]));
      if (actor.hands[0].holds || actor.hands[1].holds) {
        const pipeline::ObjectHold hold =
            pipeline::object_hold(run.animation, run.timed, job.scene, static_cast<int>(a));
        entry["quality"]["object_hold"] = {
            {"frames_off_rest", hold.frames_off_rest}, {"runs_off_rest", hold.runs_off_rest},
            {"max_shift_m", hold.max_shift_m},         {"max_rise_m", hold.max_rise_m},
            {"max_drop_m", hold.max_drop_m},           {"max_turn_deg", hold.max_turn_deg}};
      }
      actors.push_back(entry);
    }
  }
  nlohmann::ordered_json tuning = nlohmann::json::array();
  for (const pipeline::TuningAction& t : run.tuning.actions) {
    tuning.push_back({{"actor", job.scene.actors[t.actor].name},
                      {"chain", pipeline::to_string(t.chain)},
                      {"frames", {t.first, t.last}},
                      {"obstacle", t.obstacle},
                      {"method", t.method},
                      {"amount", t.amount}});
  }
  return {{"status", run.ok ? "ok" : "failed"},
          {"failed_stage", run.failed_stage},
          {"reason", run.reason},
          {"scene", job.scene.name},
          {"seed", job.scene.seed},
          {"scene_hash", job.scene_hash},
          {"eugene_version", EUGENE_VERSION},
          {"frames", run.ok ? run.timed.frames.size() : 0},
          {"fps", job.scene.fps},
          {"tries", run.tries},
          {"notes", run.notes},
          {"warnings", run.warnings},
          {"roadmap",
           {{"note", run.plan.roadmap_note},
            {"nodes", run.plan.roadmap.nodes},
            {"edges", run.plan.roadmap.edges}}},
          // The rows of the thesis' Tables 4.2-4.6; a stage run once per try
          // (animation, tuning) counts the seconds of every try.
          {"timings_s",
           {{"roadmap_load", s("roadmap_load")},
            {"roadmap_learning", s("roadmap_learning")},
            {"path", s("path")},
            {"trajectory", s("trajectory")},
            {"locomotion", s("locomotion")},
            {"manipulation", s("manipulation")},
            {"residual_collisions", s("residual_collisions")},
            {"export", s("export")},
            {"total_without_learning", thesis_rows},
            {"scene_and_library_load", s("scene_and_library_load")}}},
          {"residual_collision_frames",
           {{"before_tuning", run.tuning.colliding_frames_before},
            {"after_tuning", run.tuning.colliding_frames_after}}},
          {"tuning", tuning},
          {"actors", actors}};
}

}  // namespace eugene::jobs
