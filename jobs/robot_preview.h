#pragma once
// A robot alone, as Eugene reads and moves it: its URDF's links with their
// visual meshes in a GLB, at rest or sweeping each degree of freedom in turn,
// for checking a robot description before it joins a scene
// (`eugene robot export`).

#include <filesystem>
#include <optional>
#include <vector>

#include "core/error.h"
#include "robots/robot_model.h"

namespace eugene::jobs {

struct RobotPreviewSettings {
  std::vector<std::filesystem::path> search_path;  // for the URDF's meshes (robots::UrdfLoadOptions)
  // [s] per degree of freedom, at least: out to its upper limit, back through
  // rest to the lower one and back to rest (half a turn at most each way),
  // slower where the URDF's velocity limit needs it, up to 300 s; 0 writes
  // one frame at rest.
  double seconds_per_joint = 0.0;
  double fps = 30.0;  // [frames/s]
};

// Rest: each joint at 0, or at its limit nearest 0 when 0 is outside them.
Eigen::VectorXd rest_configuration(const robots::RobotModel& model);

// The configuration of every frame of the sweep [rad or m], RobotModel::dof_joints order.
std::vector<Eigen::VectorXd> sweep_configurations(const robots::RobotModel& model,
                                                  const RobotPreviewSettings& settings);

// Reads the URDF and its visual meshes and writes `out` (GLB) atomically,
// and the sweep's joint trajectory (exporters/joint_trajectory.h) when asked.
// The URDF's and the meshes' errors as robots::load_urdf and link_shapes
// give them, kBadInput for names the export cannot take (a link named like
// another's visual node); kCannotWrite when an output cannot be written, and
// then neither is left.
core::Result<void> write_robot_preview(const std::filesystem::path& urdf,
                                       const RobotPreviewSettings& settings, const std::filesystem::path& out,
                                       const std::optional<std::filesystem::path>& trajectory = std::nullopt);

}  // namespace eugene::jobs
