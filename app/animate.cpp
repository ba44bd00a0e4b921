// eugene animate: the whole pipeline on one scene, into one output folder.
//
// The folder is built under a temporary name beside DIR and renamed into
// place at the end, so DIR holds either a complete run or, after a failed
// one, only report.json saying which stage failed and why.

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <sstream>

#include "app/commands.h"
#include "app/scene_job.h"
#include "core/files.h"
#include "core/output_folder.h"
#include "exporters/body_mesh.h"
#include "exporters/fbx_export.h"
#include "exporters/gltf_export.h"
#include "exporters/top_view.h"
#include "locomotion/quality.h"
#include "mocap/bvh.h"
#include "pipeline/run.h"

namespace eugene::app {
namespace {

namespace fs = std::filesystem;

nlohmann::ordered_json quality_json(const pipeline::ActorAnimation& actor, const pipeline::CastMember& member,
                                    const locomotion::Trajectory& trajectory) {
  const mocap::JointRoles& roles = member.library->roles();
  const locomotion::LocomotionResult& loco = actor.locomotion;
  const locomotion::JointContacts planted{loco.left_heel, loco.left_toe, loco.right_heel, loco.right_toe};
  const locomotion::FootSkate skate = locomotion::foot_skate(actor.clip, roles, planted);
  const locomotion::FootSkate design_skate = locomotion::foot_skate(actor.clip, roles, loco.design_contacts);
  const locomotion::PathError path = locomotion::path_error(actor.clip, roles, trajectory);
  const locomotion::Continuity jumps = locomotion::continuity(actor.clip);
  const locomotion::ContactHeight height = locomotion::contact_height(
      actor.clip, roles, planted, member.library->ankle_rest_height(), member.library->toe_rest_height());
  return {
      {"foot_skate_mm_per_frame", {{"mean", skate.mean_mm}, {"max", skate.max_mm}}},
      {"foot_skate_design_contacts_mm_per_frame",
       {{"mean", design_skate.mean_mm}, {"max", design_skate.max_mm}}},
      {"path_error_cm", {{"rms", path.rms_cm}, {"max", path.max_cm}}},
      {"heading_error_deg", path.max_heading_deg},
      {"contact_height_error_m", height.max_abs_error_m},
      {"continuity",
       {{"max_joint_step_rad", jumps.max_joint_step_rad},
        {"max_angular_speed_rad_s", jumps.max_angular_speed},
        {"worst_joint", jumps.worst_joint >= 0 ? actor.clip.skeleton.joints[jumps.worst_joint].name : ""},
        {"worst_frame", jumps.worst_frame}}},
      {"grasp_error_mm", 1000.0 * actor.max_grasp_error()},
      {"arm_frames_beyond_joint_limits",
       {{"left", actor.hands[0].frames_beyond_limits()}, {"right", actor.hands[1].frames_beyond_limits()}}},
      {"outside_hull_frames", loco.report.outside_hull_frames}};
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
                                   double export_seconds) {
  const pipeline::RunSeconds& s = run.seconds;
  nlohmann::ordered_json actors = nlohmann::json::array();
  if (run.ok) {
    for (std::size_t a = 0; a < run.animation.actors.size(); ++a) {
      nlohmann::ordered_json entry = {{"name", job.scene.actors[a].name}};
      entry["quality"] = quality_json(run.animation.actors[a], job.cast.actors[a], run.timed.actors[a]);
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
          {"roadmap",
           {{"note", run.plan.roadmap_note},
            {"nodes", run.plan.roadmap.nodes},
            {"edges", run.plan.roadmap.edges}}},
          // The rows of the thesis' Tables 4.2-4.6.
          {"timings_s",
           {{"roadmap_load", s.roadmap_load},
            {"roadmap_learning", s.roadmap_learning},
            {"path", s.path},
            {"trajectory", s.trajectory},
            {"locomotion", s.locomotion},
            {"manipulation", s.manipulation},
            {"residual_collisions", s.residual_collisions},
            {"export", export_seconds},
            {"total_without_learning", s.total() - s.roadmap_learning + export_seconds}}},
          {"residual_collision_frames",
           {{"before_tuning", run.tuning.colliding_frames_before},
            {"after_tuning", run.tuning.colliding_frames_after}}},
          {"tuning", tuning},
          {"actors", actors}};
}

// Every actor skinned with a body fitted to its skeleton, the object, the
// environment: what a studio opens.
core::Result<void> write_scene_glb(const fs::path& file, const SceneJob& job,
                                   const pipeline::RunResult& run) {
  exporters::ExportScene scene;
  scene.name = job.scene.name;
  scene.fps = job.scene.fps;
  scene.generator = std::string("eugene ") + EUGENE_VERSION;
  scene.scene_hash = job.scene_hash;
  scene.seed = job.scene.seed;
  scene.environment = job.scene.environment;
  scene.cameras = job.scene.cameras;
  for (std::size_t a = 0; a < run.animation.actors.size(); ++a) {
    const mocap::Clip& clip = run.animation.actors[a].clip;
    const mocap::JointRoles& roles = job.cast.actors[a].library->roles();
    auto mesh = exporters::fit_body_mesh(clip.skeleton, roles, exporters::choose_bind_pose(clip, roles));
    if (!mesh) return std::unexpected(mesh.error());
    scene.actors.push_back({job.scene.actors[a].name, &clip.skeleton, &clip, std::move(*mesh)});
  }
  scene.object = exporters::ExportObject{job.scene.object.name, job.scene.object.parts, run.animation.object};
  return exporters::write_gltf(scene, file, exporters::GltfFormat::kGlb);
}

// Which animation files a run writes besides the report, plan, track and
// top view. The GLB is the source of the FBX, so asking for FBX writes it too.
struct Formats {
  bool glb = true, fbx = false, bvh = true;
};

core::Result<Formats> parse_formats(const std::string& list) {
  Formats formats{false, false, false};
  std::stringstream in(list);
  for (std::string word; std::getline(in, word, ',');) {
    if (word == "glb") {
      formats.glb = true;
    } else if (word == "fbx") {
      formats.fbx = formats.glb = true;
    } else if (word == "bvh") {
      formats.bvh = true;
    } else {
      return core::fail(core::ErrorCode::kUsage, "--format: '" + word + "' is not one of glb, fbx, bvh");
    }
  }
  if (!formats.glb && !formats.bvh) return core::fail(core::ErrorCode::kUsage, "--format: no format given");
  return formats;
}

exporters::TopViewContent top_view(const SceneJob& job, const pipeline::RunResult& run) {
  exporters::TopViewContent view;
  for (std::size_t a = 0; a < run.timed.actors.size(); ++a) {
    exporters::TopViewPath path;
    path.radius = job.scene.actors[a].radius;
    for (const auto& sample : run.timed.actors[a].samples) {
      path.points.push_back(sample.position);
      path.headings.push_back(sample.heading);
    }
    view.actors.push_back(std::move(path));
  }
  view.object_poses = run.animation.object;
  return view;
}

// Writes every output into `dir`; per file the time it took [s] and its size
// [bytes], for the report.
core::Result<nlohmann::ordered_json> write_outputs(const fs::path& dir, const SceneJob& job,
                                                   const pipeline::RunResult& run, const Formats& formats) {
  using Writer = std::function<core::Result<void>(const fs::path&)>;
  std::vector<std::pair<std::string, Writer>> outputs;
  if (formats.glb) {
    outputs.emplace_back("scene.glb", [&](const fs::path& file) { return write_scene_glb(file, job, run); });
  }
  if (formats.fbx) {
    outputs.emplace_back("scene.fbx", [&](const fs::path& file) {
      return exporters::write_fbx(dir / "scene.glb", file, job.scene.fps);
    });
  }
  for (std::size_t a = 0; formats.bvh && a < run.animation.actors.size(); ++a) {
    outputs.emplace_back(job.scene.actors[a].name + ".bvh", [&, a](const fs::path& file) {
      return mocap::save_bvh(file, run.animation.actors[a].clip);
    });
  }
  outputs.emplace_back("object.json", [&](const fs::path& file) {
    return core::write_file_atomic(file, object_json(run.animation, job.scene.object.name).dump(1) + "\n");
  });
  outputs.emplace_back("plan.json", [&](const fs::path& file) {
    return core::write_file_atomic(
        file, plan_json(job, run.plan, &run.timed, run.seconds.trajectory).dump(1) + "\n");
  });
  outputs.emplace_back("top.png", [&](const fs::path& file) {
    return exporters::save_top_view(file, job.scene, top_view(job, run));
  });
  nlohmann::ordered_json files = nlohmann::json::array();
  for (const auto& [name, write] : outputs) {
    const auto begin = std::chrono::steady_clock::now();
    if (auto written = write(dir / name); !written) return std::unexpected(written.error());
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
    files.push_back({{"file", name}, {"seconds", seconds}, {"bytes", fs::file_size(dir / name)}});
  }
  return files;
}

// Whether `file` lies in `dir` (absolute, normal) or below it.
bool inside(const fs::path& file, const fs::path& dir) {
  std::error_code ec;
  const fs::path absolute = fs::absolute(file, ec).lexically_normal();
  const auto [d, f] = std::mismatch(dir.begin(), dir.end(), absolute.begin(), absolute.end());
  return !ec && d == dir.end();
}

}  // namespace

core::Result<int> run_animate(const Argv& argv) {
  auto args = parse_args(argv, {"-o", "--roadmap", "--search-path", "--time-budget", "--seed", "--format"},
                         {"--quiet", "--json-progress", "--full-roadmap"});
  if (!args) return std::unexpected(args.error());
  const auto output = args->value("-o");
  if (args->positional.size() > 1 || !output) {
    return core::fail(core::ErrorCode::kUsage,
                      "usage: eugene animate [SCENE] -o DIR [--format glb,fbx,bvh] [--roadmap FILE] "
                      "[--search-path DIRS] [--time-budget S] [--seed N] [--quiet] "
                      "[--json-progress] [--full-roadmap]");
  }
  auto formats = parse_formats(args->value("--format").value_or("glb,bvh"));
  if (!formats) return std::unexpected(formats.error());
  // Before any work: a missing converter must not cost a whole run.
  if (formats->fbx && !exporters::fbx_export_available()) {
    return core::fail(core::ErrorCode::kUsage,
                      "FBX export needs Blender (Debian package blender): install it or choose --format glb");
  }
  // Before any work: a folder that is not ours is refused, not discovered
  // after a whole run.
  auto folder = core::OutputFolder::claim(*output);
  if (!folder) return std::unexpected(folder.error());
  if (const auto roadmap = args->value("--roadmap"); roadmap && inside(*roadmap, folder->dir())) {
    return core::fail(core::ErrorCode::kUsage,
                      "is inside the output folder, which each run replaces: keep the roadmap beside it",
                      *roadmap);
  }
  const std::string scene_arg = args->positional.empty() ? "mariachi" : args->positional[0];
  if (const fs::path scene = scene_file(scene_arg); inside(scene, folder->dir())) {
    return core::fail(core::ErrorCode::kUsage,
                      "is inside the output folder, which the run replaces: keep scenes out of it",
                      scene.string());
  }
  const Progress progress(*args);
  const auto load_begin = std::chrono::steady_clock::now();
  auto job = load_scene_job(scene_arg, *args, progress);
  if (!job) return std::unexpected(job.error());
  const double load_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - load_begin).count();

  auto run = pipeline::run(
      job->scene, job->cast, job->planner,
      [&](const std::string& stage, const std::string& detail) { progress.stage(stage, detail); });
  if (!run) return std::unexpected(run.error());

  auto staged = folder->stage();
  if (!staged) return std::unexpected(staged.error());
  const fs::path dir = *output;

  double export_seconds = 0.0;
  nlohmann::ordered_json files = nlohmann::json::array();
  if (run->ok) {
    progress.stage("export", dir.string());
    const auto begin = std::chrono::steady_clock::now();
    auto written = write_outputs(*staged, *job, *run, *formats);
    if (!written) return std::unexpected(written.error());
    files = std::move(*written);
    export_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
  }
  auto report = report_json(*job, *run, export_seconds);
  // Reading the scene and the motion libraries (BVH parsing, gait analysis,
  // the velocity space): before the thesis' stages, so reported apart.
  report["timings_s"]["scene_and_library_load"] = load_seconds;
  report["outputs"] = files;
  if (auto written = core::write_file_atomic(*staged / "report.json", report.dump(2) + "\n"); !written)
    return std::unexpected(written.error());
  if (auto moved = folder->commit(); !moved) return std::unexpected(moved.error());

  if (!run->ok) {
    std::fprintf(stderr, "eugene animate: %s failed: %s\n", run->failed_stage.c_str(), run->reason.c_str());
    return 1;
  }
  if (!progress.quiet()) {
    const pipeline::RunSeconds& s = run->seconds;
    std::printf("%s: %zu frames at %g fps in %d tr%s; residual collisions %d -> %d; outputs in %s\n",
                job->scene.name.c_str(), run->timed.frames.size(), job->scene.fps, run->tries,
                run->tries == 1 ? "y" : "ies", run->tuning.colliding_frames_before,
                run->tuning.colliding_frames_after, dir.c_str());
    std::printf(
        "roadmap load %.4f s, learning %.3f s (%s), path %.4f s, trajectory %.4f s, locomotion %.4f s, "
        "manipulation %.4f s, "
        "residual collisions %.4f s, export %.4f s\n",
        s.roadmap_load, s.roadmap_learning, run->plan.roadmap_note.c_str(), s.path, s.trajectory,
        s.locomotion, s.manipulation, s.residual_collisions, export_seconds);
  }
  return 0;
}

}  // namespace eugene::app
