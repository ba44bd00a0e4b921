// The bad-input corpus: scenes, motion files and command lines
// (tests/app/bad_input_corpus.h says what each must do; meshes are in
// bad_input_mesh_test.cpp).

#include "tests/app/bad_input_corpus.h"

namespace eugene::bad_input {
namespace {

std::vector<Case> corpus() {
  std::vector<Case> c;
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

TEST_P(BadInput, EndsWithItsStatusAndOneLineNamingTheFile) { expect_refused(GetParam()); }

INSTANTIATE_TEST_SUITE_P(Corpus, BadInput, ::testing::ValuesIn(corpus()),
                         [](const ::testing::TestParamInfo<Case>& param) { return param.param.name; });

}  // namespace
}  // namespace eugene::bad_input
