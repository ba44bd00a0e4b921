#pragma once
// What the FBX and client tests share: the mannequin walking clip written as
// a GLB, Eugene's own joint positions for it, and runs of the third-party
// clients (headless Blender, three.js in node) whose JSON they compare.

#include <array>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <nlohmann/json.hpp>

#include "exporters/body_mesh.h"
#include "exporters/gltf_export.h"
#include "mocap/bvh.h"
#include "mocap/roles.h"
#include "mocap/skeleton.h"
#include "tests/support/test_paths.h"

namespace eugene::exporters::client_testing {

namespace fs = std::filesystem;

inline constexpr char kActor[] = "walker";
// Frames of the walk kept: 2 s at 30 fps, a full stride, short enough that
// Blender converts it in about a second.
inline constexpr int kFrames = 61;
inline constexpr char kSetupHint[] = "run scripts/setup.sh (installs Blender, node and tools/validate)";

struct Walker {
  mocap::Clip clip;
  mocap::JointRoles roles;
  BodyMesh mesh;
  fs::path glb;

  int middle() const { return clip.frame_count() / 2; }
  int last() const { return clip.frame_count() - 1; }
  std::string node(int joint) const { return std::string(kActor) + ":" + clip.skeleton.joints[joint].name; }
  // Eugene's forward kinematics [m, Eugene world] of every joint at `frame`.
  std::vector<core::Vec3> joint_positions(int frame) const {
    std::vector<core::Vec3> out;
    for (const core::Transform& t : mocap::forward_kinematics(clip.skeleton, clip.frames[frame]))
      out.push_back(t.translation());
    return out;
  }
};

// The mannequin's walk with its fitted body, written to `dir`/walker.glb.
inline Walker write_walker(const fs::path& dir) {
  Walker w;
  auto read = mocap::read_bvh(testing::source_dir() / "assets" / "motion" / "walk_v100_straight.bvh");
  EXPECT_TRUE(read.has_value()) << (read ? "" : read.error().what());
  if (!read) return w;
  w.clip = std::move(read->clip);
  w.clip.frames.resize(std::min(w.clip.frame_count(), kFrames));
  auto roles = mocap::find_roles(w.clip.skeleton);
  EXPECT_TRUE(roles.has_value());
  if (!roles) return w;
  w.roles = *roles;
  auto mesh = fit_body_mesh(w.clip.skeleton, w.roles, choose_bind_pose(w.clip, w.roles));
  EXPECT_TRUE(mesh.has_value()) << (mesh ? "" : mesh.error().what());
  if (!mesh) return w;
  w.mesh = std::move(*mesh);
  ExportScene scene;
  scene.name = "walk";
  scene.fps = w.clip.fps;
  scene.generator = "eugene test";
  scene.actors.push_back({kActor, &w.clip.skeleton, &w.clip, w.mesh});
  const auto written = write_gltf(scene, dir / "walker.glb", GltfFormat::kGlb);
  EXPECT_TRUE(written.has_value()) << (written ? "" : written.error().what());
  if (written) w.glb = dir / "walker.glb";
  return w;
}

struct Command {
  int status = -1;  // exit status; 127 when the shell did not find the program
  std::string output;
};

// `command` through the shell, stdout and stderr captured together.
inline Command run(const std::string& command) {
  Command c;
  std::unique_ptr<FILE, int (*)(FILE*)> pipe(::popen((command + " 2>&1").c_str(), "r"), ::pclose);
  if (!pipe) return c;
  std::array<char, 4096> buffer{};
  while (std::fgets(buffer.data(), buffer.size(), pipe.get()) != nullptr) c.output += buffer.data();
  const int status = ::pclose(pipe.release());
  c.status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return c;
}

inline std::string quoted(const fs::path& p) { return "'" + p.string() + "'"; }

// The JSON that `marker` starts in the output, or null when there is none.
inline nlohmann::json json_after(const std::string& output, const std::string& marker) {
  const std::size_t at = output.find(marker);
  if (at == std::string::npos) return nullptr;
  const std::size_t end = output.find('\n', at);
  return nlohmann::json::parse(output.substr(at + marker.size(), end - at - marker.size()), nullptr, false);
}

// tools/blender/inspect_animation.py on `file`: bones, frame range and the
// posed bone heads [m, Blender world = Eugene world] at the first, middle
// and last frame of the walker. Null (with a failure) when Blender is absent
// or fails: the setup installs it, so that is an error, not a skip.
inline nlohmann::json blender_inspect(const fs::path& file, const Walker& w) {
  const fs::path script = testing::source_dir() / "tools" / "blender" / "inspect_animation.py";
  if (run("command -v blender").status != 0) {
    ADD_FAILURE() << "blender is not on PATH: " << kSetupHint;
    return nullptr;
  }
  const Command c = run("blender -b --factory-startup --python-exit-code 1 --python " + quoted(script) +
                        " -- " + quoted(file) + " " + std::to_string(w.clip.fps) + " 0 " +
                        std::to_string(w.middle()) + " " + std::to_string(w.last()));
  nlohmann::json report = json_after(c.output, "inspect_animation: ");
  if (c.status != 0 || !report.is_object()) {
    ADD_FAILURE() << "Blender could not inspect " << file << " (exit status " << c.status << "):\n"
                  << c.output;
    return nullptr;
  }
  return report;
}

inline core::Vec3 vec3(const nlohmann::json& xyz) {
  return {xyz.at(0).get<double>(), xyz.at(1).get<double>(), xyz.at(2).get<double>()};
}

// The largest distance [m] between Blender's bone heads in `report` and
// Eugene's joints, over every joint and the three inspected frames; every
// joint must be a bone named "<actor>:<joint>".
inline double blender_head_error(const nlohmann::json& report, const Walker& w) {
  const std::array<int, 3> frames{0, w.middle(), w.last()};
  double worst = 0.0;
  for (std::size_t f = 0; f < frames.size(); ++f) {
    const std::vector<core::Vec3> expected = w.joint_positions(frames[f]);
    for (int j = 0; j < w.clip.skeleton.size(); ++j) {
      const auto heads = report["heads"].find(w.node(j));
      if (heads == report["heads"].end()) {
        ADD_FAILURE() << "Blender has no bone " << w.node(j);
        return 1e9;
      }
      worst = std::max(worst, (vec3(heads->at(f)) - expected[j]).norm());
    }
  }
  return worst;
}

}  // namespace eugene::exporters::client_testing
