#pragma once
// Joint roles: which joint is the pelvis, the knees, the wrists... found from
// common naming schemes (CMU, Bandai Namco, Mixamo, UE mannequin, Eugene's
// mannequin) or given by a mapping file, so nothing downstream depends on one
// skeleton's names.

#include <filesystem>
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "core/error.h"
#include "mocap/skeleton.h"

namespace eugene::mocap {

// Which side of the body a joint name marks.
enum class Side { kCentre, kLeft, kRight };

// A joint name taken apart for matching across naming schemes.
struct JointNameParts {
  Side side = Side::kCentre;
  // Lowercase letters and digits without namespace ("mixamorig:"), tool prefix
  // ("Bip01", "DEF", "joint") or side marker: "LeftUpLeg" -> "upleg".
  std::string base;
  // The whole name with its side marker replaced by '*': equal for a joint and
  // its mirror partner ("LeftUpLeg", "RightUpLeg" -> "*UpLeg"); empty for centre joints.
  std::string pattern;
};

// Side markers recognised: Left/Right anywhere in a word (LeftArm, HandLeft),
// a separate L/R word (Shoulder_L, hand.r, "Bip01 L Thigh"), an L/R letter
// before a capital (LHipJoint, lThigh) or a capital L/R after a lowercase
// letter at the end (ThighL).
JointNameParts parse_joint_name(std::string_view name);

struct LegRoles {
  int hip = -1, knee = -1, ankle = -1, toe = -1;  // toe may stay -1 (no toe joint)
};

struct ArmRoles {
  int clavicle = -1, shoulder = -1, elbow = -1, wrist = -1;  // clavicle may stay -1
};

struct JointRoles {
  int pelvis = -1;
  std::vector<int> spine;    // pelvis child to chest, root-to-tip order, may be empty
  int neck = -1, head = -1;  // neck -1 when the head sits on the chest that carries the arms
  LegRoles left_leg, right_leg;
  ArmRoles left_arm, right_arm;
};

// Explicit role -> joint name assignments, e.g. {"pelvis": "Hips",
// "left_knee": "LeftLeg"}. Role keys: pelvis, spine (several, comma
// separated), neck, head, {left,right}_{hip,knee,ankle,toe},
// {left,right}_{clavicle,shoulder,elbow,wrist}.
using RoleMapping = std::map<std::string, std::string>;

// Reads a mapping file: one `role: JointName` per line, `#` comments.
core::Result<RoleMapping> read_role_mapping(const std::filesystem::path& path);

// Roles of the skeleton's joints. Names in `overrides` win over the built-in
// naming schemes. Fails with kBadInput listing every required role that was
// not found (toe and clavicle are optional).
core::Result<JointRoles> find_roles(const Skeleton& skeleton, const RoleMapping& overrides = {});

// What find_roles can find on a skeleton that need not be a whole person (legs
// only, a prop, an animal): the roles found (the others -1) and the required
// roles it lacks, by name. Errors only for an unusable skeleton or mapping.
struct PartialRoles {
  JointRoles roles;
  std::vector<std::string> missing;
};
core::Result<PartialRoles> find_available_roles(const Skeleton& skeleton, const RoleMapping& overrides = {});

}  // namespace eugene::mocap
