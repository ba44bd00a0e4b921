#include "mocap/roles.h"

#include <algorithm>
#include <fstream>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "core/files.h"
#include "mocap/bvh.h"
#include "tests/support/test_paths.h"

namespace eugene::mocap {
namespace {

// A skeleton from (name, parent name) pairs in parents-first order; offsets
// are irrelevant to roles, so every bone is 10 cm long.
Skeleton make_skeleton(const std::vector<std::pair<std::string, std::string>>& joints) {
  Skeleton skeleton;
  for (const auto& [name, parent] : joints) {
    Joint joint;
    joint.name = name;
    joint.parent = parent.empty() ? -1 : skeleton.find(parent);
    EXPECT_TRUE(parent.empty() || joint.parent >= 0) << "parent " << parent << " of " << name;
    joint.offset = parent.empty() ? Vec3::Zero() : Vec3(0, 0, 0.1);
    skeleton.joints.push_back(joint);
  }
  EXPECT_EQ(skeleton.validate(), "");
  return skeleton;
}

// Roles as role -> joint name, the form the expectations are written in.
std::map<std::string, std::string> named(const Skeleton& s, const JointRoles& r) {
  std::map<std::string, std::string> out;
  auto put = [&](const std::string& role, int joint) {
    if (joint >= 0) out[role] = s.joints[joint].name;
  };
  put("pelvis", r.pelvis);
  put("neck", r.neck);
  put("head", r.head);
  std::string spine;
  for (int j : r.spine) spine += (spine.empty() ? "" : ",") + s.joints[j].name;
  if (!spine.empty()) out["spine"] = spine;
  for (auto [leg, side] : {std::pair{&r.left_leg, "left_"}, {&r.right_leg, "right_"}}) {
    put(std::string(side) + "hip", leg->hip);
    put(std::string(side) + "knee", leg->knee);
    put(std::string(side) + "ankle", leg->ankle);
    put(std::string(side) + "toe", leg->toe);
  }
  for (auto [arm, side] : {std::pair{&r.left_arm, "left_"}, {&r.right_arm, "right_"}}) {
    put(std::string(side) + "clavicle", arm->clavicle);
    put(std::string(side) + "shoulder", arm->shoulder);
    put(std::string(side) + "elbow", arm->elbow);
    put(std::string(side) + "wrist", arm->wrist);
  }
  return out;
}

std::map<std::string, std::string> roles_of(const Skeleton& skeleton, const RoleMapping& overrides = {}) {
  auto roles = find_roles(skeleton, overrides);
  EXPECT_TRUE(roles.has_value()) << (roles ? "" : roles.error().what());
  return roles ? named(skeleton, *roles) : std::map<std::string, std::string>{};
}

using Names = std::vector<std::pair<std::string, std::string>>;

// The CMU skeleton as the assimp test models and the CMU conversions have it.
const Names kCmu = {
    {"Hips", ""},
    {"LHipJoint", "Hips"},
    {"LeftUpLeg", "LHipJoint"},
    {"LeftLeg", "LeftUpLeg"},
    {"LeftFoot", "LeftLeg"},
    {"LeftToeBase", "LeftFoot"},
    {"RHipJoint", "Hips"},
    {"RightUpLeg", "RHipJoint"},
    {"RightLeg", "RightUpLeg"},
    {"RightFoot", "RightLeg"},
    {"RightToeBase", "RightFoot"},
    {"LowerBack", "Hips"},
    {"Spine", "LowerBack"},
    {"Spine1", "Spine"},
    {"Neck", "Spine1"},
    {"Neck1", "Neck"},
    {"Head", "Neck1"},
    {"LeftShoulder", "Spine1"},
    {"LeftArm", "LeftShoulder"},
    {"LeftForeArm", "LeftArm"},
    {"LeftHand", "LeftForeArm"},
    {"LeftFingerBase", "LeftHand"},
    {"LeftHandIndex1", "LeftFingerBase"},
    {"LThumb", "LeftHand"},
    {"RightShoulder", "Spine1"},
    {"RightArm", "RightShoulder"},
    {"RightForeArm", "RightArm"},
    {"RightHand", "RightForeArm"},
    {"RightFingerBase", "RightHand"},
    {"RightHandIndex1", "RightFingerBase"},
    {"RThumb", "RightHand"},
};

TEST(JointNames, SideMarkersOfEveryScheme) {
  struct Case {
    std::string name;
    Side side;
    std::string base, pattern;
  };
  const std::vector<Case> cases = {
      {"LeftUpLeg", Side::kLeft, "upleg", "*UpLeg"},
      {"RightToeBase", Side::kRight, "toebase", "*ToeBase"},
      {"LHipJoint", Side::kLeft, "hipjoint", "*HipJoint"},
      {"LowerBack", Side::kCentre, "lowerback", ""},
      {"Shoulder_L", Side::kLeft, "shoulder", "Shoulder_*"},
      {"LowerLeg_R", Side::kRight, "lowerleg", "LowerLeg_*"},
      {"mixamorig:LeftForeArm", Side::kLeft, "forearm", "mixamorig:*ForeArm"},
      {"mixamorig:Hips", Side::kCentre, "hips", ""},
      {"thigh_twist_01_l", Side::kLeft, "thightwist01", "thigh_twist_01_*"},
      {"spine_lower", Side::kCentre, "spinelower", ""},
      {"hand.R", Side::kRight, "hand", "hand.*"},
      {"DEF-upper_arm.L", Side::kLeft, "upperarm", "DEF-upper_arm.*"},
      {"Bip01 L Thigh", Side::kLeft, "thigh", "Bip01 * Thigh"},
      {"lThigh", Side::kLeft, "thigh", "*Thigh"},
      {"HandLeft", Side::kLeft, "hand", "Hand*"},
      {"ThighR", Side::kRight, "thigh", "Thigh*"},
      {"joint_Root", Side::kCentre, "root", ""},
      {"Collar", Side::kCentre, "collar", ""},
  };
  for (const Case& c : cases) {
    const JointNameParts parts = parse_joint_name(c.name);
    EXPECT_EQ(parts.side, c.side) << c.name;
    EXPECT_EQ(parts.base, c.base) << c.name;
    EXPECT_EQ(parts.pattern, c.pattern) << c.name;
  }
}

TEST(FindRoles, Cmu) {
  const auto roles = roles_of(make_skeleton(kCmu));
  const std::map<std::string, std::string> expected = {
      {"pelvis", "Hips"},
      {"spine", "LowerBack,Spine,Spine1"},
      {"neck", "Neck"},
      {"head", "Head"},
      {"left_hip", "LeftUpLeg"},
      {"left_knee", "LeftLeg"},
      {"left_ankle", "LeftFoot"},
      {"left_toe", "LeftToeBase"},
      {"right_hip", "RightUpLeg"},
      {"right_knee", "RightLeg"},
      {"right_ankle", "RightFoot"},
      {"right_toe", "RightToeBase"},
      {"left_clavicle", "LeftShoulder"},
      {"left_shoulder", "LeftArm"},
      {"left_elbow", "LeftForeArm"},
      {"left_wrist", "LeftHand"},
      {"right_clavicle", "RightShoulder"},
      {"right_shoulder", "RightArm"},
      {"right_elbow", "RightForeArm"},
      {"right_wrist", "RightHand"},
  };
  EXPECT_EQ(roles, expected);
}

TEST(FindRoles, BandaiNamco) {
  Names names = {{"joint_Root", ""}, {"Hips", "joint_Root"}, {"Spine", "Hips"},
                 {"Chest", "Spine"}, {"Neck", "Chest"},      {"Head", "Neck"}};
  for (std::string s : {"L", "R"}) {
    names.insert(names.end(), {{"Shoulder_" + s, "Chest"},
                               {"UpperArm_" + s, "Shoulder_" + s},
                               {"LowerArm_" + s, "UpperArm_" + s},
                               {"Hand_" + s, "LowerArm_" + s}});
  }
  for (std::string s : {"L", "R"}) {
    names.insert(names.end(), {{"UpperLeg_" + s, "Hips"},
                               {"LowerLeg_" + s, "UpperLeg_" + s},
                               {"Foot_" + s, "LowerLeg_" + s},
                               {"Toes_" + s, "Foot_" + s}});
  }
  const auto roles = roles_of(make_skeleton(names));
  EXPECT_EQ(roles.at("pelvis"), "Hips");
  EXPECT_EQ(roles.at("spine"), "Spine,Chest");
  EXPECT_EQ(roles.at("neck"), "Neck");
  EXPECT_EQ(roles.at("head"), "Head");
  EXPECT_EQ(roles.at("left_hip"), "UpperLeg_L");
  EXPECT_EQ(roles.at("left_knee"), "LowerLeg_L");
  EXPECT_EQ(roles.at("left_ankle"), "Foot_L");
  EXPECT_EQ(roles.at("left_toe"), "Toes_L");
  EXPECT_EQ(roles.at("right_clavicle"), "Shoulder_R");
  EXPECT_EQ(roles.at("right_shoulder"), "UpperArm_R");
  EXPECT_EQ(roles.at("right_elbow"), "LowerArm_R");
  EXPECT_EQ(roles.at("right_wrist"), "Hand_R");
}

TEST(FindRoles, Mixamo) {
  const std::string p = "mixamorig:";
  Names names = {{p + "Hips", ""},
                 {p + "Spine", p + "Hips"},
                 {p + "Spine1", p + "Spine"},
                 {p + "Spine2", p + "Spine1"},
                 {p + "Neck", p + "Spine2"},
                 {p + "Head", p + "Neck"},
                 {p + "HeadTop_End", p + "Head"}};
  for (std::string s : {"Left", "Right"}) {
    names.insert(names.end(), {{p + s + "Shoulder", p + "Spine2"},
                               {p + s + "Arm", p + s + "Shoulder"},
                               {p + s + "ForeArm", p + s + "Arm"},
                               {p + s + "Hand", p + s + "ForeArm"},
                               {p + s + "HandThumb1", p + s + "Hand"},
                               {p + s + "HandIndex1", p + s + "Hand"},
                               {p + s + "UpLeg", p + "Hips"},
                               {p + s + "Leg", p + s + "UpLeg"},
                               {p + s + "Foot", p + s + "Leg"},
                               {p + s + "ToeBase", p + s + "Foot"},
                               {p + s + "Toe_End", p + s + "ToeBase"}});
  }
  const auto roles = roles_of(make_skeleton(names));
  EXPECT_EQ(roles.at("pelvis"), p + "Hips");
  EXPECT_EQ(roles.at("spine"), p + "Spine," + p + "Spine1," + p + "Spine2");
  EXPECT_EQ(roles.at("neck"), p + "Neck");
  EXPECT_EQ(roles.at("head"), p + "Head");
  EXPECT_EQ(roles.at("left_hip"), p + "LeftUpLeg");
  EXPECT_EQ(roles.at("left_knee"), p + "LeftLeg");
  EXPECT_EQ(roles.at("left_ankle"), p + "LeftFoot");
  EXPECT_EQ(roles.at("left_toe"), p + "LeftToeBase");
  EXPECT_EQ(roles.at("right_clavicle"), p + "RightShoulder");
  EXPECT_EQ(roles.at("right_shoulder"), p + "RightArm");
  EXPECT_EQ(roles.at("right_elbow"), p + "RightForeArm");
  EXPECT_EQ(roles.at("right_wrist"), p + "RightHand");
}

TEST(FindRoles, UnrealMannequinWithTwistAndIkBones) {
  Names names = {{"root", ""},
                 {"pelvis", "root"},
                 {"spine_01", "pelvis"},
                 {"spine_02", "spine_01"},
                 {"spine_03", "spine_02"},
                 {"neck_01", "spine_03"},
                 {"head", "neck_01"},
                 {"ik_foot_root", "root"},
                 {"ik_hand_root", "root"}};
  for (std::string s : {"l", "r"}) {
    names.insert(names.end(), {{"clavicle_" + s, "spine_03"},
                               {"upperarm_" + s, "clavicle_" + s},
                               {"lowerarm_" + s, "upperarm_" + s},
                               {"hand_" + s, "lowerarm_" + s},
                               {"lowerarm_twist_01_" + s, "lowerarm_" + s},
                               {"upperarm_twist_01_" + s, "upperarm_" + s},
                               {"thigh_" + s, "pelvis"},
                               {"calf_" + s, "thigh_" + s},
                               {"foot_" + s, "calf_" + s},
                               {"ball_" + s, "foot_" + s},
                               {"calf_twist_01_" + s, "calf_" + s},
                               {"thigh_twist_01_" + s, "thigh_" + s},
                               {"ik_foot_" + s, "ik_foot_root"},
                               {"ik_hand_" + s, "ik_hand_root"}});
  }
  const auto roles = roles_of(make_skeleton(names));
  EXPECT_EQ(roles.at("pelvis"), "pelvis");
  EXPECT_EQ(roles.at("spine"), "spine_01,spine_02,spine_03");
  EXPECT_EQ(roles.at("neck"), "neck_01");
  EXPECT_EQ(roles.at("head"), "head");
  EXPECT_EQ(roles.at("left_hip"), "thigh_l");
  EXPECT_EQ(roles.at("left_knee"), "calf_l");
  EXPECT_EQ(roles.at("left_ankle"), "foot_l");
  EXPECT_EQ(roles.at("left_toe"), "ball_l");
  EXPECT_EQ(roles.at("right_clavicle"), "clavicle_r");
  EXPECT_EQ(roles.at("right_shoulder"), "upperarm_r");
  EXPECT_EQ(roles.at("right_elbow"), "lowerarm_r");
  EXPECT_EQ(roles.at("right_wrist"), "hand_r");
}

TEST(FindRoles, EugeneMannequin) {
  Names names = {{"pelvis", ""},
                 {"spine_lower", "pelvis"},
                 {"spine_upper", "spine_lower"},
                 {"neck", "spine_upper"},
                 {"head", "neck"}};
  for (std::string s : {"l", "r"}) {
    names.insert(names.end(), {{"clavicle_" + s, "spine_upper"},
                               {"shoulder_" + s, "clavicle_" + s},
                               {"elbow_" + s, "shoulder_" + s},
                               {"wrist_" + s, "elbow_" + s},
                               {"hip_" + s, "pelvis"},
                               {"knee_" + s, "hip_" + s},
                               {"ankle_" + s, "knee_" + s},
                               {"toe_" + s, "ankle_" + s}});
  }
  const auto roles = roles_of(make_skeleton(names));
  const std::map<std::string, std::string> expected = {
      {"pelvis", "pelvis"},
      {"spine", "spine_lower,spine_upper"},
      {"neck", "neck"},
      {"head", "head"},
      {"left_hip", "hip_l"},
      {"left_knee", "knee_l"},
      {"left_ankle", "ankle_l"},
      {"left_toe", "toe_l"},
      {"right_hip", "hip_r"},
      {"right_knee", "knee_r"},
      {"right_ankle", "ankle_r"},
      {"right_toe", "toe_r"},
      {"left_clavicle", "clavicle_l"},
      {"left_shoulder", "shoulder_l"},
      {"left_elbow", "elbow_l"},
      {"left_wrist", "wrist_l"},
      {"right_clavicle", "clavicle_r"},
      {"right_shoulder", "shoulder_r"},
      {"right_elbow", "elbow_r"},
      {"right_wrist", "wrist_r"},
  };
  EXPECT_EQ(roles, expected);
}

TEST(FindRoles, ArmWithoutClavicleLeavesItUnset) {
  Names names = {{"Hips", ""}, {"Spine", "Hips"}, {"Neck", "Spine"}, {"Head", "Neck"}};
  for (std::string s : {"Left", "Right"}) {
    names.insert(names.end(), {{s + "Arm", "Spine"},
                               {s + "ForeArm", s + "Arm"},
                               {s + "Hand", s + "ForeArm"},
                               {s + "UpLeg", "Hips"},
                               {s + "Leg", s + "UpLeg"},
                               {s + "Foot", s + "Leg"}});
  }
  const Skeleton skeleton = make_skeleton(names);
  const auto roles = find_roles(skeleton);
  ASSERT_TRUE(roles.has_value()) << roles.error().what();
  EXPECT_EQ(roles->left_arm.clavicle, -1);
  EXPECT_EQ(roles->left_arm.shoulder, skeleton.find("LeftArm"));
  EXPECT_EQ(roles->left_leg.toe, -1);
}

// Arms with clavicles hanging from `chest`, legs from Hips.
void add_limbs(Names& names, const std::string& chest) {
  for (std::string s : {"Left", "Right"}) {
    names.insert(names.end(), {{s + "Shoulder", chest},
                               {s + "Arm", s + "Shoulder"},
                               {s + "ForeArm", s + "Arm"},
                               {s + "Hand", s + "ForeArm"},
                               {s + "UpLeg", "Hips"},
                               {s + "Leg", s + "UpLeg"},
                               {s + "Foot", s + "Leg"}});
  }
}

// Spine carries the shoulders and the head, and there is no neck joint: the
// spine is Spine, and no joint is taken for a neck.
TEST(FindRoles, AHeadOnTheChestHasNoNeck) {
  Names names = {{"Hips", ""}, {"Spine", "Hips"}, {"Head", "Spine"}};
  add_limbs(names, "Spine");
  const Skeleton skeleton = make_skeleton(names);
  const auto roles = find_roles(skeleton);
  ASSERT_TRUE(roles.has_value()) << roles.error().what();
  EXPECT_EQ(roles->spine, std::vector<int>{skeleton.find("Spine")});
  EXPECT_EQ(roles->neck, -1);
  EXPECT_EQ(roles->head, skeleton.find("Head"));
  EXPECT_EQ(roles->left_arm.clavicle, skeleton.find("LeftShoulder"));
}

// With a neck joint between the chest and the head, that joint is the neck
// even when the arms hang from the chest.
TEST(FindRoles, ANeckBetweenChestAndHeadIsTheNeck) {
  Names names = {
      {"Hips", ""}, {"Spine", "Hips"}, {"Spine1", "Spine"}, {"Throat", "Spine1"}, {"Head", "Throat"}};
  add_limbs(names, "Spine1");
  const Skeleton skeleton = make_skeleton(names);
  const auto roles = find_roles(skeleton);
  ASSERT_TRUE(roles.has_value()) << roles.error().what();
  EXPECT_EQ(roles->spine, (std::vector<int>{skeleton.find("Spine"), skeleton.find("Spine1")}));
  EXPECT_EQ(roles->neck, skeleton.find("Throat"));
}

TEST(FindRoles, MappingOverridesWinAndDeriveTheRest) {
  // A skeleton whose legs no scheme names: the mapping gives the ankles and
  // the knees and hips follow from the hierarchy.
  Names names = {{"Hips", ""}, {"Spine", "Hips"}, {"Neck", "Spine"}, {"Head", "Neck"}};
  for (std::string s : {"Left", "Right"}) {
    names.insert(names.end(), {{s + "Arm", "Spine"},
                               {s + "ForeArm", s + "Arm"},
                               {s + "Hand", s + "ForeArm"},
                               {s + "B1", "Hips"},
                               {s + "B2", s + "B1"},
                               {s + "B3", s + "B2"}});
  }
  const Skeleton skeleton = make_skeleton(names);
  const auto roles =
      roles_of(skeleton, {{"left_ankle", "LeftB3"}, {"right_ankle", "RightB3"}, {"head", "Neck"}});
  EXPECT_EQ(roles.at("left_ankle"), "LeftB3");
  EXPECT_EQ(roles.at("left_knee"), "LeftB2");
  EXPECT_EQ(roles.at("left_hip"), "LeftB1");
  EXPECT_EQ(roles.at("pelvis"), "Hips");
  EXPECT_EQ(roles.at("head"), "Neck");
  // Spine carries the arms and the head: it is the spine, not a neck (issue 13).
  EXPECT_EQ(roles.at("spine"), "Spine");
  EXPECT_FALSE(roles.contains("neck"));
}

TEST(FindRoles, MissingRolesAreAllListed) {
  Names names = {{"Hips", ""},          {"Spine", "Hips"},        {"Head", "Spine"},
                 {"LeftUpLeg", "Hips"}, {"LeftLeg", "LeftUpLeg"}, {"LeftFoot", "LeftLeg"}};
  const auto roles = find_roles(make_skeleton(names));
  ASSERT_FALSE(roles.has_value());
  EXPECT_EQ(roles.error().code, core::ErrorCode::kBadInput);
  EXPECT_EQ(roles.error().message,
            "cannot find the joints for roles: right_hip, right_knee, right_ankle, left_shoulder, "
            "left_elbow, left_wrist, right_shoulder, right_elbow, right_wrist (name them in a role mapping)");
}

TEST(FindRoles, MappingNamingAnAbsentJointIsRefused) {
  const auto roles = find_roles(make_skeleton(kCmu), {{"left_knee", "LeftKnee"}});
  ASSERT_FALSE(roles.has_value());
  EXPECT_EQ(roles.error().code, core::ErrorCode::kBadInput);
  EXPECT_NE(roles.error().message.find("'LeftKnee'"), std::string::npos) << roles.error().message;
}

TEST(RoleMapping, ReadsRolesCommentsAndColonNames) {
  const auto dir = eugene::testing::temp_dir("role_mapping");
  const auto path = dir / "map.txt";
  std::ofstream(path) << "# Mixamo rig with a renamed pelvis\n"
                         "pelvis: mixamorig:Root   # the file calls it Root\n"
                         "\n"
                         "  left_knee :  LeftLeg\n"
                         "spine: A, B\n";
  const auto mapping = read_role_mapping(path);
  ASSERT_TRUE(mapping.has_value()) << mapping.error().what();
  const RoleMapping expected = {{"pelvis", "mixamorig:Root"}, {"left_knee", "LeftLeg"}, {"spine", "A, B"}};
  EXPECT_EQ(*mapping, expected);
}

TEST(RoleMapping, ErrorsCarryFileAndLine) {
  const auto dir = eugene::testing::temp_dir("role_mapping_errors");
  auto write_and_read = [&](const std::string& name, const std::string& text) {
    std::ofstream(dir / name) << text;
    return read_role_mapping(dir / name);
  };
  const auto unknown = write_and_read("unknown.txt", "pelvis: Hips\n# ok\nleft_foot: LeftFoot\n");
  ASSERT_FALSE(unknown.has_value());
  EXPECT_EQ(unknown.error().code, core::ErrorCode::kBadInput);
  EXPECT_EQ(unknown.error().line, 3);
  EXPECT_EQ(unknown.error().file, (dir / "unknown.txt").string());
  EXPECT_NE(unknown.error().message.find("left_foot"), std::string::npos);

  const auto no_colon = write_and_read("no_colon.txt", "pelvis Hips\n");
  ASSERT_FALSE(no_colon.has_value());
  EXPECT_EQ(no_colon.error().line, 1);

  const auto twice = write_and_read("twice.txt", "head: Head\nhead: Head1\n");
  ASSERT_FALSE(twice.has_value());
  EXPECT_EQ(twice.error().line, 2);

  const auto missing = read_role_mapping(dir / "absent.txt");
  ASSERT_FALSE(missing.has_value());
  EXPECT_EQ(missing.error().code, core::ErrorCode::kMissingInput);
}

const std::filesystem::path kAssimpBvh = "/usr/share/assimp/models/BVH";

// The skeleton of a real BVH file read through the BVH reader.
Skeleton read_skeleton(const std::filesystem::path& file) {
  auto bvh = read_bvh(file);
  EXPECT_TRUE(bvh.has_value()) << file << ": " << (bvh ? "" : bvh.error().what());
  return bvh ? bvh->clip.skeleton : Skeleton{};
}

// Real files: every CMU conversion and Bandai Namco clip of ../shared and the
// assimp test models' CMU files.
TEST(FindRoles, RealFiles) {
  EUGENE_REQUIRE_SHARED();
  std::vector<std::filesystem::path> files;
  for (const auto* dir : {"mocap/cmu", "mocap/bandai-namco-2"}) {
    for (const auto& entry : std::filesystem::directory_iterator(eugene::testing::shared_dir() / dir)) {
      if (entry.path().extension() == ".bvh") files.push_back(entry.path());
    }
  }
  for (const char* name : {"01_01.bvh", "01_03.bvh"}) {
    const std::filesystem::path file = kAssimpBvh / name;
    if (std::filesystem::exists(file)) files.push_back(file);
  }
  std::ranges::sort(files);
  ASSERT_GE(files.size(), 10u);
  for (const auto& file : files) {
    SCOPED_TRACE(file.string());
    const Skeleton skeleton = read_skeleton(file);
    const auto roles = find_roles(skeleton);
    ASSERT_TRUE(roles.has_value()) << roles.error().what();
    const auto names = named(skeleton, *roles);
    const std::string stem = file.stem().string();
    if (stem.starts_with("dataset-2")) {
      EXPECT_EQ(names.at("pelvis"), "Hips");
      EXPECT_EQ(names.at("left_hip"), "UpperLeg_L");
      EXPECT_EQ(names.at("right_wrist"), "Hand_R");
      EXPECT_EQ(names.at("left_clavicle"), "Shoulder_L");
    } else {
      EXPECT_EQ(names.at("pelvis"), "Hips");
      EXPECT_EQ(names.at("left_hip"), "LeftUpLeg");
      EXPECT_EQ(names.at("left_clavicle"), "LeftShoulder");
      EXPECT_EQ(names.at("neck"), "Neck");
    }
  }
}

// The assimp models' Boxing_Toes rig names its clavicle Collar and its
// shoulder ball joint Shoulder, where CMU's Shoulder is the clavicle: only the
// hierarchy tells them apart. Its motion section holds one frame more than it
// declares, so only the hierarchy is read, with one rest frame.
TEST(FindRoles, BoxingRigCollarShoulderElbowWrist) {
  const std::filesystem::path file = kAssimpBvh / "Boxing_Toes.bvh";
  if (!std::filesystem::exists(file)) GTEST_SKIP() << "needs Debian's assimp-testmodels: " << file;
  auto text = core::read_file(file, 64u << 20);
  ASSERT_TRUE(text.has_value());
  std::string hierarchy = text->substr(0, text->find("MOTION"));
  int channels = 0;
  for (std::size_t at = hierarchy.find("CHANNELS"); at != std::string::npos;
       at = hierarchy.find("CHANNELS", at + 1)) {
    channels += std::stoi(hierarchy.substr(at + 8));
  }
  hierarchy += "MOTION\nFrames: 1\nFrame Time: 0.01\n";
  for (int c = 0; c < channels; ++c) hierarchy += "0 ";
  auto bvh = parse_bvh(hierarchy + "\n", file.string());
  ASSERT_TRUE(bvh.has_value()) << bvh.error().what();
  const auto names = roles_of(bvh->clip.skeleton);
  EXPECT_EQ(names.at("pelvis"), "Hips");
  EXPECT_EQ(names.at("spine"), "Ab,Chest");
  EXPECT_EQ(names.at("neck"), "Neck");
  EXPECT_EQ(names.at("left_clavicle"), "LeftCollar");
  EXPECT_EQ(names.at("left_shoulder"), "LeftShoulder");
  EXPECT_EQ(names.at("left_elbow"), "LeftElbow");
  EXPECT_EQ(names.at("left_wrist"), "LeftWrist");
  EXPECT_EQ(names.at("right_hip"), "RightHip");
  EXPECT_EQ(names.at("right_knee"), "RightKnee");
  EXPECT_EQ(names.at("right_ankle"), "RightAnkle");
  EXPECT_EQ(names.at("right_toe"), "RightToes");
}

}  // namespace
}  // namespace eugene::mocap
