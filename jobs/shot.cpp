#include "jobs/shot.h"

#include <filesystem>
#include <functional>
#include <sstream>
#include <utility>
#include <vector>

#include "core/files.h"
#include "exporters/body_mesh.h"
#include "exporters/fbx_export.h"
#include "exporters/gltf_export.h"
#include "exporters/top_view.h"
#include "jobs/reports.h"
#include "locomotion/naturalness.h"
#include "mocap/bvh.h"

namespace eugene::jobs {
namespace {

namespace fs = std::filesystem;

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
    const mocap::JointRoles& roles = job.cast.actor(static_cast<int>(a)).roles();
    auto mesh = exporters::fit_body_mesh(clip.skeleton, roles, exporters::choose_bind_pose(clip, roles),
                                         locomotion::planted_foot_heights(clip, roles));
    if (!mesh) return std::unexpected(mesh.error());
    scene.actors.push_back({job.scene.actors[a].name, &clip.skeleton, &clip, std::move(*mesh)});
  }
  scene.object = exporters::ExportObject{job.scene.object.name, job.scene.object.parts, run.animation.object};
  return exporters::write_gltf(scene, file, exporters::GltfFormat::kGlb);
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
                                                   const pipeline::RunResult& run, const Formats& formats,
                                                   const core::StageContext& context) {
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
    return core::write_file_atomic(file, plan_json(job, run.plan, &run.timed, context).dump(1) + "\n");
  });
  outputs.emplace_back("top.png", [&](const fs::path& file) {
    return exporters::save_top_view(file, job.scene, top_view(job, run));
  });
  nlohmann::ordered_json files = nlohmann::json::array();
  for (const auto& [name, write] : outputs) {
    // Every output is a file directly in the folder, whatever a name holds.
    if (fs::path(name).filename() != fs::path(name) || name.starts_with("."))
      return core::fail(core::ErrorCode::kInternal, "output name '" + name + "' is not a plain file name");
    core::StageContext file_context;
    {
      const auto timer = file_context.time(name);
      if (auto written = write(dir / name); !written) return std::unexpected(written.error());
    }
    files.push_back(
        {{"file", name}, {"seconds", file_context.seconds(name)}, {"bytes", fs::file_size(dir / name)}});
  }
  return files;
}

}  // namespace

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

core::Result<pipeline::RunResult> run_shot(const SceneJob& job, const Formats& formats,
                                           core::OutputFolder& folder, core::StageContext& context) {
  auto run = pipeline::run(job.scene, job.cast, job.model, job.planner, context);
  if (!run) return std::unexpected(run.error());
  auto staged = folder.stage();
  if (!staged) return std::unexpected(staged.error());
  nlohmann::ordered_json files = nlohmann::json::array();
  if (run->ok) {
    context.progress("export", folder.dir().string());
    const auto timer = context.time("export");
    auto written = write_outputs(*staged, job, *run, formats, context);
    if (!written) return std::unexpected(written.error());
    files = std::move(*written);
  }
  auto report = report_json(job, *run, context);
  report["outputs"] = files;
  if (auto written = core::write_file_atomic(*staged / "report.json", report.dump(2) + "\n"); !written)
    return std::unexpected(written.error());
  if (auto moved = folder.commit(); !moved) return std::unexpected(moved.error());
  return run;
}

}  // namespace eugene::jobs
