#include <cmath>
#include <cstdio>
#include <fstream>

#include <gtest/gtest.h>

#include "planning/planner.h"
#include "planning/roadmap_file.h"
#include "planning/sampler.h"
#include "scenes/collision_world.h"
#include "tests/planning/planning_scenes.h"
#include "tests/support/test_paths.h"

namespace eugene::planning {
namespace {

using core::Transform;
using core::Vec3;

// An independent check of a planned path: its own collision world and probes
// with the nominal geometry, its own link arithmetic, samples five times finer
// than the planner's resolution plus the midpoints between them.
class DenseChecker {
 public:
  explicit DenseChecker(const scenes::Scene& scene) : scene_(scene) {
    auto world = scenes::CollisionWorld::build(scene.environment);
    EXPECT_TRUE(world);
    world_ = std::make_unique<scenes::CollisionWorld>(std::move(*world));
    for (const auto& actor : scene.actors) {
      actors_.push_back(std::move(*scenes::Probe::make(scenes::Cylinder{actor.radius, actor.height})));
    }
    for (const auto& part : scene.object.parts) parts_.push_back(std::move(*scenes::Probe::make(part.shape)));
  }

  // Empty when the configuration is free and linked, else what is wrong.
  std::string problem(const Configuration& q) {
    for (std::size_t a = 0; a < scene_.actors.size(); ++a) {
      if (auto hit = world_->collides(actors_[a], cylinder(a, q))) {
        return scene_.actors[a].name + " hits " + std::string(*hit);
      }
      for (std::size_t b = a + 1; b < scene_.actors.size(); ++b) {
        if (std::hypot(q.actors[a].x - q.actors[b].x, q.actors[a].y - q.actors[b].y) <
            scene_.actors[a].radius + scene_.actors[b].radius) {
          return "actors overlap";
        }
      }
    }
    Transform object = Transform::Identity();
    object.linear() = q.object_rotation.toRotationMatrix();
    object.translation() = q.object_position;
    for (std::size_t p = 0; p < parts_.size(); ++p) {
      if (auto hit = world_->collides(parts_[p], object * scene_.object.parts[p].pose)) {
        return "object hits " + std::string(*hit);
      }
    }
    const ReachModel reach = ReachModel::human_default();
    for (const scenes::Grasp& grasp : scene_.object.grasps) {
      const Vec3 palm = object * grasp.frame.translation();
      const Pose2& base = q.actors[grasp.actor];
      const Eigen::Rotation2Dd to_base(-base.theta);
      const core::Vec2 xy = to_base * core::Vec2(palm.x() - base.x, palm.y() - base.y);
      const HandShell& shell = reach.hand(grasp.hand);
      const Vec3 local(xy.x(), xy.y(), palm.z());
      const double r = (local - shell.shoulder).norm();
      constexpr double kTolerance = 1e-3;  // [m] the link may be grazed between the planner's samples
      if (r > shell.r_max + kTolerance || r < shell.r_min - kTolerance ||
          local.z() < shell.z_min - kTolerance || local.z() > shell.z_max + kTolerance ||
          local.x() < shell.min_forward - kTolerance) {
        return "link broken for actor " + std::to_string(grasp.actor) + " (r = " + std::to_string(r) + ")";
      }
    }
    return {};
  }

  // Every piece sampled at resolution / 5 and at the midpoints; also checks
  // that every actor walks forward (heading along the direction of motion).
  std::string check_path(const PlannedPath& path, double resolution) {
    for (std::size_t k = 0; k < path.pieces.size(); ++k) {
      const LocalPath& piece = path.pieces[k];
      const int n = 10 * piece.steps(resolution);  // 5x finer, and the midpoints
      Configuration last = piece.at(0.0);
      for (int i = 1; i <= n; ++i) {
        const Configuration q = piece.at(static_cast<double>(i) / n);
        if (auto what = problem(q); !what.empty()) {
          return "piece " + std::to_string(k) + " at s = " + std::to_string(double(i) / n) + ": " + what;
        }
        for (std::size_t a = 0; a < q.actors.size(); ++a) {
          const core::Vec2 step(q.actors[a].x - last.actors[a].x, q.actors[a].y - last.actors[a].y);
          const core::Vec2 heading(std::cos(q.actors[a].theta), std::sin(q.actors[a].theta));
          if (step.norm() > 1e-6 && step.dot(heading) < 0.9 * step.norm()) {
            return "piece " + std::to_string(k) + ": actor " + std::to_string(a) + " does not walk forward";
          }
        }
        last = q;
      }
    }
    return {};
  }

 private:
  Transform cylinder(std::size_t a, const Configuration& q) const {
    Transform t = Transform::Identity();
    t.translation() = Vec3(q.actors[a].x, q.actors[a].y, 0.5 * scene_.actors[a].height);
    return t;
  }

  const scenes::Scene& scene_;
  std::unique_ptr<scenes::CollisionWorld> world_;
  std::vector<scenes::Probe> actors_, parts_;
};

// One query per scene: learning stops once the goal is reachable, which keeps
// the tests short on a loaded machine (the full criterion is exercised by the
// sealed scene, where it is what ends learning).
PlannerSettings single_query() {
  PlannerSettings settings;
  settings.learn_until_connected = true;
  return settings;
}

core::Result<PlanOutcome> plan(const scenes::Scene& scene, PlannerSettings settings = single_query(),
                               Planner* keep = nullptr, core::StageContext* context = nullptr) {
  auto planner = Planner::make(scene, default_reach(scene), settings);
  if (!planner) return std::unexpected(planner.error());
  core::StageContext discarded;
  auto outcome = planner->plan(scene.seed, context ? *context : discarded);
  if (keep) *keep = std::move(*planner);
  return outcome;
}

void expect_valid_path(const scenes::Scene& scene, const PlanOutcome& outcome, const Configuration& start,
                       const Configuration& goal) {
  ASSERT_TRUE(outcome.found) << outcome.reason;
  ASSERT_FALSE(outcome.path.pieces.empty());
  EXPECT_TRUE(same_configuration(outcome.path.waypoints.front(), start));
  EXPECT_TRUE(same_configuration(outcome.path.waypoints.back(), goal));
  EXPECT_TRUE(same_configuration(outcome.path.pieces.front().at(0.0), start));
  EXPECT_TRUE(same_configuration(outcome.path.pieces.back().at(1.0), goal));
  for (const LocalPath& piece : outcome.path.pieces) {
    for (const ActorCurve& curve : piece.curves()) EXPECT_LE(curve.bezier()->max_abs_curvature(), 2.0 + 1e-6);
  }
  DenseChecker checker(scene);
  EXPECT_EQ(checker.check_path(outcome.path, scene.planning.resolution), "");
  EXPECT_EQ(checker.check_path(outcome.roadmap_path, scene.planning.resolution), "");
  EXPECT_LE(outcome.path.cost, outcome.roadmap_path.cost + 1e-9);
}

void print(const char* label, const PlanOutcome& o, const core::StageContext& c) {
  std::printf(
      "%s: found %d, roadmap %d nodes (%d guards, %d connectors, %d cycle, %d query) %d edges, "
      "%d samples (%d in collision); learning %.2f s, query and shortcut %.4f s; path %zu -> %zu "
      "pieces, cost %.2f -> %.2f m\n",
      label, o.found, o.roadmap.nodes, o.roadmap.guards, o.roadmap.connectors, o.roadmap.cycles,
      o.roadmap.queries, o.roadmap.edges, o.learning.samples, o.learning.in_collision,
      c.seconds("roadmap_learning"), c.seconds("path"), o.roadmap_path.pieces.size(), o.path.pieces.size(),
      o.roadmap_path.cost, o.path.cost);
}

TEST(Prm, NarrowDoorsTrayPathIsFreeLinkedForwardAndExact) {
  const auto scene = testing::load_test_scene(testing::narrow_doors_yaml(3), "prm_doors");
  Planner planner = std::move(*Planner::make(scene, default_reach(scene), single_query()));
  core::StageContext context;
  auto outcome = planner.plan(scene.seed, context);
  ASSERT_TRUE(outcome) << outcome.error().what();
  print("narrow doors seed 3", *outcome, context);
  expect_valid_path(scene, *outcome, planner.model().start(), planner.model().goal());
  // Directed: some roadmap edge exists in one direction only.
  const Roadmap& roadmap = planner.roadmap();
  bool one_way = false;
  for (const Edge& e : roadmap.edges()) one_way = one_way || !roadmap.has_edge(e.to, e.from);
  EXPECT_TRUE(one_way);
}

// The figure: a path on at least 98 of 100 seeds within the time
// budget, each one free and linked by the independent dense check (~20 s in
// all here; bench_planner's seed sweep gives the learning times).
TEST(Prm, NarrowDoorsSuccessRateOverSeeds) {
  constexpr int kSeeds = 100;
  int found = 0;
  double learning = 0;
  for (int seed = 100; seed < 100 + kSeeds; ++seed) {
    const auto scene = testing::load_test_scene(testing::narrow_doors_yaml(seed), "prm_doors_rate");
    core::StageContext context;
    auto outcome = plan(scene, single_query(), nullptr, &context);
    ASSERT_TRUE(outcome) << outcome.error().what();
    if (outcome->found) {
      ++found;
      DenseChecker checker(scene);
      EXPECT_EQ(checker.check_path(outcome->path, scene.planning.resolution), "") << "seed " << seed;
    }
    learning += context.seconds("roadmap_learning");
  }
  std::printf("narrow doors: %d of %d seeds found a path, mean learning %.2f s\n", found, kSeeds,
              learning / kSeeds);
  EXPECT_GE(found, 98);
}

TEST(Prm, SealedGoalRoomGivesNoPathWithReason) {
  const auto scene = testing::load_test_scene(testing::narrow_doors_yaml(5, true, 10), "prm_sealed");
  core::StageContext context;
  auto outcome = plan(scene, PlannerSettings{}, nullptr, &context);
  ASSERT_TRUE(outcome) << outcome.error().what();
  print("sealed", *outcome, context);
  EXPECT_FALSE(outcome->found);
  EXPECT_NE(outcome->reason.find("no path"), std::string::npos) << outcome->reason;
  EXPECT_EQ(outcome->learning.stop, LearnStop::kUseless);
}

TEST(Prm, TwoPortersKeepThePlateInBothReaches) {
  const auto scene = testing::load_test_scene(testing::two_porters_yaml(11), "prm_porters");
  Planner planner = std::move(*Planner::make(scene, default_reach(scene), single_query()));
  core::StageContext context;
  auto outcome = planner.plan(scene.seed, context);
  ASSERT_TRUE(outcome) << outcome.error().what();
  print("two porters", *outcome, context);
  expect_valid_path(scene, *outcome, planner.model().start(), planner.model().goal());
}

// Samples drawn between two configurations move the first rigidly: every
// actor and the object keep their places relative to each other (so the
// link holds as it did), the group lands within 0.25 m (each axis) of the
// midpoint and turns onto the line between the two within 0.3 rad.
TEST(Prm, SamplesBetweenTwoConfigurationsMoveTheFirstRigidlyToTheMidpoint) {
  const auto scene = testing::load_test_scene(testing::two_porters_yaml(11), "prm_between");
  const auto model = std::move(*ReducedModel::make(scene, default_reach(scene)));
  ModelData data = std::move(*ModelData::make(*model));
  core::Rng rng(5);
  int checked = 0;
  for (int i = 0; i < 200; ++i) {
    const auto a = sample_linked(data, SamplerSettings{}, rng);
    const auto b = sample_linked(data, SamplerSettings{}, rng);
    if (!a || !b) continue;
    const Configuration q = sample_between(*model, *a, *b, rng);
    ++checked;
    EXPECT_FALSE(model->link_break(q)) << "sample " << i;
    const auto centre = [](const Configuration& c) -> core::Vec2 {
      return 0.5 * core::Vec2(c.actors[0].x + c.actors[1].x, c.actors[0].y + c.actors[1].y);
    };
    const core::Vec2 mid = 0.5 * (centre(*a) + centre(*b));
    const core::Vec2 off = centre(q) - mid;
    EXPECT_LE(std::abs(off.x()), 0.25 + 1e-9);
    EXPECT_LE(std::abs(off.y()), 0.25 + 1e-9);
    const double turn = core::wrap_angle(q.actors[0].theta - a->actors[0].theta);
    EXPECT_NEAR(core::wrap_angle(q.actors[1].theta - a->actors[1].theta), turn, 1e-9);
    // Distances within the group are kept.
    const auto gap = [](const Configuration& c) {
      return std::hypot(c.actors[0].x - c.actors[1].x, c.actors[0].y - c.actors[1].y);
    };
    EXPECT_NEAR(gap(q), gap(*a), 1e-9);
    EXPECT_NEAR((q.object_position - Vec3(q.actors[0].x, q.actors[0].y, 0)).norm(),
                (a->object_position - Vec3(a->actors[0].x, a->actors[0].y, 0)).norm(), 1e-9);
    EXPECT_NEAR(q.object_position.z(), a->object_position.z(), 1e-12);
    // The mean heading turns onto the line a → b, within the spread.
    const core::Vec2 chord = centre(*b) - centre(*a);
    const core::Vec2 heading(std::cos(q.actors[0].theta) + std::cos(q.actors[1].theta),
                             std::sin(q.actors[0].theta) + std::sin(q.actors[1].theta));
    EXPECT_LE(
        std::abs(core::wrap_angle(std::atan2(heading.y(), heading.x()) - std::atan2(chord.y(), chord.x()))),
        0.3 + 1e-9);
  }
  EXPECT_GT(checked, 150);
}

TEST(Prm, SameSeedGivesTheIdenticalRoadmapAndPath) {
  const auto scene = testing::load_test_scene(testing::narrow_doors_yaml(21), "prm_seed");
  Planner a = std::move(*Planner::make(scene, default_reach(scene), single_query()));
  Planner b = std::move(*Planner::make(scene, default_reach(scene), single_query()));
  auto pa = a.plan(scene.seed);
  auto pb = b.plan(scene.seed);
  ASSERT_TRUE(pa && pb);
  EXPECT_TRUE(a.roadmap() == b.roadmap());
  ASSERT_EQ(pa->path.waypoints.size(), pb->path.waypoints.size());
  for (std::size_t i = 0; i < pa->path.waypoints.size(); ++i) {
    EXPECT_TRUE(same_configuration(pa->path.waypoints[i], pb->path.waypoints[i]));
  }
  EXPECT_EQ(pa->path.cost, pb->path.cost);
}

TEST(Prm, SavedRoadmapLoadsIdenticallyAndAStaleOneIsRebuilt) {
  const auto dir = testing::temp_dir("prm_file");
  const auto scene = testing::load_test_scene(testing::narrow_doors_yaml(8), "prm_file_scene");
  PlannerSettings settings = single_query();
  settings.roadmap_file = dir / "doors.roadmap";
  Planner first = std::move(*Planner::make(scene, default_reach(scene), settings));
  auto planned = first.plan(scene.seed);
  ASSERT_TRUE(planned) << planned.error().what();
  EXPECT_EQ(planned->roadmap_note, "rebuilt: no roadmap file");

  const auto key = roadmap_key(first.model(), first.learn_settings());
  LoadedRoadmap loaded = load_roadmap(settings.roadmap_file, key, 1);
  ASSERT_TRUE(loaded.roadmap) << loaded.note;
  EXPECT_TRUE(*loaded.roadmap == first.roadmap());

  // A second run loads it and finds the same path without learning.
  Planner second = std::move(*Planner::make(scene, default_reach(scene), settings));
  auto again = second.plan(scene.seed);
  ASSERT_TRUE(again);
  EXPECT_EQ(again->roadmap_note, "loaded");
  EXPECT_EQ(again->learning.samples, 0);
  EXPECT_EQ(again->path.cost, planned->path.cost);

  // A moved wall changes the key: the file is not trusted.
  scenes::Scene moved = scene;
  moved.environment[4].pose.translation().x() += 0.01;
  Planner third = std::move(*Planner::make(moved, default_reach(moved), settings));
  EXPECT_EQ(load_roadmap(settings.roadmap_file, roadmap_key(third.model(), third.learn_settings()), 1).note,
            "rebuilt: scene changed");
  // So does a different reach model.
  auto longer = default_reach(scene);
  longer[0].left.r_max += 0.05;
  Planner fourth = std::move(*Planner::make(scene, longer, settings));
  EXPECT_NE(roadmap_key(fourth.model(), fourth.learn_settings()), key);

  // A flipped byte is caught by the checksum.
  {
    std::fstream file(settings.roadmap_file, std::ios::in | std::ios::out | std::ios::binary);
    file.seekp(40);
    file.put('\x5a');
  }
  EXPECT_EQ(load_roadmap(settings.roadmap_file, key, 1).note.rfind("rebuilt: corrupt file", 0), 0u);
}

TEST(Prm, ReplanAvoidsAForbiddenEdge) {
  const auto scene = testing::load_test_scene(testing::narrow_doors_yaml(3), "prm_replan");
  Planner planner = std::move(*Planner::make(scene, default_reach(scene), single_query()));
  auto first = planner.plan(scene.seed);
  ASSERT_TRUE(first && first->found);
  const auto& nodes = first->roadmap_path.nodes;
  Forbidden forbidden;
  forbidden.insert({nodes[0], nodes[1]});
  core::StageContext context;
  auto second = planner.replan(forbidden, scene.seed, context);
  ASSERT_TRUE(second);
  print("replan", *second, context);
  ASSERT_TRUE(second->found) << second->reason;
  {
    const auto& again = second->roadmap_path.nodes;
    for (std::size_t i = 0; i + 1 < again.size(); ++i) {
      EXPECT_FALSE(again[i] == nodes[0] && again[i + 1] == nodes[1]);
    }
    DenseChecker checker(scene);
    EXPECT_EQ(checker.check_path(second->path, scene.planning.resolution), "");
    EXPECT_TRUE(same_configuration(second->path.waypoints.front(), planner.model().start()));
    EXPECT_TRUE(same_configuration(second->path.waypoints.back(), planner.model().goal()));
  }
}

}  // namespace
}  // namespace eugene::planning
