// `eugene robot export`: the robot's GLB passes the Khronos validator, and
// Blender, importing it, moves every link where Eugene's forward kinematics
// puts it (within 1 mm) on the frames of the joint sweep.

#include "jobs/robot_preview.h"

#include <fstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "exporters/joint_trajectory.h"
#include "robots/forward_kinematics.h"
#include "robots/urdf_loader.h"
#include "tests/exporters/client_support.h"
#include "tests/support/run_eugene.h"
#include "tests/support/test_paths.h"

namespace eugene::jobs {
namespace {

namespace fs = std::filesystem;
using exporters::client_testing::json_after;
using exporters::client_testing::run;

struct Checked {
  double worst_link_error = 0.0;  // [m]
  std::size_t links_seen = 0;
  std::string worst_link;
};

// Exports `urdf` with a 1 s sweep, validates it and compares Blender's link
// origins with robots::link_poses on three frames of the sweep.
Checked export_and_compare(const fs::path& urdf, const std::vector<fs::path>& search_path,
                           const std::string& name) {
  const fs::path out = testing::temp_dir("robot_preview_" + name) / (name + ".glb");
  std::string search;
  for (const fs::path& dir : search_path) search += (search.empty() ? "" : ":") + dir.string();
  const auto exported =
      testing::eugene("robot export " + testing::quoted(urdf) + " --sweep 1 -o " + testing::quoted(out) +
                          (search.empty() ? "" : " --search-path " + testing::quoted(search)),
                      "robot_export_" + name);
  EXPECT_EQ(exported.status, 0) << exported.err;
  const fs::path validator = testing::source_dir() / "tools/validate/validate-gltf.mjs";
  const auto validated = run("node " + testing::quoted(validator) + " " + testing::quoted(out));
  EXPECT_EQ(validated.status, 0) << validated.output;
  EXPECT_NE(validated.output.find("errors 0,"), std::string::npos) << validated.output;

  auto model = robots::load_urdf(urdf, {.search_path = search_path});
  EXPECT_TRUE(model) << model.error().what();
  RobotPreviewSettings settings;
  settings.seconds_per_joint = 1.0;
  const std::vector<Eigen::VectorXd> frames = sweep_configurations(*model, settings);
  const std::vector<int> inspected{0, 37, static_cast<int>(frames.size()) - 20};
  const fs::path script = testing::source_dir() / "tools/blender/inspect_animation.py";
  std::string command = "blender -b --factory-startup --python-exit-code 1 --python " +
                        testing::quoted(script) + " -- " + testing::quoted(out) + " 30";
  for (int frame : inspected) command += " " + std::to_string(frame);
  const auto inspected_run = run(command);
  const nlohmann::json report = json_after(inspected_run.output, "inspect_animation: ");
  EXPECT_TRUE(report.is_object()) << "Blender could not inspect " << out << ":\n" << inspected_run.output;
  Checked checked;
  if (!report.is_object()) return checked;
  for (std::size_t k = 0; k < inspected.size(); ++k) {
    const auto poses = robots::link_poses(*model, frames[static_cast<std::size_t>(inspected[k])]);
    for (std::size_t l = 0; l < model->links.size(); ++l) {
      const std::string node = model->name + ":" + model->links[l].name;
      if (!report["objects"].contains(node)) continue;
      if (k == 0) ++checked.links_seen;
      const auto& xyz = report["objects"][node][k];
      const core::Vec3 blender(xyz[0].get<double>(), xyz[1].get<double>(), xyz[2].get<double>());
      const double error = (blender - poses[l].translation()).norm();
      if (error > checked.worst_link_error)
        checked.worst_link = node + " at frame " + std::to_string(inspected[k]);
      checked.worst_link_error = std::max(checked.worst_link_error, error);
    }
  }
  ::testing::Test::RecordProperty("worst_link_error_" + name,
                                  std::to_string(checked.worst_link_error * 1e6) + " um");
  return checked;
}

TEST(RobotPreview, TheTestArmMovesInBlenderAsItsForwardKinematics) {
  const Checked checked =
      export_and_compare(testing::test_data("urdf/two_link_arm.urdf"), {}, "two_link_arm");
  EXPECT_EQ(checked.links_seen, 5u);
  EXPECT_LE(checked.worst_link_error, 1e-3) << "[m] " << checked.worst_link;
}

TEST(RobotPreview, Ur5AndPr2MoveInBlenderAsTheirForwardKinematics) {
  EUGENE_REQUIRE_SHARED();
  const fs::path robots = testing::shared_dir() / "assets-ref/robots";
  const Checked ur5 =
      export_and_compare(robots / "ur5/robots/ur_description/urdf/ur5_robot.urdf", {robots / "ur5"}, "ur5");
  EXPECT_EQ(ur5.links_seen, 11u);
  EXPECT_LE(ur5.worst_link_error, 1e-3) << "[m] " << ur5.worst_link;
  const Checked pr2 =
      export_and_compare(robots / "pr2/robots/pr2_description/urdf/pr2.urdf", {robots / "pr2"}, "pr2");
  EXPECT_EQ(pr2.links_seen, 82u);
  EXPECT_LE(pr2.worst_link_error, 1e-3) << "[m] " << pr2.worst_link;
}

TEST(RobotPreview, TheSweepGoesToEachLimitAndBackToRestWithinTheVelocityLimits) {
  auto model = robots::load_urdf(testing::test_data("urdf/two_link_arm.urdf"));
  ASSERT_TRUE(model);
  RobotPreviewSettings settings;
  settings.seconds_per_joint = 2.0;
  const auto frames = sweep_configurations(*model, settings);
  // The shoulder swings ±3 rad at 2 rad/s at most: 2π·3/2 s, longer than 2 s;
  // the elbow (no velocity limit) and the slide (0.1 m at 0.5 m/s) take 2 s.
  const int shoulder = static_cast<int>(std::ceil(2 * core::kPi * 3.0 / 2.0 * 30.0));
  ASSERT_EQ(frames.size(), static_cast<std::size_t>(shoulder + 60 + 60 + 1));
  const Eigen::VectorXd rest = rest_configuration(*model);
  EXPECT_TRUE(frames.front().isApprox(rest) && frames.back().isApprox(rest));
  // The slide (0 .. 0.1 m) reaches its upper limit at a quarter of its turn.
  EXPECT_NEAR(frames[static_cast<std::size_t>(shoulder + 60 + 15)][2], 0.1, 1e-12);
  for (const Eigen::VectorXd& q : frames) {
    EXPECT_TRUE((q.array() >= model->lower_limits().array() - 1e-12).all());
    EXPECT_TRUE((q.array() <= model->upper_limits().array() + 1e-12).all());
  }
  const auto ratio = exporters::largest_velocity_ratio(*model, exporters::joint_velocities(frames, 30.0));
  EXPECT_LE(ratio.ratio, 1.0);
}

TEST(RobotPreview, TheTrajectoryFileOfAPr2SweepKeepsEveryVelocityWithinItsLimit) {
  EUGENE_REQUIRE_SHARED();
  const fs::path pr2 = testing::shared_dir() / "assets-ref/robots/pr2";
  const fs::path dir = testing::temp_dir("robot_preview_trajectory");
  const auto exported = testing::eugene(
      "robot export " + testing::quoted(pr2 / "robots/pr2_description/urdf/pr2.urdf") + " --search-path " +
          testing::quoted(pr2) + " --sweep 0.5 -o " + testing::quoted(dir / "pr2.glb") + " --trajectory " +
          testing::quoted(dir / "pr2.json"),
      "robot_export_trajectory");
  ASSERT_EQ(exported.status, 0) << exported.err;
  const auto trajectory = nlohmann::json::parse(testing::slurp(dir / "pr2.json"));
  EXPECT_EQ(trajectory["joints"].size(), 20u);
  EXPECT_GT(trajectory["largest_velocity_ratio"]["ratio"].get<double>(), 0.9);
  EXPECT_LE(trajectory["largest_velocity_ratio"]["ratio"].get<double>(), 1.0);
}

// A link named like another link's visual node: the URDF's names cannot be
// exported, which is the file's fault (65), and nothing is written.
TEST(RobotPreview, NamesTheExportCannotTakeAreTheFilesFault) {
  const fs::path dir = testing::temp_dir("robot_preview_names");
  std::ofstream(dir / "r.urdf")
      << "<robot name=\"r\"><link name=\"a\"><visual><geometry><sphere radius=\"0.1\"/>"
         "</geometry></visual></link><link name=\"a:visual0\"/><joint name=\"j\" type=\"fixed\">"
         "<parent link=\"a\"/><child link=\"a:visual0\"/></joint></robot>\n";
  const auto refused =
      testing::eugene("robot export " + testing::quoted(dir / "r.urdf") + " -o " +
                          testing::quoted(dir / "r.glb") + " --trajectory " + testing::quoted(dir / "r.json"),
                      "robot_export_names");
  EXPECT_EQ(refused.status, 65) << refused.err;
  EXPECT_NE(refused.err.find("the name 'r:a:visual0' twice"), std::string::npos) << refused.err;
  EXPECT_FALSE(fs::exists(dir / "r.glb"));
  EXPECT_FALSE(fs::exists(dir / "r.json"));
}

TEST(RobotPreview, ABadUrdfIsRefusedAndWritesNothing) {
  const fs::path out = testing::temp_dir("robot_preview_bad") / "robot.glb";
  const auto refused =
      testing::eugene("robot export " + testing::quoted(testing::test_data("urdf/bad/zero_axis.urdf")) +
                          " -o " + testing::quoted(out),
                      "robot_export_bad");
  EXPECT_EQ(refused.status, 65);
  EXPECT_NE(refused.err.find("zero_axis.urdf:9: "), std::string::npos) << refused.err;
  EXPECT_FALSE(fs::exists(out));
  const auto usage =
      testing::eugene("robot export " + testing::quoted(testing::test_data("urdf/two_link_arm.urdf")) +
                          " --sweep -1 -o " + testing::quoted(out),
                      "robot_export_usage");
  EXPECT_EQ(usage.status, 64);
  EXPECT_FALSE(fs::exists(out));
}

}  // namespace
}  // namespace eugene::jobs
