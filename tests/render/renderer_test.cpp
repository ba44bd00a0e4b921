#include "render/renderer.h"

#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "core/files.h"
#include "exporters/gltf_export.h"
#include "mocap/bvh.h"
#include "mocap/roles.h"
#include "render/frames.h"
#include "render/glb_reader.h"
#include "render/image_compare.h"
#include "tests/support/test_paths.h"

namespace eugene::render {
namespace {

namespace fs = std::filesystem;
using core::Transform;
using core::Vec3;

constexpr int kWidth = 320, kHeight = 240;
constexpr std::array<int, 3> kGoldenFrames = {0, 30, 59};

// The golden scene: the mannequin walking 60 frames along +X past three
// boxes, on a floor slab, with a ball carried beside its pelvis.
struct WalkScene {
  mocap::Clip clip;
  exporters::ExportScene scene;

  WalkScene() {
    auto read = mocap::read_bvh(testing::source_dir() / "assets" / "motion" / "walk_v100_straight.bvh");
    EXPECT_TRUE(read.has_value()) << (read ? "" : read.error().what());
    if (!read) return;
    clip = std::move(read->clip);
    clip.frames.resize(60);
    auto roles = mocap::find_roles(clip.skeleton);
    EXPECT_TRUE(roles.has_value());
    if (!roles) return;
    auto mesh = exporters::fit_body_mesh(clip.skeleton, *roles, exporters::choose_bind_pose(clip, *roles));
    EXPECT_TRUE(mesh.has_value()) << (mesh ? "" : mesh.error().what());
    if (!mesh) return;
    scene.name = "walk";
    scene.fps = clip.fps;
    scene.generator = "eugene test";
    scene.actors.push_back({"walker", &clip.skeleton, &clip, *mesh});
    exporters::ExportObject ball;
    ball.name = "ball";
    ball.parts.push_back({"sphere", scenes::Sphere{0.12}, core::Transform::Identity()});
    for (const mocap::Pose& pose : clip.frames)
      ball.track.push_back(
          core::Transform(Eigen::Translation3d(pose.translations[0] + core::Vec3(0.0, 0.45, 0.1))));
    scene.object = ball;
    scene.environment.push_back({"floor", scenes::Box{core::Vec3(3.0, 3.0, 0.05)},
                                 core::Transform(Eigen::Translation3d(1.0, 0.0, -0.05))});
    scene.environment.push_back({"crate", scenes::Box{core::Vec3(0.3, 0.3, 0.4)},
                                 core::Transform(Eigen::Translation3d(1.0, 1.2, 0.4))});
    scene.environment.push_back({"low box", scenes::Box{core::Vec3(0.4, 0.25, 0.2)},
                                 core::Transform(Eigen::Translation3d(2.2, -0.9, 0.2) *
                                                 Eigen::AngleAxisd(0.5, core::Vec3::UnitZ()))});
    scene.environment.push_back(
        {"pillar", scenes::Cylinder{0.15, 1.6}, core::Transform(Eigen::Translation3d(-0.6, 0.9, 0.8))});
  }
};

std::optional<Renderer> make_renderer() {
  RenderSettings settings;
  settings.width = kWidth;
  settings.height = kHeight;
  auto renderer = Renderer::create(settings);
  if (!renderer) {
    ADD_FAILURE() << renderer.error().what();
    return std::nullopt;
  }
  return std::move(*renderer);
}

Image render_frame(Renderer& renderer, const RenderScene& scene, int frame, const scenes::Camera& camera) {
  auto image = renderer.render(scene, frame, camera);
  EXPECT_TRUE(image.has_value()) << (image ? "" : image.error().what());
  return image ? *image : Image();
}

scenes::Camera golden_camera(const RenderScene& scene) {
  return auto_camera(scene.bounds(), static_cast<double>(kWidth) / kHeight);
}

// Largest channel distance from `c` to the RGB triangle (a, b, c) spanned by
// the floor, grid and sky colours, by sampling the triangle finely.
double distance_to_palette(const std::uint8_t* p, const RenderStyle& style) {
  const auto v = [](exporters::Rgb c) { return Eigen::Vector3d(c.r, c.g, c.b); };
  const Eigen::Vector3d a = v(style.floor), b = v(style.grid), c = v(style.sky), x(p[0], p[1], p[2]);
  double best = 1e9;
  constexpr int kSteps = 64;
  for (int i = 0; i <= kSteps; ++i)
    for (int j = 0; i + j <= kSteps; ++j) {
      const Eigen::Vector3d q = a + (b - a) * i / kSteps + (c - a) * j / kSteps;
      best = std::min(best, (x - q).cwiseAbs().maxCoeff());
    }
  return best;
}

TEST(Renderer, GoldenFramesMatch) {
  const WalkScene walk;
  auto scene = from_export(walk.scene);
  ASSERT_TRUE(scene.has_value()) << scene.error().what();
  std::optional<Renderer> renderer = make_renderer();
  ASSERT_TRUE(renderer);
  const scenes::Camera camera = golden_camera(*scene);
  const bool update = std::getenv("EUGENE_UPDATE_GOLDENS") != nullptr &&
                      std::string(std::getenv("EUGENE_UPDATE_GOLDENS")) == "1";
  const fs::path out = testing::temp_dir("renderer-golden");
  for (int frame : kGoldenFrames) {
    char name[64];
    std::snprintf(name, sizeof name, "walk_frame_%04d.png", frame);
    SCOPED_TRACE(name);
    const Image image = render_frame(*renderer, *scene, frame, camera);
    const fs::path golden = testing::source_dir() / "tests" / "golden" / name;
    if (update) {
      ASSERT_TRUE(write_png(golden, image).has_value());
      std::printf("updated %s\n", golden.c_str());
      continue;
    }
    auto expected = read_png(golden);
    ASSERT_TRUE(expected.has_value())
        << expected.error().what() << " (create it with EUGENE_UPDATE_GOLDENS=1, see tests/golden/README.md)";
    auto result = compare_images(image, *expected);
    ASSERT_TRUE(result.has_value()) << result.error().what();
    std::printf("%s: %.4f %% differ, max %.0f/255, SSIM %.6f\n", name, 100.0 * result->differing,
                255.0 * result->max_difference, result->ssim);
    if (!result->pass) {
      ASSERT_TRUE(write_png(out / name, image).has_value());
      ASSERT_TRUE(write_png(out / ("diff_" + std::string(name)), diff_image(image, *expected)).has_value());
      ADD_FAILURE() << result->reason << "; rendered and diff images in " << out;
    }
  }
}

TEST(Renderer, AnEmptySceneShowsOnlyFloorGridAndSky) {
  std::optional<Renderer> renderer = make_renderer();
  ASSERT_TRUE(renderer);
  const RenderScene empty;
  const Image image = render_frame(*renderer, empty, 0, auto_camera(empty.bounds(), 4.0 / 3.0));
  ASSERT_EQ(image.width, kWidth);
  const RenderStyle style;
  double worst = 0.0;
  int sky = 0, floor = 0;
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) {
      const std::uint8_t* p = image.at(x, y);
      worst = std::max(worst, distance_to_palette(p, style));
      sky += p[0] == style.sky.r && p[1] == style.sky.g && p[2] == style.sky.b;
      floor += p[0] == style.floor.r && p[1] == style.floor.g && p[2] == style.floor.b;
    }
  EXPECT_LE(worst, 1.5);
  // Both the sky (above the horizon) and bare floor are in view.
  EXPECT_GT(sky, kWidth * 5);
  EXPECT_GT(floor, kWidth * 20);
  // The top row is sky, the bottom centre floor.
  EXPECT_EQ(image.at(kWidth / 2, 0)[2], style.sky.b);
  EXPECT_LE(distance_to_palette(image.at(kWidth / 2, kHeight - 1), style), 1.5);
}

TEST(Renderer, TheActorCoversItsProjectedPelvis) {
  const WalkScene walk;
  auto scene = from_export(walk.scene);
  ASSERT_TRUE(scene.has_value()) << scene.error().what();
  std::optional<Renderer> renderer = make_renderer();
  ASSERT_TRUE(renderer);
  const RenderStyle style;
  for (int frame : {0, 45}) {
    SCOPED_TRACE(frame);
    const core::Vec3 pelvis =
        mocap::forward_kinematics(walk.clip.skeleton, walk.clip.frames[frame])[0].translation();
    // Seen from the side, so the ball and boxes are not in front of it.
    scenes::Camera camera;
    camera.eye = pelvis + core::Vec3(0.0, -4.0, 0.3);
    camera.target = pelvis;
    const Image image = render_frame(*renderer, *scene, frame, camera);
    const auto pixel = project(camera, kWidth, kHeight, pelvis);
    ASSERT_TRUE(pixel.has_value());
    EXPECT_NEAR(pixel->x(), kWidth / 2.0, 1e-6);  // the target is the image centre
    EXPECT_NEAR(pixel->y(), kHeight / 2.0, 1e-6);
    int covered = 0;
    for (int dy = -3; dy <= 3; ++dy)
      for (int dx = -3; dx <= 3; ++dx) {
        const std::uint8_t* p =
            image.at(static_cast<int>(pixel->x()) + dx, static_cast<int>(pixel->y()) + dy);
        // Actor orange, lit or in shade: red over green over blue, far from
        // the floor/sky palette.
        covered += p[0] > p[1] && p[1] > p[2] && p[0] > p[2] + 30 && distance_to_palette(p, style) > 30.0;
      }
    EXPECT_EQ(covered, 49);
    // A point 1 m above the head is background.
    const auto above = project(camera, kWidth, kHeight, pelvis + core::Vec3(0, 0, 1.3));
    ASSERT_TRUE(above.has_value());
    EXPECT_LE(
        distance_to_palette(image.at(static_cast<int>(above->x()), static_cast<int>(above->y())), style),
        1.5);
  }
}

TEST(Renderer, SkinningMatchesTheBodyMeshSkinning) {
  const WalkScene walk;
  auto scene = from_export(walk.scene);
  ASSERT_TRUE(scene.has_value()) << scene.error().what();
  ASSERT_EQ(scene->skinned.size(), 1u);
  EXPECT_EQ(scene->frame_count, 60);
  for (int frame : {0, 17, 59}) {
    const std::vector<core::Vec3> expected = skin_positions(
        walk.scene.actors[0].mesh, mocap::forward_kinematics(walk.clip.skeleton, walk.clip.frames[frame]));
    const std::vector<RenderMesh> posed = scene->posed(frame);
    ASSERT_EQ(posed[0].positions.size(), expected.size());
    double worst = 0.0;
    for (std::size_t i = 0; i < expected.size(); ++i)
      worst = std::max(worst, (posed[0].positions[i] - expected[i]).norm());
    EXPECT_LT(worst, 1e-12) << "frame " << frame;
    // The ball follows its track.
    const core::Vec3 centre = walk.scene.object->track[frame].translation();
    for (const core::Vec3& p : posed[1].positions) EXPECT_NEAR((p - centre).norm(), 0.12, 1e-9);
  }
}

TEST(Renderer, TheSameInputGivesTheSamePng) {
  const WalkScene walk;
  auto scene = from_export(walk.scene);
  ASSERT_TRUE(scene.has_value()) << scene.error().what();
  const scenes::Camera camera = golden_camera(*scene);
  std::optional<Renderer> first = make_renderer();
  ASSERT_TRUE(first);
  const auto a = encode_png(render_frame(*first, *scene, 30, camera));
  const auto b = encode_png(render_frame(*first, *scene, 30, camera));
  std::optional<Renderer> second = make_renderer();
  ASSERT_TRUE(second);
  const auto c = encode_png(render_frame(*second, *scene, 30, camera));
  ASSERT_TRUE(a && b && c);
  EXPECT_EQ(*a, *b);
  EXPECT_EQ(*a, *c);
}

TEST(Renderer, WriteFramesNamesFilesBySceneFrameAndMatchesSingleRenders) {
  const WalkScene walk;
  auto scene = from_export(walk.scene);
  ASSERT_TRUE(scene.has_value()) << scene.error().what();
  const fs::path dir = testing::temp_dir("renderer-frames");
  FramesRequest request;
  request.frames = {59, 3};
  request.camera = golden_camera(*scene);
  request.settings.width = kWidth;
  request.settings.height = kHeight;
  request.dir = dir / "frames";
  request.video = dir / "walk.mp4";
  ASSERT_TRUE(write_frames(*scene, request).has_value());
  EXPECT_TRUE(fs::exists(dir / "walk.mp4"));
  std::optional<Renderer> renderer = make_renderer();
  ASSERT_TRUE(renderer);
  for (int frame : request.frames) {
    const auto file = read_png(request.dir / frame_file_name(frame));
    ASSERT_TRUE(file.has_value()) << frame_file_name(frame);
    EXPECT_EQ(*file, render_frame(*renderer, *scene, frame, request.camera));
  }
  int files = 0;
  for ([[maybe_unused]] const auto& entry : fs::directory_iterator(request.dir)) ++files;
  EXPECT_EQ(files, 2);

  request.frames = {0, 60};  // one past the end
  request.dir = dir / "refused";
  request.video.reset();
  const auto refused = write_frames(*scene, request);
  ASSERT_FALSE(refused.has_value());
  EXPECT_EQ(refused.error().code, core::ErrorCode::kBadInput);
  EXPECT_FALSE(fs::exists(request.dir));
}

// Run by the next test in a child process: renders the golden middle frame to
// $EUGENE_RENDER_CHILD_OUT, or reports the renderer's error there.
TEST(RendererChild, RenderToFile) {
  const char* out = std::getenv("EUGENE_RENDER_CHILD_OUT");
  if (out == nullptr) GTEST_SKIP() << "only run as a child of the thread-count tests";
  const WalkScene walk;
  auto scene = from_export(walk.scene);
  ASSERT_TRUE(scene.has_value());
  RenderSettings settings;
  settings.width = kWidth;
  settings.height = kHeight;
  auto renderer = Renderer::create(settings);
  if (!renderer) {
    ASSERT_TRUE(core::write_file_atomic(out, "error: " + renderer.error().what()).has_value());
    return;
  }
  auto image = renderer->render(*scene, 30, golden_camera(*scene));
  ASSERT_TRUE(image.has_value());
  ASSERT_TRUE(write_png(out, *image).has_value());
}

std::string run_child(const std::string& environment, const fs::path& out) {
  const std::string command = environment + " EUGENE_RENDER_CHILD_OUT='" + out.string() + "' '" +
                              fs::read_symlink("/proc/self/exe").string() +
                              "' --gtest_filter=RendererChild.RenderToFile > /dev/null 2>&1";
  EXPECT_EQ(std::system(command.c_str()), 0) << command;
  auto bytes = core::read_file(out, 64u << 20);
  return bytes ? *bytes : std::string();
}

TEST(Renderer, PixelsDoNotDependOnLlvmpipeThreads) {
  const fs::path dir = testing::temp_dir("renderer-threads");
  const std::string one = run_child("LP_NUM_THREADS=1", dir / "one.png");
  const std::string four = run_child("LP_NUM_THREADS=4", dir / "four.png");
  ASSERT_FALSE(one.empty());
  ASSERT_EQ(one.rfind("error", 0), std::string::npos) << one;
  EXPECT_EQ(one, four);
}

TEST(Renderer, WithoutAnEglDriverItFailsWithAClearError) {
  const fs::path dir = testing::temp_dir("renderer-no-egl");
  // glvnd finds no vendor library: EGL has no display to offer.
  const std::string report =
      run_child("__EGL_VENDOR_LIBRARY_FILENAMES=/nonexistent.json __EGL_VENDOR_LIBRARY_DIRS=/nonexistent",
                dir / "report.txt");
  if (report.rfind("\x89PNG", 0) == 0) GTEST_SKIP() << "libEGL is not glvnd's: its vendor cannot be hidden";
  EXPECT_EQ(report.rfind("error: render: ", 0), 0u) << report;
  EXPECT_NE(report.find("EGL"), std::string::npos) << report;
}

TEST(Renderer, AGlbReadBackRendersLikeTheExportedScene) {
  const WalkScene walk;
  auto direct = from_export(walk.scene);
  ASSERT_TRUE(direct.has_value()) << direct.error().what();
  const fs::path glb = testing::temp_dir("renderer-glb") / "walk.glb";
  ASSERT_TRUE(write_gltf(walk.scene, glb, exporters::GltfFormat::kGlb).has_value());
  auto back = read_gltf_scene(glb);
  ASSERT_TRUE(back.has_value()) << back.error().what();
  EXPECT_NEAR(back->fps, walk.scene.fps, 1e-9);
  EXPECT_EQ(back->frame_count, 60);
  ASSERT_EQ(back->skinned.size(), 1u);
  ASSERT_EQ(back->rigid.size(), 1u);
  EXPECT_EQ(back->rigid[0].mesh.material, Material::kObject);
  ASSERT_EQ(back->fixed.size(), 4u);
  int floors = 0;
  for (const RenderMesh& mesh : back->fixed) floors += mesh.material == Material::kFloor;
  EXPECT_EQ(floors, 1);
  const Bounds a = direct->bounds(), b = back->bounds();
  EXPECT_LT((a.min - b.min).norm(), 1e-4);
  EXPECT_LT((a.max - b.max).norm(), 1e-4);
  std::optional<Renderer> renderer = make_renderer();
  ASSERT_TRUE(renderer);
  const scenes::Camera camera = golden_camera(*direct);
  for (int frame : kGoldenFrames) {
    auto result = compare_images(render_frame(*renderer, *direct, frame, camera),
                                 render_frame(*renderer, *back, frame, camera));
    ASSERT_TRUE(result.has_value());
    EXPECT_TRUE(result->pass) << "frame " << frame << ": " << result->reason;
    std::printf("frame %d GLB vs direct: %.4f %% differ, max %.0f/255, SSIM %.6f\n", frame,
                100.0 * result->differing, 255.0 * result->max_difference, result->ssim);
  }
}

}  // namespace
}  // namespace eugene::render
