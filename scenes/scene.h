#pragma once
// A scene: the environment, the actors, the carried object and the task
// (DESIGN §1). Loaded from a YAML file (scenes/scene_loader.h, documented in
// docs/scene-format.md); all values here are SI and in the world frame
// (Z up, floor z = 0), whatever units the file used.

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "core/geometry.h"
#include "scenes/shapes.h"

namespace eugene::scenes {

// A planar configuration of a walking actor's base.
struct PlanarPose {
  double x = 0.0, y = 0.0;  // [m, world floor]
  double heading = 0.0;     // [rad] from +X toward +Y
};

struct ActorLimits {
  double max_speed = 1.4;              // [m/s]
  double max_acceleration = 0.8;       // [m/s^2]
  double max_turn_rate = 1.0;          // [rad/s]
  double max_turn_acceleration = 2.0;  // [rad/s^2]
};

enum class ActorKind { kHuman };

// The k-th actor's default gait phase [0, 1): the base-2 van der Corput
// sequence, each next phase halfway between those already taken.
inline double default_gait_phase(int k) {
  double phase = 0.0, bit = 0.5;
  for (; k > 0; k >>= 1, bit *= 0.5)
    if (k & 1) phase += bit;
  return phase;
}

struct Actor {
  std::string name;
  ActorKind kind = ActorKind::kHuman;
  std::filesystem::path motion_library;  // folder of BVH clips (absolute after loading)
  double radius = 0.3;                   // [m] bounding cylinder of the reduced model
  double height = 1.8;                   // [m]
  // [0, 1) where in its gait cycle the actor starts walking (0: left heel
  // strike); a scene file that does not say gives its actors 0, 0.5, 0.25,
  // 0.75, 0.125, ... in order (default_gait_phase), so people walking
  // together do not step in unison.
  double gait_phase = 0.0;
  ActorLimits limits;
  PlanarPose start, goal;
  int line = 0;  // where the actor is declared in the scene file, for later errors
};

enum class Hand { kLeft, kRight };

// Where one hand of one actor holds the object.
struct Grasp {
  int actor = 0;  // index into Scene::actors
  Hand hand = Hand::kLeft;
  core::Transform frame = core::Transform::Identity();  // [m, object frame] palm frame at the handle
};

struct CarriedObject {
  std::string name;
  std::vector<Body> parts;                              // poses [m, object frame]
  core::Transform start = core::Transform::Identity();  // [m, world]
  core::Transform goal = core::Transform::Identity();   // [m, world]
  bool keep_horizontal = false;                         // no roll or pitch: 4 DOF (x, y, z, yaw) instead of 6
  std::vector<Grasp> grasps;
  int line = 0;
};

struct PlanningSettings {
  int stop_after = 200;       // Visibility PRM stops after this many useless samples in a row
  int max_nodes = 5000;       // hard cap on roadmap nodes
  double time_budget = 10.0;  // [s] for learning plus query
  double resolution = 0.02;   // [m] local-path collision-check step (rotation scaled by object size)
  int max_tries = 5;          // ntry: plans tried before the run gives up (thesis Algorithm 4.1)
};

struct Camera {
  std::string name;
  core::Vec3 eye = core::Vec3::Zero();     // [m, world]
  core::Vec3 target = core::Vec3::Zero();  // [m, world]
  double fov = 50.0 * core::kPi / 180.0;   // [rad] vertical
};

struct Scene {
  std::string name;
  std::filesystem::path file;  // where it was loaded from, empty for built-in scenes
  double fps = 30.0;           // [frames/s] of every output
  std::uint64_t seed = 1;
  std::vector<Body> environment;  // static bodies [m, world]
  std::vector<Actor> actors;
  CarriedObject object;
  PlanningSettings planning;
  std::vector<Camera> cameras;
};

}  // namespace eugene::scenes
