#pragma once
// A robot arm as the kinematics solvers see it: the chain of joints from a
// base link down to a tip link, placed at the zero configuration.

#include <string>
#include <vector>

#include "core/error.h"
#include "kinematics/seven_r_ik.h"
#include "kinematics/six_r_ik.h"
#include "robots/robot_model.h"

namespace eugene::robots {

struct ArmChain {
  int base_link = -1, tip_link = -1;
  std::vector<int> joints;  // movable joints, base to tip (RobotModel::joints indices)
  std::vector<int> dofs;    // their configuration indices, same order
};

// The movable joints between `base_link` and its descendant `tip_link`.
// kBadInput when a link is absent, the tip is not below the base, or a joint
// on the way is a mimic.
core::Result<ArmChain> arm_chain(const RobotModel& model, const std::string& base_link,
                                 const std::string& tip_link);

// The chain as a 6R arm for the UR-family solver: axes and tool frame at zero in the base
// link's frame [m], limits from the URDF. kBadInput when the chain is not six
// revolute or continuous joints; SixRIk::make checks the geometry.
core::Result<kinematics::SixRArm> six_r_arm(const RobotModel& model, const ArmChain& chain);

// The same for seven joints, for the PR2-family solver (kinematics/seven_r_ik.h).
core::Result<kinematics::SevenRArm> seven_r_arm(const RobotModel& model, const ArmChain& chain);

}  // namespace eugene::robots
