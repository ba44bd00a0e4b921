#include "exporters/joint_trajectory.h"

#include <cmath>

#include <nlohmann/json.hpp>

#include "core/files.h"

namespace eugene::exporters {

std::vector<Eigen::VectorXd> joint_velocities(const std::vector<Eigen::VectorXd>& configurations,
                                              double fps) {
  const std::size_t n = configurations.size();
  std::vector<Eigen::VectorXd> velocities;
  for (std::size_t f = 0; f < n; ++f) {
    if (n == 1) {
      velocities.push_back(Eigen::VectorXd::Zero(configurations[0].size()));
      continue;
    }
    const std::size_t before = f == 0 ? 0 : f - 1, after = f + 1 == n ? f : f + 1;
    velocities.push_back((configurations[after] - configurations[before]) * fps /
                         static_cast<double>(after - before));
  }
  return velocities;
}

VelocityRatio largest_velocity_ratio(const robots::RobotModel& model,
                                     const std::vector<Eigen::VectorXd>& velocities) {
  const Eigen::VectorXd limits = model.velocity_limits();
  VelocityRatio largest;
  for (std::size_t f = 0; f < velocities.size(); ++f) {
    for (int d = 0; d < model.dof_count(); ++d) {
      if (!std::isfinite(limits[d])) continue;
      const double ratio = std::abs(velocities[f][d]) / limits[d];
      if (largest.dof < 0 || ratio > largest.ratio) largest = {ratio, d, static_cast<int>(f)};
    }
  }
  return largest;
}

core::Result<void> write_joint_trajectory(const robots::RobotModel& model,
                                          const std::vector<Eigen::VectorXd>& configurations, double fps,
                                          const std::filesystem::path& out) {
  if (!(fps > 0.0) || configurations.empty())
    return core::fail(core::ErrorCode::kInternal, "a joint trajectory needs frames and a positive fps",
                      out.string());
  for (const Eigen::VectorXd& q : configurations) {
    if (q.size() != model.dof_count() || !q.allFinite())
      return core::fail(core::ErrorCode::kInternal,
                        "configurations of another robot than '" + model.name + "'", out.string());
  }
  using nlohmann::ordered_json;
  const std::vector<Eigen::VectorXd> velocities = joint_velocities(configurations, fps);
  const Eigen::VectorXd limits = model.velocity_limits();
  ordered_json names = ordered_json::array(), limit_list = ordered_json::array();
  for (int d = 0; d < model.dof_count(); ++d) {
    names.push_back(
        model.joints[static_cast<std::size_t>(model.dof_joints[static_cast<std::size_t>(d)])].name);
    limit_list.push_back(std::isfinite(limits[d]) ? ordered_json(limits[d]) : ordered_json());
  }
  const VelocityRatio largest = largest_velocity_ratio(model, velocities);
  ordered_json points = ordered_json::array();
  for (std::size_t f = 0; f < configurations.size(); ++f) {
    points.push_back({{"time", static_cast<double>(f) / fps},
                      {"positions", std::vector<double>(configurations[f].data(),
                                                        configurations[f].data() + configurations[f].size())},
                      {"velocities", std::vector<double>(velocities[f].data(),
                                                         velocities[f].data() + velocities[f].size())}});
  }
  const ordered_json document = {
      {"format", "eugene-joint-trajectory"},
      {"version", 1},
      {"robot", model.name},
      {"urdf", model.file.string()},
      {"fps", fps},
      {"joints", names},
      {"velocity_limits", limit_list},
      {"largest_velocity_ratio",
       {{"ratio", largest.ratio},
        {"joint",
         largest.dof < 0 ? ordered_json() : ordered_json(names[static_cast<std::size_t>(largest.dof)])},
        {"frame", largest.frame}}},
      {"points", points}};
  return core::write_file_atomic(out, document.dump(1) + "\n");
}

}  // namespace eugene::exporters
