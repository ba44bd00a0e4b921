// The bad-input corpus: crafted meshes (COLLADA, glTF/GLB, OBJ, STL, PLY),
// scenes, motion files and command lines, each run through the `eugene`
// binary as a user would. Every one must end with its documented exit status
// and one line naming the file (and line, where the input has lines) and the
// reason — within 60 s (`timeout`), under 2 GB, never a crash. Large inputs
// are generated here. ctest label "bad-input": the sanitizer build runs it.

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

namespace eugene {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using testing::quoted;

// ---- inputs ---------------------------------------------------------------

void write(const fs::path& path, const std::string& bytes) {
  fs::create_directories(path.parent_path());
  std::ofstream(path, std::ios::binary) << bytes;
}

std::string u32(std::uint32_t v) { return std::string(reinterpret_cast<const char*>(&v), 4); }
std::string f32(float v) { return std::string(reinterpret_cast<const char*>(&v), 4); }

std::string glb(const std::string& json_text, std::string bin = {}) {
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
json triangle_gltf() {
  return json::parse(R"({"asset":{"version":"2.0"},"scene":0,"scenes":[{"nodes":[0]}],"nodes":[{"mesh":0}],
    "meshes":[{"primitives":[{"attributes":{"POSITION":0}}]}],
    "accessors":[{"bufferView":0,"componentType":5126,"count":3,"type":"VEC3","min":[0,0,0],"max":[1,1,0]}],
    "bufferViews":[{"buffer":0,"byteLength":36}],"buffers":[{"byteLength":36}]})");
}
std::string triangle_bin() {
  std::string b;
  for (float v : {0.f, 0.f, 0.f, 1.f, 0.f, 0.f, 0.f, 1.f, 0.f}) b += f32(v);
  return b;
}
std::string triangle_glb(const std::function<void(json&)>& edit) {
  json doc = triangle_gltf();
  edit(doc);
  return glb(doc.dump(), triangle_bin());
}

const char* const kColladaGeometry =
    R"(<library_geometries><geometry id="g"><mesh><source id="p"><float_array id="pa" count="9">0 0 0 1 0 0 0 1 0</float_array>)"
    R"(<technique_common><accessor source="#pa" count="3" stride="3"><param name="X" type="float"/><param name="Y" type="float"/>)"
    R"(<param name="Z" type="float"/></accessor></technique_common></source><vertices id="v"><input semantic="POSITION" source="#p"/>)"
    R"(</vertices><triangles count="1"><input semantic="VERTEX" source="#v" offset="0"/><p>0 1 2</p></triangles></mesh></geometry>)"
    R"(</library_geometries>)";

std::string collada(const std::string& geometry, const std::string& nodes, const std::string& unit = "1",
                    const std::string& prolog = "") {
  return R"(<?xml version="1.0"?>)" + prolog +
         R"(<COLLADA xmlns="http://www.collada.org/2005/11/COLLADASchema" version="1.4.1"><asset><unit meter=")" +
         unit + R"("/><up_axis>Z_UP</up_axis></asset>)" + geometry + nodes +
         R"(<scene><instance_visual_scene url="#s"/></scene></COLLADA>)";
}
std::string visual_scene(const std::string& content) {
  return R"(<library_visual_scenes><visual_scene id="s">)" + content +
         "</visual_scene></library_visual_scenes>";
}
const std::string kOneNode = visual_scene(R"(<node id="n"><instance_geometry url="#g"/></node>)");

std::string ply(const std::string& header, const std::string& body) { return "ply\n" + header + body; }
const char* const kPlyTriangleHeader =
    "format ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
    "element face 1\nproperty list uchar int vertex_indices\nend_header\n";

std::string repeat(const std::string& s, std::size_t n) {
  std::string out;
  out.reserve(s.size() * n);
  for (std::size_t i = 0; i < n; ++i) out += s;
  return out;
}

// The built-in mariachi scene, its motion library made absolute, with edits.
std::string mariachi(const std::string& from = {}, const std::string& to = {}) {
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
const std::string kLastBody =
    "  - {name: coffee_table, box: {size: [0.6, 1.0, 0.42]}, pose: {position: [-1.6, -1.0, 0.21]}}\n";
std::string with_body(const std::string& body) {
  return mariachi(kLastBody, kLastBody + "  - " + body + "\n");
}
std::string with_mesh(const std::string& file) {
  return with_body("{name: crafted, mesh: {file: '" + file + "'}, pose: {position: [0, -1.5, 0.05]}}");
}

const char* const kBvhHead =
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

std::ostream& operator<<(std::ostream& out, const Case& c) { return out << c.name; }

// A scene that references a mesh written beside it: `plan` loads it.
Case mesh_case(const std::string& name, const std::string& file, const std::string& bytes,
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

Case scene_case(const std::string& name, const std::function<std::string()>& text, const std::string& message,
                int status = 65) {
  return {name,
          [=](const fs::path& dir) {
            write(dir / "scene.yaml", text());
            return "plan " + quoted(dir / "scene.yaml") + " -o " + quoted(dir / "plan.json") + " --quiet";
          },
          status, message, "scene.yaml"};
}

Case command_case(const std::string& name, const std::string& args, int status, const std::string& message) {
  return {name, [=](const fs::path&) { return args; }, status, message, "", false};
}

Case bvh_case(const std::string& name, const std::string& motion, const std::string& message) {
  return {name,
          [=](const fs::path& dir) {
            write(dir / "clip.bvh", kBvhHead + motion);
            return "mocap inspect " + quoted(dir / "clip.bvh");
          },
          65, message, "clip.bvh"};
}

std::vector<Case> corpus() {
  std::vector<Case> c;
  const std::string one_node = kOneNode;
  // COLLADA
  c.push_back(
      mesh_case("dae_negative_count", "m.dae",
                collada(std::string(kColladaGeometry)
                            .replace(std::string(kColladaGeometry).find("count=\"9\""), 9, "count=\"-9\""),
                        one_node),
                "<float_array count=\"-9\"> is not a count"));
  c.push_back(mesh_case(
      "dae_count_beyond_file", "m.dae",
      collada(std::string(kColladaGeometry)
                  .replace(std::string(kColladaGeometry).find("count=\"9\""), 9, "count=\"99999999\""),
              one_node),
      "is not a count this file can hold"));
  c.push_back(
      mesh_case("dae_negative_stride", "m.dae",
                collada(std::string(kColladaGeometry)
                            .replace(std::string(kColladaGeometry).find("stride=\"3\""), 10, "stride=\"-3\""),
                        one_node),
                "stride=\"-3\""));
  c.push_back(mesh_case(
      "dae_node_instancing_itself", "m.dae",
      collada(
          kColladaGeometry,
          R"(<library_nodes><node id="a"><instance_node url="#a"/><instance_geometry url="#g"/></node></library_nodes>)" +
              visual_scene(R"(<node id="n"><instance_node url="#a"/></node>)")),
      "its nodes instance themselves"));
  c.push_back(mesh_case(
      "dae_instance_cycle", "m.dae",
      collada(
          kColladaGeometry,
          R"(<library_nodes><node id="a"><instance_node url="#b"/></node><node id="b"><instance_node url="#a"/></node></library_nodes>)" +
              visual_scene(R"(<node id="n"><instance_node url="#a"/></node>)")),
      "its nodes instance themselves (a cycle through node 'a')"));
  c.push_back(mesh_case(
      "dae_instancing_its_ancestor", "m.dae",
      collada(kColladaGeometry,
              visual_scene(R"(<node id="top"><node id="child"><instance_node url="#top"/></node></node>)")),
      "its nodes instance themselves"));
  c.push_back(mesh_case(
      "dae_100k_nested_nodes", "m.dae",
      collada(kColladaGeometry, visual_scene(repeat("<node>", 100'000) + R"(<instance_geometry url="#g"/>)" +
                                             repeat("</node>", 100'000))),
      "its XML nests deeper than 512 elements"));
  {
    // Ten nodes each instancing the next level ten times: 10^7 instances from 2 KB.
    std::string library = "<library_nodes><node id=\"l0\"><instance_geometry url=\"#g\"/></node>";
    for (int level = 1; level <= 7; ++level)
      library += "<node id=\"l" + std::to_string(level) + "\">" +
                 repeat("<instance_node url=\"#l" + std::to_string(level - 1) + "\"/>", 10) + "</node>";
    library += "</library_nodes>";
    c.push_back(mesh_case(
        "dae_exponential_instancing", "m.dae",
        collada(kColladaGeometry, library + visual_scene(R"(<node><instance_node url="#l7"/></node>)")),
        "its node instances expand to more than 100000 nodes"));
  }
  c.push_back(mesh_case("dae_unit_zero", "m.dae", collada(kColladaGeometry, one_node, "0"),
                        "<unit meter=\"0\"> is not a positive length"));
  c.push_back(mesh_case("dae_unit_negative", "m.dae", collada(kColladaGeometry, one_node, "-2"),
                        "<unit meter=\"-2\"> is not a positive length"));
  c.push_back(mesh_case("dae_unit_huge", "m.dae", collada(kColladaGeometry, one_node, "1e300"),
                        "<unit meter=\"1e300\"> is not a positive length"));
  c.push_back(
      mesh_case("dae_entity_bomb", "m.dae",
                collada(kColladaGeometry, one_node, "1",
                        R"(<!DOCTYPE lol [<!ENTITY a "aaaaaaaaaa"><!ENTITY b "&a;&a;&a;&a;&a;&a;&a;&a;">]>)"),
                "XML declarations (DTD, entities) are not allowed"));
  c.push_back(mesh_case("dae_unclosed_tag", "m.dae",
                        "<?xml version=\"1.0\"?><COLLADA version=\"1.4.1\" attr=\"",
                        "an XML tag is not closed"));
  c.push_back(mesh_case("dae_stray_closing_tag", "m.dae", "</node>" + collada(kColladaGeometry, one_node),
                        "an XML closing tag without its opening tag"));
  c.push_back(mesh_case("dae_no_geometry", "m.dae", collada("", visual_scene("<node id=\"n\"/>")),
                        "cannot import mesh: the file holds no complete scene"));
  // glTF and GLB
  c.push_back(mesh_case(
      "glb_json_nested_200k", "m.glb",
      glb("{\"asset\":{\"version\":\"2.0\"},\"extras\":" + repeat("[", 200'000) + repeat("]", 200'000) + "}"),
      "its JSON nests deeper than 64 levels"));
  c.push_back(mesh_case("gltf_json_nested_200k", "m.gltf",
                        "{\"asset\":{\"version\":\"2.0\"},\"extras\":" + repeat("{\"a\":", 200'000) + "1" +
                            repeat("}", 200'000) + "}",
                        "its JSON nests deeper than 64 levels"));
  {
    json chain = triangle_gltf();
    chain["nodes"] = json::array();
    for (int i = 0; i < 100'000; ++i) chain["nodes"].push_back({{"children", {i + 1}}});
    chain["nodes"].push_back({{"mesh", 0}});
    c.push_back(mesh_case("glb_node_chain_100k", "m.glb", glb(chain.dump(), triangle_bin()),
                          "100001 nodes, over the limit of 100000"));
    chain["nodes"].erase(chain["nodes"].begin() + 1000, chain["nodes"].end() - 1);
    chain["nodes"][999]["children"] = {1000};
    c.push_back(mesh_case("glb_node_chain_1000", "m.glb", glb(chain.dump(), triangle_bin()),
                          "its node hierarchy is deeper than 256 levels"));
  }
  c.push_back(mesh_case("glb_node_cycle", "m.glb", triangle_glb([](json& d) {
                          d["nodes"] = json::parse(R"([{"children":[1]},{"children":[0],"mesh":0}])");
                        }),
                        "deeper than 256 levels or has a cycle"));
  c.push_back(mesh_case("glb_node_own_child", "m.glb", triangle_glb([](json& d) {
                          d["nodes"] = json::parse(R"([{"children":[0],"mesh":0}])");
                        }),
                        "has two parents or is its own child"));
  c.push_back(mesh_case("glb_node_two_parents", "m.glb", triangle_glb([](json& d) {
                          d["nodes"] = json::parse(R"([{"children":[2]},{"children":[2]},{"mesh":0}])");
                        }),
                        "node 2 has two parents"));
  c.push_back(mesh_case("glb_child_out_of_range", "m.glb",
                        triangle_glb([](json& d) { d["nodes"][0]["children"] = {7}; }),
                        "is not a node index"));
  c.push_back(
      mesh_case("glb_4gb_json_chunk", "m.glb",
                "glTF" + u32(2) + u32(100) + u32(0xF0000000u) + u32(0x4E4F534A) + "{}" + std::string(78, ' '),
                "a GLB chunk declares 4026531840 bytes, only 80 follow"));
  c.push_back(mesh_case("glb_length_mismatch", "m.glb", "glTF" + u32(2) + u32(9999) + std::string(40, ' '),
                        "the GLB header says 9999 bytes, the file has 52"));
  c.push_back(
      mesh_case("glb_version_1", "m.glb", "glTF" + u32(1) + u32(32) + std::string(20, ' '), "GLB version 1"));
  c.push_back(mesh_case("glb_truncated_header", "m.glb", "glTF" + u32(2), "shorter than a GLB header"));
  c.push_back(mesh_case("glb_accessor_beyond_view", "m.glb",
                        triangle_glb([](json& d) { d["accessors"][0]["count"] = 300'000'000; }),
                        "more than its bufferView holds"));
  c.push_back(mesh_case("glb_view_beyond_buffer", "m.glb",
                        triangle_glb([](json& d) { d["bufferViews"][0]["byteOffset"] = 64; }),
                        "runs past the end of its buffer"));
  c.push_back(mesh_case("glb_buffer_beyond_bin", "m.glb", triangle_glb([](json& d) {
                          d["buffers"][0]["byteLength"] = 4'000'000'000LL;
                          d["bufferViews"][0]["byteLength"] = 4'000'000'000LL;
                        }),
                        "byteLength 4000000000 is more than its 36 bytes of data"));
  c.push_back(mesh_case("glb_negative_count", "m.glb",
                        triangle_glb([](json& d) { d["accessors"][0]["count"] = -3; }),
                        "count -3 is not a non-negative integer"));
  c.push_back(mesh_case(
      "glb_sparse_accessor", "m.glb", triangle_glb([](json& d) {
        d["accessors"][0]["sparse"] = json::parse(
            R"({"count":1,"indices":{"bufferView":0,"componentType":5125},"values":{"bufferView":0}})");
      }),
      "is sparse"));
  c.push_back(mesh_case("glb_attribute_out_of_range", "m.glb", triangle_glb([](json& d) {
                          d["meshes"][0]["primitives"][0]["attributes"]["POSITION"] = 9;
                        }),
                        "attributes.POSITION is not an accessor index"));
  c.push_back(mesh_case("glb_mesh_out_of_range", "m.glb",
                        triangle_glb([](json& d) { d["nodes"][0]["mesh"] = 4; }),
                        "mesh 4 is not an index into 1"));
  c.push_back(mesh_case("glb_skin_joint_out_of_range", "m.glb",
                        triangle_glb([](json& d) { d["skins"] = json::parse(R"([{"joints":[0, 55]}])"); }),
                        "joints: 55 is not a node index"));
  c.push_back(mesh_case(
      "glb_animation_target_out_of_range", "m.glb", triangle_glb([](json& d) {
        d["animations"] = json::parse(
            R"([{"samplers":[{"input":0,"output":0}],"channels":[{"sampler":0,"target":{"node":12,"path":"translation"}}]}])");
      }),
      "node 12 is not an index into 1"));
  c.push_back(mesh_case("glb_json_syntax", "m.glb", glb("{\"asset\": {\"version\": \"2.0\"},"),
                        "its JSON does not parse"));
  c.push_back(mesh_case("glb_json_not_object", "m.glb", glb("[1, 2, 3]"), "the glTF JSON is not an object"));
  c.push_back({"gltf_buffer_uri_escapes",
               [](const fs::path& dir) {
                 json doc = triangle_gltf();
                 doc["buffers"][0]["uri"] = "../../../../etc/passwd";
                 write(dir / "m.gltf", doc.dump());
                 write(dir / "scene.yaml", with_mesh("m.gltf"));
                 return "plan " + quoted(dir / "scene.yaml") + " -o " + quoted(dir / "plan.json") +
                        " --quiet";
               },
               65, "buffers[0].uri '../../../../etc/passwd' leaves the file's folder", "scene.yaml"});
  c.push_back(mesh_case(
      "gltf_buffer_uri_absolute", "m.gltf",
      [] {
        json doc = triangle_gltf();
        doc["buffers"][0]["uri"] = "/etc/passwd";
        return doc.dump();
      }(),
      "uri '/etc/passwd' leaves the file's folder"));
  c.push_back(mesh_case(
      "gltf_buffer_uri_percent_escapes", "m.gltf",
      [] {
        json doc = triangle_gltf();
        doc["buffers"][0]["uri"] = "%2e%2e/%2e%2e/etc/passwd";
        return doc.dump();
      }(),
      "leaves the file's folder"));
  c.push_back(mesh_case(
      "gltf_image_uri_escapes", "m.gltf",
      [] {
        json doc = triangle_gltf();
        doc["buffers"][0]["uri"] =
            "data:application/octet-stream;base64,AAAAAAAAAAAAAAAAAACAPwAAAAAAAAAAAAAAAAAAgD8AAAAA";
        doc["images"] = json::parse(R"([{"uri":"../secret.png"}])");
        return doc.dump();
      }(),
      "images[0].uri '../secret.png' leaves the file's folder"));
  {
    // 200 nodes instancing one 20,000-triangle mesh: 4 million triangles from 370 KB.
    std::string positions, indices;
    for (int i = 0; i < 10'000; ++i)
      positions += f32(static_cast<float>(i % 100)) + f32(static_cast<float>(i / 100)) +
                   f32(static_cast<float>(i % 5));
    for (int i = 0; i < 20'000; ++i)
      indices += u32(static_cast<std::uint32_t>(i % 10'000)) +
                 u32(static_cast<std::uint32_t>((i + 1) % 10'000)) +
                 u32(static_cast<std::uint32_t>((i + 2) % 10'000));
    json doc = json::parse(R"({"asset":{"version":"2.0"},"scene":0,"scenes":[{"nodes":[]}],"nodes":[],
      "meshes":[{"primitives":[{"attributes":{"POSITION":0},"indices":1}]}],
      "accessors":[{"bufferView":0,"componentType":5126,"count":10000,"type":"VEC3","min":[0,0,0],"max":[99,99,4]},
                   {"bufferView":1,"componentType":5125,"count":60000,"type":"SCALAR"}],
      "bufferViews":[{"buffer":0,"byteLength":120000},{"buffer":0,"byteOffset":120000,"byteLength":240000}],
      "buffers":[{"byteLength":360000}]})");
    for (int i = 0; i < 200; ++i) {
      doc["nodes"].push_back({{"mesh", 0}, {"translation", {0.01 * i, 0, 0}}});
      doc["scenes"][0]["nodes"].push_back(i);
    }
    c.push_back(mesh_case("glb_instancing_4m_triangles", "m.glb", glb(doc.dump(), positions + indices),
                          "its node instances expand to 4000000 triangles, over the limit of 2000000"));
  }
  // OBJ
  c.push_back(mesh_case("obj_index_out_of_range", "m.obj", "v 0 0 0\nv 1 0 0\nf 1 2 3000000\n",
                        "cannot import mesh: OBJ: vertex index out of range"));
  c.push_back(
      mesh_case("obj_no_triangles", "m.obj", "v 0 0 0\nv 1 0 0\nl 1 2\n", "the file holds no triangles"));
  c.push_back(mesh_case("obj_far_vertex", "m.obj", "v 0 0 0\nv 1e300 0 0\nv 0 1 0\nf 1 2 3\n",
                        "cannot import mesh: mesh 'defaultobject' vertex 1 is not finite"));
  c.push_back(mesh_case("obj_empty", "m.obj", "", "the file is empty"));
  // STL
  c.push_back(mesh_case("stl_count_mismatch", "m.stl",
                        std::string(80, '\0') + u32(1'000'000) + std::string(50, '\0'),
                        "binary STL declares 1000000 triangles (50000084 bytes), the file has 134"));
  c.push_back(mesh_case("stl_too_short", "m.stl", "abc", "neither ASCII STL nor a binary STL header"));
  c.push_back(mesh_case(
      "stl_ascii_garbage", "m.stl",
      "solid x\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0\nendloop\nendfacet\nendsolid\n",
      "cannot import mesh: Cannot parse string"));
  // PLY
  c.push_back(mesh_case("ply_no_end_header", "m.ply",
                        ply("format ascii 1.0\nelement vertex 3\n", repeat("0 0 0\n", 20'000)),
                        "no end_header in the first 65536 bytes"));
  c.push_back(mesh_case(
      "ply_2e9_vertices", "m.ply",
      ply("format binary_little_endian 1.0\nelement vertex 2000000000\nproperty float x\nproperty float y\n"
          "property float z\nend_header\n",
          std::string(150, '\0')),
      "declares elements needing at least 24000000000 bytes, only 150 follow"));
  c.push_back(mesh_case("ply_negative_count", "m.ply",
                        ply("format ascii 1.0\nelement vertex -3\nend_header\n", ""),
                        "count '-3' is not a non-negative integer"));
  c.push_back(mesh_case("ply_unknown_format", "m.ply",
                        ply("format binary_middle_endian 1.0\nend_header\n", ""),
                        "PLY format 'binary_middle_endian' is unknown"));
  c.push_back(
      mesh_case("ply_unknown_type", "m.ply",
                ply("format ascii 1.0\nelement vertex 3\nproperty float128 x\nend_header\n", "0\n0\n0\n"),
                "a PLY property line is not understood"));
  c.push_back(
      mesh_case("ply_ascii_short", "m.ply",
                ply("format ascii 1.0\nelement vertex 1000000\nproperty float x\nend_header\n", "0\n0\n"),
                "only 4 follow"));
  c.push_back(mesh_case("ply_index_out_of_range", "m.ply",
                        ply(kPlyTriangleHeader, "0 0 0\n1 0 0\n0 1 0\n3 0 1 99999\n"), "is out of range"));
  c.push_back(mesh_case("ply_no_magic", "m.ply", "format ascii 1.0\nend_header\n", "no PLY magic"));
  // Scenes
  c.push_back(scene_case(
      "scene_sphere_at_1e155",
      [] { return with_body("{name: s, sphere: {radius: 1}, pose: {position: [1e155, 0, 0]}}"); },
      "pose.position: is 1e+155, outside -1e+06 .. 1e+06 m"));
  c.push_back(scene_case(
      "scene_box_1e300", [] { return with_body("{name: s, box: {size: [1e300, 1, 1]}}"); },
      "box.size: is 1e+300, outside 1e-06 .. 100000 m"));
  c.push_back(scene_case(
      "scene_tiny_radius", [] { return with_body("{name: s, sphere: {radius: 1e-300}}"); },
      "sphere.radius: is 1e-300, outside"));
  c.push_back(
      {"scene_mesh_scale_1e300",
       [](const fs::path& dir) {
         write(dir / "cube.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 2 3\nf 1 2 4\nf 1 3 4\nf 2 3 4\n");
         write(dir / "scene.yaml", with_body("{name: m, mesh: {file: cube.obj, scale: 1e300}}"));
         return "plan " + quoted(dir / "scene.yaml") + " -o " + quoted(dir / "plan.json") + " --quiet";
       },
       65, "mesh.scale: is 1e+300, outside 1e-09 .. 1e+06", "scene.yaml"});
  c.push_back(
      {"scene_mesh_beyond_1e6_m",
       [](const fs::path& dir) {
         write(dir / "cube.obj", "v 0 0 0\nv 5 0 0\nv 0 1 0\nv 0 0 1\nf 1 2 3\nf 1 2 4\nf 1 3 4\nf 2 3 4\n");
         write(dir / "scene.yaml", with_body("{name: m, mesh: {file: cube.obj, scale: 1e6}}"));
         return "plan " + quoted(dir / "scene.yaml") + " -o " + quoted(dir / "plan.json") + " --quiet";
       },
       65, "vertex 1 lies beyond 1e+06 m of the origin", "scene.yaml"});
  c.push_back(scene_case(
      "scene_fps_1e_minus_300", [] { return mariachi("fps: 30", "fps: 1e-300"); },
      "fps: is 1e-300, outside 1 .. 240 frames/s"));
  c.push_back(scene_case(
      "scene_max_speed_1e_minus_9",
      [] { return mariachi("    height: 1.75\n", "    height: 1.75\n    limits: {max_speed: 1e-9}\n"); },
      "limits.max_speed: is 1e-09, outside 0.05 .. 10 m/s"));
  c.push_back(scene_case(
      "scene_max_acceleration_1e_minus_12",
      [] {
        return mariachi("    height: 1.75\n", "    height: 1.75\n    limits: {max_acceleration: 1e-12}\n");
      },
      "limits.max_acceleration: is 1e-12, outside"));
  c.push_back(scene_case(
      "scene_max_turn_rate_1e_minus_12",
      [] { return mariachi("    height: 1.75\n", "    height: 1.75\n    limits: {max_turn_rate: 1e-12}\n"); },
      "limits.max_turn_rate: is 1e-12, outside 1 .. 3600 deg/s"));
  c.push_back(scene_case(
      "scene_time_budget_1e300", [] { return mariachi("time_budget: 10", "time_budget: 1e300"); },
      "planning.time_budget: is 1e+300, outside 0.01 .. 86400 s"));
  c.push_back(scene_case(
      "scene_resolution_1e_minus_9", [] { return mariachi("resolution: 0.02", "resolution: 1e-9"); },
      "planning.resolution: is 1e-09, outside 0.001 .. 0.5 m"));
  c.push_back(scene_case(
      "scene_heading_1e300", [] { return mariachi("start: [-2.4, 1.75, 0]", "start: [-2.4, 1.75, 1e300]"); },
      "the heading must be within -3600 .. 3600 deg"));
  c.push_back(scene_case(
      "scene_camera_far", [] { return mariachi("eye: [-3.1, -2.2, 2.5]", "eye: [-3.1, -2.2, 1e300]"); },
      "cameras[0].eye: is 1e+300, outside"));
  c.push_back(scene_case(
      "scene_duplicate_key", [] { return mariachi("fps: 30", "fps: 30\nfps: 60"); },
      "key 'fps' is given twice in one mapping (first on line 9)"));
  c.push_back(scene_case(
      "scene_duplicate_nested_key",
      [] { return mariachi("    radius: 0.28\n", "    radius: 0.28\n    radius: 0.3\n"); },
      "key 'radius' is given twice"));
  c.push_back(scene_case(
      "scene_nul_in_name", [] { return mariachi("name: mariachi", "name: \"mari\\0achi\""); },
      "name: holds a control character (byte 0)"));
  c.push_back(scene_case(
      "scene_invalid_utf8_name", [] { return mariachi("name: eugenio", "name: \"eug\xff\xfenio\""); },
      "actors[0].name: is not valid UTF-8"));
  c.push_back(scene_case(
      "scene_overlong_utf8_name", [] { return mariachi("name: eugenio", "name: eug\xc0\xafnio"); },
      "actors[0].name: is not valid UTF-8"));
  c.push_back({"scene_mesh_symlink_loop",
               [](const fs::path& dir) {
                 fs::create_symlink(dir / "b.obj", dir / "a.obj");
                 fs::create_symlink(dir / "a.obj", dir / "b.obj");
                 write(dir / "scene.yaml", with_mesh("a.obj"));
                 return "plan " + quoted(dir / "scene.yaml") + " -o " + quoted(dir / "plan.json") +
                        " --quiet";
               },
               65, "Too many levels of symbolic links", "scene.yaml"});
  c.push_back({"scene_mesh_symlink_out",
               [](const fs::path& dir) {
                 const fs::path outside = dir.parent_path() / (dir.filename().string() + "-outside.obj");
                 write(outside, "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
                 fs::create_symlink(outside, dir / "a.obj");
                 write(dir / "scene.yaml", with_mesh("a.obj"));
                 return "plan " + quoted(dir / "scene.yaml") + " -o " + quoted(dir / "plan.json") +
                        " --quiet";
               },
               65, "leads out of the scene's folder and the search path (a symbolic link)", "scene.yaml"});
  c.push_back({"gltf_buffer_symlink_out",
               [](const fs::path& dir) {
                 const fs::path outside = dir.parent_path() / (dir.filename().string() + "-outside.bin");
                 write(outside, triangle_bin());
                 fs::create_symlink(outside, dir / "b.bin");
                 json doc = triangle_gltf();
                 doc["buffers"][0]["uri"] = "b.bin";
                 write(dir / "m.gltf", doc.dump());
                 write(dir / "scene.yaml", with_mesh("m.gltf"));
                 return "plan " + quoted(dir / "scene.yaml") + " -o " + quoted(dir / "plan.json") +
                        " --quiet";
               },
               65, "cannot import mesh", "scene.yaml"});
  c.push_back(scene_case(
      "scene_search_path_absolute", [] { return mariachi("fps: 30", "fps: 30\nsearch_path: [/usr/share]"); },
      "search_path: '/usr/share' lies outside the scene's folder"));
  c.push_back(scene_case(
      "scene_search_path_up", [] { return mariachi("fps: 30", "fps: 30\nsearch_path: [../..]"); },
      "search_path: '../..' lies outside the scene's folder"));
  c.push_back(scene_case(
      "scene_actor_name_path", [] { return mariachi("name: eugenio", "name: ../../escaped"); },
      "actors[0].name: must be a plain file name"));
  c.push_back(scene_case(
      "scene_actor_name_hidden", [] { return mariachi("name: eugenio", "name: .eugene-output"); },
      "actors[0].name: must be a plain file name"));
  c.push_back(scene_case(
      "scene_gait_phase_range",
      [] { return mariachi("    height: 1.75\n", "    height: 1.75\n    gait_phase: 1.5\n"); },
      "gait_phase: is 1.5, outside 0 .. 1 of a gait cycle"));
  c.push_back(scene_case(
      "scene_package_escapes", [] { return with_mesh("package://pkg/../../x.obj"); },
      "'package://pkg/../../x.obj' leaves the search path"));
  c.push_back(scene_case(
      "scene_model_absolute", [] { return with_mesh("model:///etc/passwd.obj"); },
      "'model:///etc/passwd.obj' leaves the search path"));
  c.push_back(scene_case(
      "scene_mesh_outside_folder", [] { return with_mesh("../../outside.obj"); },
      "lies outside the scene's folder and the search path"));
  c.push_back(scene_case(
      "scene_mesh_absolute_outside", [] { return with_mesh("/etc/hostname.obj"); },
      "lies outside the scene's folder and the search path"));
  c.push_back(scene_case(
      "scene_empty", [] { return std::string(); }, "empty scene file"));
  c.push_back(scene_case(
      "scene_second_document", [] { return mariachi() + "---\nformat: eugene-scene/1\n"; },
      "more than one YAML document"));
  c.push_back(scene_case(
      "scene_oversize", [] { return mariachi() + repeat("# padding padding padding padding\n", 130'000); },
      "file over 4194304 bytes"));
  c.push_back(scene_case(
      "scene_alias", [] { return mariachi("fps: 30", "fps: &f 30\nseed: *f"); },
      "YAML aliases are not allowed"));
  c.push_back(scene_case(
      "scene_deep_nesting",
      [] { return mariachi() + "extras: " + repeat("[", 100) + repeat("]", 100) + "\n"; },
      "nested deeper than 32 levels"));
  c.push_back(scene_case(
      "scene_17_actors",
      [] {
        std::string actors;
        for (int i = 0; i < 17; ++i)
          actors += "  - {name: a" + std::to_string(i) +
                    ", motion_library: /nonexistent, start: [0,0,0], goal: [1,0,0]}\n";
        return mariachi("actors:\n", "actors:\n" + actors);
      },
      "actors: more than 16 actors"));
  // Motion files
  c.push_back(bvh_case("bvh_frame_time_denormal", "Frame Time: 4.9e-324\n0 0 0 0 0 0\n",
                       "frame time '4.9e-324' s is outside 0.0001 .. 10 s"));
  c.push_back(
      bvh_case("bvh_frame_time_1e300", "Frame Time: 1e300\n0 0 0 0 0 0\n", "s is outside 0.0001 .. 10 s"));
  c.push_back(bvh_case("bvh_root_position_1e300", "Frame Time: 0.0333\n1e300 0 0 0 0 0\n",
                       "position '1e300' is beyond the limit of 1e+07 file units"));
  c.push_back(bvh_case("bvh_rotation_1e300", "Frame Time: 0.0333\n0 0 0 1e300 0 0\n",
                       "rotation '1e300' is beyond the limit of 100000 degrees"));
  c.push_back({"motion_library_names_the_broken_file",
               [](const fs::path& dir) {
                 write(dir / "lib" / "broken.bvh", std::string(kBvhHead) + "Frame Time: -1\n0 0 0 0 0 0\n");
                 return "mocap space " + quoted(dir / "lib");
               },
               65, "so the motion library", "lib/broken.bvh"});
  // Command lines
  const fs::path paths = testing::source_dir() / "assets" / "paths";
  const fs::path motion = testing::source_dir() / "assets" / "motion";
  [[maybe_unused]] const fs::path png = testing::source_dir() / "tests" / "golden" / "walk_frame_0000.png";
  c.push_back(command_case("cli_locomotion_fps_0",
                           "locomotion --library " + quoted(motion) + " --path " +
                               quoted(paths / "stop.path") + " --fps 0 -o /tmp/never.bvh",
                           64, "--fps must be within 1 .. 240 frames/s, got 0"));
  c.push_back(command_case("cli_mocap_space_size_0x0",
                           "mocap space " + quoted(motion) + " --png /tmp/never.png --size 0x0", 64,
                           "--size takes WIDTHxHEIGHT within 200 .. 8192 px"));
#ifdef EUGENE_WITH_RENDERER
  c.push_back(command_case("cli_render_eye_is_target",
                           "render " + quoted(testing::source_dir()) +
                               " --frames 0 --size 64x48 --eye 0,0,5 --target 0,0,5 -o /tmp/never",
                           64, "--eye and --target are the same point"));
  c.push_back(command_case("cli_compare_missing_picture",
                           "compare " + quoted(png) + " /nonexistent/missing.png", 66,
                           "/nonexistent/missing.png: no such file"));
#endif
  c.push_back(command_case("cli_unknown_option", "animate --colour red -o /tmp/never", 64,
                           "unknown option --colour"));
  c.push_back(
      command_case("cli_empty_output", "animate mariachi -o ''", 64, "the output folder name is empty"));
  c.push_back(command_case("cli_unknown_mocap_command", "mocap dance", 64, "unknown command 'mocap dance'"));
  c.push_back(command_case("cli_seed_not_a_number", "plan mariachi --seed -3 -o /tmp/never.json", 64,
                           "--seed: '-3' is not a non-negative integer"));
  c.push_back(command_case("cli_time_budget_nan", "plan mariachi --time-budget nan -o /tmp/never.json", 64,
                           "option --time-budget needs a number"));
  return c;
}

class BadInput : public ::testing::TestWithParam<Case> {};

TEST_P(BadInput, EndsWithItsStatusAndOneLineNamingTheFile) {
  const Case& c = GetParam();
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

INSTANTIATE_TEST_SUITE_P(Corpus, BadInput, ::testing::ValuesIn(corpus()),
                         [](const ::testing::TestParamInfo<Case>& param) { return param.param.name; });

}  // namespace
}  // namespace eugene
