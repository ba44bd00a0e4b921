#pragma once
// The analysis of one motion file, as `eugene mocap inspect` prints it and the
// motion library reuses it: the clip read and converted (metres, Z up, with
// the unit and axis decisions), its joint roles, and its gait.

#include <filesystem>
#include <string>
#include <vector>

#include "core/error.h"
#include "mocap/bvh.h"
#include "mocap/gait.h"
#include "mocap/roles.h"
#include "mocap/skeleton.h"

namespace eugene::mocap {

struct ClipReportOptions {
  BvhReadOptions bvh;  // fixed unit or up axis, limits
  RoleMapping roles;   // explicit role -> joint names, winning over the naming schemes
  GaitSettings gait;
};

struct RoleAssignment {
  std::string role;   // a RoleMapping key: "pelvis", "left_ankle", ...
  std::string joint;  // joint name; several comma-separated for "spine"
};

struct ClipReport {
  std::string file;  // the path as given
  Clip clip;         // metres, Z up
  FrameConversion conversion;
  JointRoles roles;
  std::vector<RoleAssignment> role_names;  // the roles found, in RoleMapping key order
  GaitAnalysis gait;
  double root_path_length = 0.0;  // [m] pelvis path on the floor over the whole clip
  // Why there is no gait analysis (roles it needs are missing, or it failed);
  // empty when `gait` holds one. The skeleton and units are reported anyway.
  std::string no_gait;
};

// Reads, converts and analyses one BVH file. Errors are those of the reader
// (kMissingInput, kBadInput with file and line) and of a role mapping naming
// joints the skeleton lacks; a skeleton that is not a whole person gets the
// roles that exist and `no_gait` saying which are missing.
core::Result<ClipReport> inspect_clip(const std::filesystem::path& path,
                                      const ClipReportOptions& options = {});

// The assigned roles by name, in RoleMapping key order; absent optional roles are left out.
std::vector<RoleAssignment> role_assignments(const JointRoles& roles, const Skeleton& skeleton);

// Every regular file in `dir` whose extension is .bvh (any case), sorted by
// file name; kMissingInput when the folder cannot be listed.
core::Result<std::vector<std::filesystem::path>> list_bvh_files(const std::filesystem::path& dir);

}  // namespace eugene::mocap
