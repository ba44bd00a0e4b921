#pragma once
// Measurements of a generated walk, from the clip alone (forward kinematics of
// the written poses): what `eugene-gaitgen` prints and its tests assert.

#include "mocap/skeleton.h"
#include "tools/gaitgen/mannequin.h"

namespace eugene::gaitgen {

struct FootStats {
  // Sole contact points (heel, ball) within kPlantedHeight of the floor count
  // as planted; slide is the horizontal motion of that point between
  // consecutive planted frames [m/frame].
  double max_sole_slide = 0.0;
  double max_contact_height_error = 0.0;  // [m] |z| of planted sole points
  double min_sole_height = 0.0;           // [m] over all frames (< 0: below the floor)
  double min_swing_clearance = 0.0;       // [m] lowest sole point mid-swing
  // DESIGN §5 foot skate of the ankle and toe joints: frames where the joint
  // is within 3 cm of its rest height and slower than 0.15 m/s.
  double mean_joint_skate = 0.0;  // [m/frame]
  double max_joint_skate = 0.0;   // [m/frame]
};

struct WalkStats {
  double speed = 0.0;                                   // [m/s] root along the pelvis heading, whole clip
  double turn_rate = 0.0;                               // [rad/s] pelvis heading, first to last frame
  double root_height_min = 0.0, root_height_max = 0.0;  // [m]
  double lateral_sway = 0.0;  // [m] peak-to-peak of the root across the heading (straight walks)
  FootStats feet;             // both feet, worst of the two
};

inline constexpr double kPlantedHeight = 0.002;  // [m]

WalkStats measure_walk(const mocap::Clip& clip, const MannequinDims& dims);

}  // namespace eugene::gaitgen
