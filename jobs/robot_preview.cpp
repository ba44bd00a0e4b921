#include "jobs/robot_preview.h"

#include <algorithm>
#include <cmath>

#include "exporters/gltf_export.h"
#include "exporters/joint_trajectory.h"
#include "robots/link_shapes.h"
#include "robots/urdf_loader.h"

namespace eugene::jobs {

namespace {

// [s] A joint slower than this over its range is swept faster than its
// velocity limit (the trajectory file's largest ratio shows it): a URDF's
// 1e-4 rad/s would otherwise make millions of frames.
constexpr double kLongestJointSweep = 300.0;

}  // namespace

Eigen::VectorXd rest_configuration(const robots::RobotModel& model) {
  return Eigen::VectorXd::Zero(model.dof_count())
      .cwiseMax(model.lower_limits())
      .cwiseMin(model.upper_limits());
}

std::vector<Eigen::VectorXd> sweep_configurations(const robots::RobotModel& model,
                                                  const RobotPreviewSettings& settings) {
  const Eigen::VectorXd rest = rest_configuration(model);
  if (settings.seconds_per_joint <= 0.0 || model.dof_count() == 0) return {rest};
  const Eigen::VectorXd lower = model.lower_limits(), upper = model.upper_limits();
  const Eigen::VectorXd velocity = model.velocity_limits();
  std::vector<Eigen::VectorXd> frames;
  for (int d = 0; d < model.dof_count(); ++d) {
    // Half a turn at most each way: a UR5's ±2π would end where it began.
    const double high = std::min(upper[d], rest[d] + core::kPi);
    const double low = std::max(lower[d], rest[d] - core::kPi);
    // rest + A·sin(2πt/T) peaks at 2πA/T: slow enough for the URDF's limit.
    const double amplitude = std::max(high - rest[d], rest[d] - low);
    const double seconds = std::clamp(2.0 * core::kPi * amplitude / velocity[d], settings.seconds_per_joint,
                                      std::max(settings.seconds_per_joint, kLongestJointSweep));
    const int per_joint = std::max(2, static_cast<int>(std::ceil(seconds * settings.fps)));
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
                                       const RobotPreviewSettings& settings, const std::filesystem::path& out,
                                       const std::optional<std::filesystem::path>& trajectory) {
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
  // Names are the URDF's: one the export cannot take is the file's fault.
  if (const std::string problem = exporters::export_problem(scene); !problem.empty())
    return core::bad_input(urdf.string(), 0, "cannot export the robot: " + problem);
  if (auto written = exporters::write_gltf(scene, out, exporters::GltfFormat::kGlb); !written) return written;
  if (trajectory) {
    auto written = exporters::write_joint_trajectory(*model, scene.robots.front().configurations,
                                                     settings.fps, *trajectory);
    if (!written) {
      // Both outputs or neither.
      std::error_code ignored;
      std::filesystem::remove(out, ignored);
      return written;
    }
  }
  return {};
}

}  // namespace eugene::jobs
