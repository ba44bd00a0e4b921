#include "jobs/robot_preview.h"

#include <algorithm>
#include <cmath>

#include "exporters/gltf_export.h"
#include "robots/link_shapes.h"
#include "robots/urdf_loader.h"

namespace eugene::jobs {

Eigen::VectorXd rest_configuration(const robots::RobotModel& model) {
  return Eigen::VectorXd::Zero(model.dof_count())
      .cwiseMax(model.lower_limits())
      .cwiseMin(model.upper_limits());
}

std::vector<Eigen::VectorXd> sweep_configurations(const robots::RobotModel& model,
                                                  const RobotPreviewSettings& settings) {
  const Eigen::VectorXd rest = rest_configuration(model);
  const int per_joint = static_cast<int>(std::lround(settings.seconds_per_joint * settings.fps));
  if (per_joint < 2 || model.dof_count() == 0) return {rest};
  const Eigen::VectorXd lower = model.lower_limits(), upper = model.upper_limits();
  std::vector<Eigen::VectorXd> frames;
  for (int d = 0; d < model.dof_count(); ++d) {
    // Half a turn at most each way: a UR5's ±2π would end where it began.
    const double high = std::min(upper[d], rest[d] + core::kPi);
    const double low = std::max(lower[d], rest[d] - core::kPi);
    for (int f = 0; f < per_joint; ++f) {
      const double wave = std::sin(2.0 * core::kPi * f / per_joint);
      Eigen::VectorXd q = rest;
      q[d] = wave >= 0 ? rest[d] + wave * (high - rest[d]) : rest[d] + wave * (rest[d] - low);
      frames.push_back(q);
    }
  }
  frames.push_back(rest);
  return frames;
}

core::Result<void> write_robot_preview(const std::filesystem::path& urdf,
                                       const RobotPreviewSettings& settings,
                                       const std::filesystem::path& out) {
  auto model = robots::load_urdf(urdf, {.search_path = settings.search_path});
  if (!model) return std::unexpected(model.error());
  auto visuals = robots::link_shapes(*model, robots::GeometrySet::kVisual);
  if (!visuals) return std::unexpected(visuals.error());
  exporters::ExportScene scene;
  scene.name = "robot_preview";
  scene.fps = settings.fps;
  scene.generator = std::string("eugene ") + EUGENE_VERSION;
  exporters::ExportRobot robot{
      model->name, &*model, std::move(*visuals), {}, sweep_configurations(*model, settings)};
  robot.root_track.assign(robot.configurations.size(), core::Transform::Identity());
  scene.robots.push_back(std::move(robot));
  return exporters::write_gltf(scene, out, exporters::GltfFormat::kGlb);
}

}  // namespace eugene::jobs
