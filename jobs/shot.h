#pragma once
// One shot end to end (thesis Algorithm 4.1 on a loaded scene job): the
// pipeline run, then every output written into the shot's folder — the GLB
// (skinned actors, the object, the environment, the cameras), the FBX from
// it, a BVH per actor, object.json, plan.json, top.png and report.json —
// the folder replacing the previous one only when complete.

#include <string>

#include "core/error.h"
#include "core/output_folder.h"
#include "core/stage.h"
#include "jobs/scene_job.h"
#include "pipeline/run.h"

namespace eugene::jobs {

// Which animation files a run writes besides the report, plan, track and
// top view. The GLB is the source of the FBX, so asking for FBX writes it too.
struct Formats {
  bool glb = true, fbx = false, bvh = true;
};

// A comma-separated list of glb, fbx, bvh; kUsage for anything else.
core::Result<Formats> parse_formats(const std::string& list);

// Runs the job and writes its outputs into `folder` (claimed before any
// work). An impossible task is a result (run.ok false) whose folder holds
// only report.json; an error leaves the folder as it was.
core::Result<pipeline::RunResult> run_shot(const SceneJob& job, const Formats& formats,
                                           core::OutputFolder& folder, core::StageContext& context);

}  // namespace eugene::jobs
