#pragma once
// The reduced model the planner searches (thesis 3.4, 4.3.3.1; DESIGN §4):
// per actor a vertical cylinder on the floor (x, y, θ), the carried object with
// its full geometry in its free DOF (x, y, z, yaw when kept horizontal, else
// 6 DOF), and the non-rigid link from each carrier to its grasp frames
// (planning/reach.h).
//
// The model is constant and shared; collision queries go through a ModelData
// (the probes they move), one per thread.

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/error.h"
#include "core/geometry.h"
#include "planning/pose2.h"
#include "planning/reach.h"
#include "scenes/collision_world.h"
#include "scenes/scene.h"

namespace eugene::planning {

// One configuration of the whole system.
struct Configuration {
  std::vector<Pose2> actors;                            // per actor [m, world floor], heading [rad]
  core::Vec3 object_position = core::Vec3::Zero();      // [m, world] object frame origin
  core::Quat object_rotation = core::Quat::Identity();  // object frame → world; yaw only when kept horizontal
};

// Two things that overlap, for messages ("waiter" vs "wall_north").
struct Contact {
  std::string first, second;
};

// A grasp frame outside its hand's shell.
struct LinkBreak {
  int actor = 0;
  scenes::Hand hand = scenes::Hand::kLeft;
  double margin = 0.0;  // [m] negative: how far outside the shell
  // When the break is the hold leaving its rest: by how much the object is
  // turned [rad], shifted or let down [m], relative to the actor, beyond
  // ModelSettings::max_hold_turn, max_hold_shift or max_hold_drop.
  double turn = 0.0, shift = 0.0, drop = 0.0;
  std::string describe(const scenes::Scene& scene) const;
};

struct ModelSettings {
  // [m] the planner's cylinders and primitive object parts are inflated by
  // this much, so motion between two checked samples cannot graze an obstacle.
  double collision_margin = 0.005;
  // [rad] 6-DOF objects are sampled within this tilt of their start attitude.
  double max_tilt = 0.5;
  // [rad] a carrier holds the object turned at most this much (about the
  // vertical) from how it holds it at the start, its rest hold: a tray
  // swung round in front of the body puts a forearm through the belly.
  double max_hold_turn = core::deg_to_rad(25.0);
  // [m] and holds it at most this far, horizontally, from where it holds it
  // at the start, in the carrier's frame (heights are free: obstacles are
  // passed over).
  double max_hold_shift = 0.10;
  // [m] and no lower than this below the height it has at the start (a
  // tray let down to the hips puts the forearms through them); raising it
  // over obstacles is the shells' business.
  double max_hold_drop = 0.10;
  std::string validate() const;
};

// The constant part (after Pinocchio's Model/Data): the scene's geometry,
// the collision worlds and floor footprints, the reach models. Built once
// per run and shared — the planner, the cast's reach check and tuning read
// the same one; every query here is const. What a collision query moves is
// in ModelData, one per thread.
class ReducedModel {
 public:
  // One reach model per actor (same order as scene.actors). kBadInput when a
  // shape, a grasp's actor index or a reach model is unusable.
  static core::Result<std::shared_ptr<const ReducedModel>> make(const scenes::Scene& scene,
                                                                std::vector<ReachModel> reach,
                                                                const ModelSettings& settings = {});
  ReducedModel(ReducedModel&&) noexcept;
  ReducedModel& operator=(ReducedModel&&) noexcept;
  ~ReducedModel();

  const scenes::Scene& scene() const;
  const std::vector<ReachModel>& reach() const;
  const ModelSettings& settings() const;
  bool keep_horizontal() const;
  int actor_count() const;
  // [m] largest distance of an object part's bounding box corner from the
  // object origin: turns the object's rotation into a length.
  double object_radius() const;
  // The actors holding the object (an actor with at least one grasp).
  const std::vector<int>& carriers() const;
  // Actor a's rest hold: the object's horizontal position [m] and yaw [rad]
  // in a's base frame at the start, which it keeps within
  // ModelSettings::max_hold_shift and max_hold_turn.
  const core::Vec2& rest_hold(int actor) const;
  double rest_hold_yaw(int actor) const;
  // [m, world] axis-aligned box of the environment (and every start and goal),
  // where samples are drawn.
  const core::Vec3& bounds_min() const;
  const core::Vec3& bounds_max() const;
  // The environment's collision world, for other checks of the same scene (tuning).
  const scenes::CollisionWorld& world() const;

  Configuration start() const;  // from the scene
  Configuration goal() const;

  core::Transform object_pose(const Configuration& q) const;  // object frame → world
  // [m, world] palm position of a grasp at q.
  core::Vec3 grasp_position(const Configuration& q, const scenes::Grasp& grasp) const;
  // The grasp with the smallest margin when any is outside its shell.
  std::optional<LinkBreak> link_break(const Configuration& q) const;

 private:
  friend class ModelData;
  struct Impl;
  explicit ReducedModel(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

// The working data of collision queries on a model: the probes (the
// cylinders and object parts, placed by each query). One per thread; the
// model must outlive it.
class ModelData {
 public:
  static core::Result<ModelData> make(const ReducedModel& model);
  ModelData(ModelData&&) noexcept;
  ModelData& operator=(ModelData&&) noexcept;
  ~ModelData();

  const ReducedModel& model() const { return *model_; }

  // The first overlap found, in this order: actor–environment, actor–actor,
  // object–environment, object–non-carrier actor. nullopt when free. `margin`
  // false checks the nominal geometry (for independent verification).
  std::optional<Contact> collision(const Configuration& q, bool with_margin = true);
  // Whether actor `actor` alone at `base` overlaps the environment (margin included).
  bool actor_collides(int actor, const Pose2& base);
  bool valid(const Configuration& q) { return !model_->link_break(q) && !collision(q); }

 private:
  struct Probes;
  ModelData(const ReducedModel& model, std::unique_ptr<Probes> probes);
  const ReducedModel* model_;
  std::unique_ptr<Probes> probes_;
};

// Yaw [rad] of a rotation about world Z (the heading of its X axis).
double yaw_of(const core::Quat& rotation);

}  // namespace eugene::planning
