#pragma once
// The bad-input corpus's cases and the check each must pass (the corpus is
// split by input kind: bad_input_mesh_test.cpp for meshes, bad_input_test.cpp
// for scenes, motion files and command lines). Every case must end with its
// documented exit status and one line naming the file (and line, where the
// input has lines) and the reason — within 60 s (`timeout`), under 2 GB,
// never a crash. Large inputs are generated here. ctest label "bad-input":
// the sanitizer build runs both.

#include <sys/resource.h>
#include <sys/wait.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <functional>
#include <regex>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "tests/support/run_eugene.h"
#include "tests/support/test_paths.h"

namespace eugene::bad_input {

namespace fs = std::filesystem;
using nlohmann::json;
using testing::quoted;

// ---- inputs ---------------------------------------------------------------

inline void write(const fs::path& path, const std::string& bytes) {
  fs::create_directories(path.parent_path());
  std::ofstream(path, std::ios::binary) << bytes;
}

inline std::string u32(std::uint32_t v) { return std::string(reinterpret_cast<const char*>(&v), 4); }
inline std::string f32(float v) { return std::string(reinterpret_cast<const char*>(&v), 4); }

inline std::string glb(const std::string& json_text, std::string bin = {}) {
  std::string j = json_text;
  while (j.size() % 4 != 0) j += ' ';
  std::string chunks = u32(static_cast<std::uint32_t>(j.size())) + u32(0x4E4F534A) + j;
  if (!bin.empty()) {
    while (bin.size() % 4 != 0) bin += '\0';
    chunks += u32(static_cast<std::uint32_t>(bin.size())) + u32(0x004E4942) + bin;
  }
  return "glTF" + u32(2) + u32(static_cast<std::uint32_t>(12 + chunks.size())) + chunks;
}

// One triangle as a glTF document, its 36 bytes of positions in buffer 0.
inline json triangle_gltf() {
  return json::parse(R"({"asset":{"version":"2.0"},"scene":0,"scenes":[{"nodes":[0]}],"nodes":[{"mesh":0}],
    "meshes":[{"primitives":[{"attributes":{"POSITION":0}}]}],
    "accessors":[{"bufferView":0,"componentType":5126,"count":3,"type":"VEC3","min":[0,0,0],"max":[1,1,0]}],
    "bufferViews":[{"buffer":0,"byteLength":36}],"buffers":[{"byteLength":36}]})");
}
inline std::string triangle_bin() {
  std::string b;
  for (float v : {0.f, 0.f, 0.f, 1.f, 0.f, 0.f, 0.f, 1.f, 0.f}) b += f32(v);
  return b;
}
inline std::string triangle_glb(const std::function<void(json&)>& edit) {
  json doc = triangle_gltf();
  edit(doc);
  return glb(doc.dump(), triangle_bin());
}

inline const char* const kColladaGeometry =
    R"(<library_geometries><geometry id="g"><mesh><source id="p"><float_array id="pa" count="9">0 0 0 1 0 0 0 1 0</float_array>)"
    R"(<technique_common><accessor source="#pa" count="3" stride="3"><param name="X" type="float"/><param name="Y" type="float"/>)"
    R"(<param name="Z" type="float"/></accessor></technique_common></source><vertices id="v"><input semantic="POSITION" source="#p"/>)"
    R"(</vertices><triangles count="1"><input semantic="VERTEX" source="#v" offset="0"/><p>0 1 2</p></triangles></mesh></geometry>)"
    R"(</library_geometries>)";

inline std::string collada(const std::string& geometry, const std::string& nodes,
                           const std::string& unit = "1", const std::string& prolog = "") {
  return R"(<?xml version="1.0"?>)" + prolog +
         R"(<COLLADA xmlns="http://www.collada.org/2005/11/COLLADASchema" version="1.4.1"><asset><unit meter=")" +
         unit + R"("/><up_axis>Z_UP</up_axis></asset>)" + geometry + nodes +
         R"(<scene><instance_visual_scene url="#s"/></scene></COLLADA>)";
}
inline std::string visual_scene(const std::string& content) {
  return R"(<library_visual_scenes><visual_scene id="s">)" + content +
         "</visual_scene></library_visual_scenes>";
}
inline const std::string kOneNode = visual_scene(R"(<node id="n"><instance_geometry url="#g"/></node>)");

inline std::string ply(const std::string& header, const std::string& body) { return "ply\n" + header + body; }
inline const char* const kPlyTriangleHeader =
    "format ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
    "element face 1\nproperty list uchar int vertex_indices\nend_header\n";

inline std::string repeat(const std::string& s, std::size_t n) {
  std::string out;
  out.reserve(s.size() * n);
  for (std::size_t i = 0; i < n; ++i) out += s;
  return out;
}

// The built-in mariachi scene, its motion library made absolute, with edits.
inline std::string mariachi(const std::string& from = {}, const std::string& to = {}) {
  std::ifstream in(testing::source_dir() / "assets" / "scenes" / "mariachi.yaml");
  std::string text((std::istreambuf_iterator<char>(in)), {});
  const std::string library = "motion_library: ../motion";
  text.replace(text.find(library), library.size(),
               "motion_library: " + (testing::source_dir() / "assets" / "motion").string());
  if (!from.empty()) {
    const auto at = text.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    if (at != std::string::npos) text.replace(at, from.size(), to);
  }
  return text;
}
inline const std::string kLastBody =
    "  - {name: coffee_table, box: {size: [0.6, 1.0, 0.42]}, pose: {position: [-1.6, -1.0, 0.21]}}\n";
inline std::string with_body(const std::string& body) {
  return mariachi(kLastBody, kLastBody + "  - " + body + "\n");
}
inline std::string with_mesh(const std::string& file) {
  return with_body("{name: crafted, mesh: {file: '" + file + "'}, pose: {position: [0, -1.5, 0.05]}}");
}

inline const char* const kBvhHead =
    "HIERARCHY\nROOT Hips\n{\n  OFFSET 0 0 0\n  CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation "
    "Yrotation\n  End Site\n  {\n    OFFSET 0 10 0\n  }\n}\nMOTION\nFrames: 1\n";

// ---- the corpus -------------------------------------------------------------

struct Case {
  std::string name;
  // Writes the inputs into the folder and returns the command's arguments.
  std::function<std::string(const fs::path& dir)> setup;
  int status;
  std::string message;    // part of the one line on stderr
  std::string located;    // the file (relative to the folder) the line must start with, "" for none
  bool with_line = true;  // "file:LINE: ..." rather than "file: ..."
  std::string also{};     // another part of the line, e.g. the mesh file named inside a scene's error
};

inline std::ostream& operator<<(std::ostream& out, const Case& c) { return out << c.name; }

// A scene that references a mesh written beside it: `plan` loads it.
inline Case mesh_case(const std::string& name, const std::string& file, const std::string& bytes,
                      const std::string& message) {
  return {name,
          [=](const fs::path& dir) {
            write(dir / file, bytes);
            write(dir / "scene.yaml", with_mesh(file));
            return "plan " + quoted(dir / "scene.yaml") + " -o " + quoted(dir / "plan.json") + " --quiet";
          },
          65,
          message,
          "scene.yaml",
          true,
          "/" + file + "': "};
}

inline Case scene_case(const std::string& name, const std::function<std::string()>& text,
                       const std::string& message, int status = 65) {
  return {name,
          [=](const fs::path& dir) {
            write(dir / "scene.yaml", text());
            return "plan " + quoted(dir / "scene.yaml") + " -o " + quoted(dir / "plan.json") + " --quiet";
          },
          status, message, "scene.yaml"};
}

inline Case command_case(const std::string& name, const std::string& args, int status,
                         const std::string& message) {
  return {name, [=](const fs::path&) { return args; }, status, message, "", false};
}

inline Case bvh_case(const std::string& name, const std::string& motion, const std::string& message) {
  return {name,
          [=](const fs::path& dir) {
            write(dir / "clip.bvh", kBvhHead + motion);
            return "mocap inspect " + quoted(dir / "clip.bvh");
          },
          65, message, "clip.bvh"};
}

// Runs the case through the `eugene` binary and checks how it ends.
inline void expect_refused(const Case& c) {
  const fs::path dir = testing::temp_dir("bad_" + c.name);
  const std::string args = c.setup(dir);
  // `timeout` turns a hang into status 124, which no case expects.
  const auto run = testing::eugene(args, "bad_" + c.name, "timeout 60 ");
  EXPECT_EQ(run.status, c.status) << run.err;
  EXPECT_EQ(std::count(run.err.begin(), run.err.end(), '\n'), 1) << run.err;
  EXPECT_NE(run.err.find(c.message), std::string::npos) << run.err;
  EXPECT_NE(run.err.find(c.also), std::string::npos) << run.err;
  if (!c.located.empty()) {
    const std::string prefix = (dir / c.located).string() + (c.with_line ? ":" : ": ");
    EXPECT_EQ(run.err.rfind(prefix, 0), 0u) << run.err;
    if (c.with_line) {
      EXPECT_TRUE(std::regex_search(run.err, std::regex("^[^:]+:[0-9]+: "))) << "no line number: " << run.err;
    }
  }
  EXPECT_EQ(run.err.find("internal error"), std::string::npos) << run.err;
  // No partial output is left.
  EXPECT_FALSE(fs::exists(dir / "plan.json"));
  rusage usage{};
  ::getrusage(RUSAGE_CHILDREN, &usage);
  EXPECT_LT(usage.ru_maxrss, 2L << 20) << "KB, the largest child so far";  // 2 GB
}

}  // namespace eugene::bad_input
