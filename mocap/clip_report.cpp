#include "mocap/clip_report.h"

#include <algorithm>
#include <cctype>
#include <system_error>

namespace eugene::mocap {

namespace fs = std::filesystem;

core::Result<ClipReport> inspect_clip(const fs::path& path, const ClipReportOptions& options) {
  auto read = read_bvh(path, options.bvh);
  if (!read) return std::unexpected(read.error());
  ClipReport report;
  report.file = path.string();
  report.clip = std::move(read->clip);
  report.conversion = std::move(read->conversion);
  auto roles = find_available_roles(report.clip.skeleton, options.roles);
  if (!roles) {
    core::Error error = roles.error();
    if (error.file.empty()) error.file = report.file;
    return std::unexpected(std::move(error));
  }
  report.roles = roles->roles;
  report.role_names = role_assignments(report.roles, report.clip.skeleton);
  if (!roles->missing.empty()) {
    std::string list;
    for (const std::string& role : roles->missing) list += (list.empty() ? "" : ", ") + role;
    report.no_gait =
        "gait analysis needs the roles " + list + " (not a whole person, or name them with --roles)";
    return report;
  }
  if (auto checked = find_roles(report.clip.skeleton, options.roles); !checked) {
    report.no_gait = "gait analysis needs distinct roles: " + checked.error().message;
    return report;
  }
  auto gait = analyse_gait(report.clip, report.roles, options.gait);
  if (!gait) {
    report.no_gait = "gait analysis failed: " + gait.error().message;
    return report;
  }
  report.gait = std::move(*gait);
  for (std::size_t f = 1; f < report.gait.root_xy.size(); ++f) {
    report.root_path_length += (report.gait.root_xy[f] - report.gait.root_xy[f - 1]).norm();
  }
  return report;
}

std::vector<RoleAssignment> role_assignments(const JointRoles& roles, const Skeleton& skeleton) {
  std::vector<RoleAssignment> result;
  auto add = [&](std::string role, int joint) {
    if (joint >= 0 && joint < skeleton.size())
      result.push_back({std::move(role), skeleton.joints[joint].name});
  };
  add("pelvis", roles.pelvis);
  if (!roles.spine.empty()) {
    std::string names;
    for (int joint : roles.spine) {
      if (joint < 0 || joint >= skeleton.size()) continue;
      names += (names.empty() ? "" : ",") + skeleton.joints[joint].name;
    }
    result.push_back({"spine", names});
  }
  add("neck", roles.neck);
  add("head", roles.head);
  for (const auto& [side, leg] : {std::pair{"left", &roles.left_leg}, std::pair{"right", &roles.right_leg}}) {
    add(std::string(side) + "_hip", leg->hip);
    add(std::string(side) + "_knee", leg->knee);
    add(std::string(side) + "_ankle", leg->ankle);
    add(std::string(side) + "_toe", leg->toe);
  }
  for (const auto& [side, arm] : {std::pair{"left", &roles.left_arm}, std::pair{"right", &roles.right_arm}}) {
    add(std::string(side) + "_clavicle", arm->clavicle);
    add(std::string(side) + "_shoulder", arm->shoulder);
    add(std::string(side) + "_elbow", arm->elbow);
    add(std::string(side) + "_wrist", arm->wrist);
  }
  return result;
}

core::Result<std::vector<fs::path>> list_bvh_files(const fs::path& dir) {
  std::error_code ec;
  fs::directory_iterator it(dir, ec);
  if (ec)
    return core::fail(core::ErrorCode::kMissingInput, "cannot list folder: " + ec.message(), dir.string());
  std::vector<fs::path> files;
  for (; it != fs::directory_iterator(); it.increment(ec)) {
    if (ec)
      return core::fail(core::ErrorCode::kMissingInput, "cannot list folder: " + ec.message(), dir.string());
    std::string extension = it->path().extension().string();
    std::ranges::transform(extension, extension.begin(),
                           [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    if (extension == ".bvh" && it->is_regular_file(ec)) files.push_back(it->path());
  }
  std::ranges::sort(files, [](const fs::path& a, const fs::path& b) { return a.filename() < b.filename(); });
  return files;
}

}  // namespace eugene::mocap
