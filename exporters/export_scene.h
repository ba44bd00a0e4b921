#pragma once
// What an export holds: the actors (skeleton, clip, fitted body), the robots
// (links and their visual shapes, joint positions per frame), the carried
// object and its track, the environment, the cameras and the run's metadata. Filled by jobs/ from a run,
// written by gltf_export.h, drawn by render/ (render::from_export).

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/geometry.h"
#include "exporters/body_mesh.h"
#include "mocap/skeleton.h"
#include "robots/link_shapes.h"
#include "robots/robot_model.h"
#include "scenes/scene.h"
#include "scenes/shapes.h"

namespace eugene::exporters {

struct ExportActor {
  std::string name;
  const mocap::Skeleton* skeleton = nullptr;
  // Poses of *skeleton [m, world], one per frame at ExportScene::fps (the
  // clip's fps must equal it: resample first).
  const mocap::Clip* clip = nullptr;
  BodyMesh mesh;  // fitted to *skeleton (fit_body_mesh)
};

struct ExportRobot {
  std::string name;
  const robots::RobotModel* model = nullptr;
  std::vector<robots::LinkShape> visuals;   // each in its link's frame [m]
  std::vector<core::Transform> root_track;  // root link → world per frame at ExportScene::fps [m, world]
  // Per frame, RobotModel::dof_joints order [rad or m]; as many as root_track.
  std::vector<Eigen::VectorXd> configurations;
};

struct ExportObject {
  std::string name;
  std::vector<scenes::Body> parts;     // poses [m, object frame]
  std::vector<core::Transform> track;  // object -> world per frame at ExportScene::fps [m, world]
};

struct ExportScene {
  std::string name = "eugene";  // names the root node and the animation
  std::vector<ExportActor> actors;
  std::vector<ExportRobot> robots;
  std::optional<ExportObject> object;
  std::vector<scenes::Body> environment;  // static, poses [m, world]
  std::vector<scenes::Camera> cameras;    // [m, world], written as glTF camera nodes named after them
  double fps = 30.0;                      // [frames/s] of every animated track
  std::string generator;                  // e.g. "eugene 0.1.0"
  std::string scene_hash;
  std::uint64_t seed = 0;
};

}  // namespace eugene::exporters
