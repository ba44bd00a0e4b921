// The bad-input corpus, meshes: crafted COLLADA, glTF/GLB, OBJ, STL and PLY
// files (tests/app/bad_input_corpus.h says what each must do).

#include "tests/app/bad_input_corpus.h"

namespace eugene::bad_input {
namespace {

std::vector<Case> corpus() {
  std::vector<Case> c;
  const std::string one_node = kOneNode;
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
  return c;
}

class BadMesh : public ::testing::TestWithParam<Case> {};

TEST_P(BadMesh, EndsWithItsStatusAndOneLineNamingTheFile) { expect_refused(GetParam()); }

INSTANTIATE_TEST_SUITE_P(Corpus, BadMesh, ::testing::ValuesIn(corpus()),
                         [](const ::testing::TestParamInfo<Case>& param) { return param.param.name; });

}  // namespace
}  // namespace eugene::bad_input
