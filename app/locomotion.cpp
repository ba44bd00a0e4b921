// eugene locomotion: the locomotion controller on its own, following a path
// specification instead of a planned trajectory.

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

#include "app/args.h"
#include "app/commands.h"
#include "core/files.h"
#include "jobs/reports.h"
#include "locomotion/locomotion.h"
#include "locomotion/naturalness.h"
#include "locomotion/path_spec.h"
#include "locomotion/quality.h"
#include "mocap/bvh.h"
#include "pipeline/body_model.h"

namespace eugene::app {

core::Result<int> run_locomotion(const Argv& argv) {
  auto args =
      parse_args(argv, {"--library", "--path", "--fps", "-o", "--report"}, {"--no-mirror", "--quiet"});
  if (!args) return std::unexpected(args.error());
  const auto library_dir = args->value("--library");
  const auto path_spec = args->value("--path");
  const auto output = args->value("-o");
  if (!library_dir || !path_spec || !output || !args->positional.empty()) {
    return core::fail(
        core::ErrorCode::kUsage,
        "usage: eugene locomotion --library DIR --path SPEC [--fps N] -o OUT.bvh [--report FILE.json]");
  }
  // The clip is BVH whatever the name: a .glb name would get BVH text.
  std::string extension = std::filesystem::path(*output).extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (extension != ".bvh") {
    return core::fail(core::ErrorCode::kUsage,
                      "-o " + *output + ": eugene locomotion writes BVH, name it *.bvh");
  }
  std::vector<std::string> outputs{*output};
  if (const auto report_path = args->value("--report")) outputs.push_back(*report_path);
  if (auto usable = check_output_files(outputs, {*path_spec}); !usable)
    return std::unexpected(usable.error());
  // A clip written into the library would become one of its clips, or replace one.
  std::error_code ec;
  const auto library_root = std::filesystem::weakly_canonical(*library_dir, ec);
  for (const std::string& name : outputs) {
    const auto parent = std::filesystem::weakly_canonical(std::filesystem::absolute(name).parent_path(), ec);
    if (!ec && parent == library_root)
      return core::fail(core::ErrorCode::kUsage, "is inside the motion library: write it elsewhere", name);
  }
  double fps = 30.0;
  if (const auto text = args->value("--fps")) {
    auto value = parse_number("--fps", *text);
    if (!value) return std::unexpected(value.error());
    if (!(*value >= 1.0 && *value <= 240.0))
      return core::fail(core::ErrorCode::kUsage, "--fps must be within 1 .. 240 frames/s, got " + *text);
    fps = *value;
  }
  auto trajectory = locomotion::read_path_spec(*path_spec, fps);
  if (!trajectory) return std::unexpected(trajectory.error());
  locomotion::MotionLibrarySettings library_settings;
  library_settings.add_mirrored = !args->flag("--no-mirror");
  auto library = locomotion::MotionLibrary::load(*library_dir, library_settings);
  if (!library) return std::unexpected(library.error());
  auto result = locomotion::animate_locomotion(*trajectory, *library);
  if (!result) return std::unexpected(result.error());

  const mocap::JointRoles& roles = library->roles();
  const locomotion::JointContacts planted{result->left_heel, result->left_toe, result->right_heel,
                                          result->right_toe};
  const locomotion::FootSkate skate = locomotion::foot_skate(result->clip, roles, planted);
  const locomotion::FootSkate design_skate =
      locomotion::foot_skate(result->clip, roles, result->design_contacts);
  const locomotion::PathError path = locomotion::path_error(result->clip, roles, *trajectory);
  const locomotion::Continuity jumps = locomotion::continuity(result->clip);
  const locomotion::ContactHeight height = locomotion::contact_height(
      result->clip, roles, planted, library->ankle_rest_height(), library->toe_rest_height());
  const locomotion::LocomotionReport& report = result->report;
  const locomotion::GaitShape gait = locomotion::gait_shape(result->clip, roles, *trajectory);
  const locomotion::GaitShape source_gait =
      locomotion::source_gait_shape(*library, locomotion::median_walking_speed(*trajectory));
  const locomotion::FloorSlide slide = locomotion::floor_slide(result->clip, roles);
  const locomotion::RestPoses rest = locomotion::rest_poses(result->clip, roles, *trajectory);
  const std::string warning = locomotion::hull_coverage_warning(report);
  auto standing = locomotion::standing_skeleton_pose(*library, fps);
  if (!standing) return std::unexpected(standing.error());
  auto body = pipeline::BodyModel::fit(library->skeleton(), roles, *standing);
  if (!body) return std::unexpected(body.error());
  const pipeline::SelfContact self = pipeline::self_contact(*body, result->clip);

  // The report is written before the clip so that a failure leaves neither.
  nlohmann::ordered_json json = {
      {"frames", result->clip.frame_count()},
      {"fps", fps},
      {"joints", result->clip.skeleton.size()},
      {"foot_skate_mm_per_frame", {{"mean", skate.mean_mm}, {"max", skate.max_mm}}},
      {"foot_skate_design_contacts_mm_per_frame",
       {{"mean", design_skate.mean_mm}, {"max", design_skate.max_mm}}},
      {"path_error_cm", {{"rms", path.rms_cm}, {"max", path.max_cm}}},
      {"heading_error_deg", path.max_heading_deg},
      {"contact_height_error_m", {{"max_abs", height.max_abs_error_m}, {"mean", height.mean_error_m}}},
      {"continuity",
       {{"max_joint_step_rad", jumps.max_joint_step_rad}, {"max_angular_speed", jumps.max_angular_speed}}},
      {"outside_hull_frames", report.outside_hull_frames},
      {"uncovered_hull_frames", report.uncovered_frames},
      {"walking", jobs::gait_json(gait, source_gait)},
      {"floor_slide", jobs::floor_slide_json(slide, result->clip.skeleton)},
      {"rest_poses", jobs::rest_json(rest, result->settling_steps)},
      {"self_penetration", jobs::self_penetration_json(self)},
      {"warnings", warning.empty() ? nlohmann::json::array() : nlohmann::json::array({warning})},
      {"play_rate", {{"min", report.min_play_rate}, {"max", report.max_play_rate}}},
      {"play_rate_clamped_frames", report.play_rate_clamped_frames},
      {"rest_frames", report.rest_frames}};
  if (const auto report_path = args->value("--report")) {
    if (auto written = core::write_file_atomic(*report_path, json.dump(2) + "\n"); !written) {
      return std::unexpected(written.error());
    }
  }
  if (auto saved = mocap::save_bvh(*output, result->clip); !saved) return std::unexpected(saved.error());
  if (!warning.empty()) std::fprintf(stderr, "eugene locomotion: warning: %s\n", warning.c_str());
  if (!args->flag("--quiet")) {
    std::printf("%d frames at %g fps, %d joints -> %s\n", result->clip.frame_count(), fps,
                result->clip.skeleton.size(), output->c_str());
    std::printf(
        "foot skate %.3f mm/frame mean, %.3f max; path error %.2f cm rms, %.2f max; heading %.2f deg\n",
        skate.mean_mm, skate.max_mm, path.rms_cm, path.max_cm, path.max_heading_deg);
    std::printf("contact height within %.1f mm; largest joint step %.3f rad; %d frames outside the hull\n",
                1000.0 * height.max_abs_error_m, jumps.max_joint_step_rad, report.outside_hull_frames);
    std::printf(
        "walking: stance knee bends to %.1f deg (library %.1f), pelvis at %.3f m (library %.3f); floor slide "
        "worst %.1f cm, %d of %d runs over 3 cm\n",
        gait.min_stance_knee_deg, source_gait.min_stance_knee_deg, gait.median_pelvis_height_m,
        source_gait.median_pelvis_height_m, slide.worst_cm, slide.runs_over_limit, slide.runs);
    if (rest.frames > 0) {
      std::printf("standing: %d frames, %d not flat (a heel or toe up to %.1f cm), feet %.2f..%.2f m apart\n",
                  rest.frames, rest.frames_not_flat, 100.0 * rest.worst_lift_m, rest.min_feet_apart_m,
                  rest.max_feet_apart_m);
    }
  }
  return 0;
}

}  // namespace eugene::app
