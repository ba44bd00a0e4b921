// The planning core against OMPL 1.5.2 peers on the same collision checker
// (ReducedModel: FCL cylinders and object parts + the reach link), in a
// three-room scene with 0.8 m doors (the one of tests/pipeline/planning_scenes.h)
// and a tray kept horizontal.
//
// Not like for like, by design of the peers: OMPL's PRM, LazyPRM and
// RRTConnect use straight lines in SE(2) × R³ × SO(2) (the actor may slide
// sideways or walk backwards, graphs are undirected) and uniform sampling
// (the link is found by rejection), while Eugene's Visibility PRM uses
// forward-only Bézier curves, directed edges and samples linked by
// construction. Counters: found (fraction of runs), nodes, edges.

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>

#include <benchmark/benchmark.h>
#ifdef EUGENE_WITH_OMPL
#include <ompl/base/ScopedState.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/base/spaces/SO2StateSpace.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/geometric/planners/prm/LazyPRM.h>
#include <ompl/geometric/planners/prm/PRM.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/util/Console.h>
#endif

#include "bench/furniture.h"
#include "planning/planner.h"
#include "scenes/scene_loader.h"
#include "tests/planning/planning_scene_yaml.h"

namespace {

#ifdef EUGENE_WITH_OMPL
namespace ob = ompl::base;
namespace og = ompl::geometric;
#endif
using namespace eugene;

constexpr double kOmplTimeLimit = 20.0;  // [s] per solve

scenes::Scene scene(std::uint64_t seed) {
  const auto dir = std::filesystem::temp_directory_path() / "eugene_bench_planner";
  std::filesystem::create_directories(dir / "motion");
  return *scenes::parse_scene(testing::narrow_doors_yaml(seed), dir / "scene.yaml");
}

// Learning on seeds 1, 2, ...: to the Visibility PRM stop rule (a reusable
// roadmap, arg 0) or until start and goal are connected (arg 1).
template <class MakeScene>
void learning(benchmark::State& state, MakeScene make_scene) {
  int found = 0, runs = 0;
  double nodes = 0, edges = 0, samples = 0;
  for (auto _ : state) {
    const scenes::Scene s = make_scene(static_cast<std::uint64_t>(runs + 1));
    planning::PlannerSettings settings;
    settings.learn_until_connected = state.range(0) != 0;
    auto planner = planning::Planner::make(s, planning::default_reach(s), settings);
    auto outcome = planner->plan(s.seed);
    found += outcome->found;
    nodes += outcome->roadmap.nodes;
    edges += outcome->roadmap.edges;
    samples += outcome->learning.samples;
    ++runs;
  }
  state.counters["found"] = static_cast<double>(found) / runs;
  state.counters["nodes"] = nodes / runs;
  state.counters["edges"] = edges / runs;
  state.counters["samples"] = samples / runs;
}

void BM_EugeneVisibilityPrm(benchmark::State& state) { learning(state, scene); }
BENCHMARK(BM_EugeneVisibilityPrm)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->Iterations(3);

// A furnished flat of 10 × 7 m: a living room (west), a kitchen (north-east)
// and a bedroom (south-east), each east room entered from the living room by
// a 0.9 m door; walls are boxes, the 16 pieces of furniture meshes of ~25k
// triangles in all. A waiter carries a tray kept horizontal between rooms.
struct Task {
  const char* name;
  double start[3], goal[3];  // waiter (x [m], y [m], heading [deg]); the tray is held 0.4 m ahead at 1 m
};
constexpr Task kTasks[] = {
    {"kitchen_to_bedroom", {2.2, 2.0, 180}, {2.4, -1.4, 0}},
    {"bedroom_to_kitchen", {2.4, -1.4, 180}, {2.2, 2.0, 0}},
    {"living_to_bedroom", {-3.5, -1.6, 0}, {2.4, -1.4, 0}},
    {"bedroom_to_living", {2.4, -1.4, 180}, {-3.5, 1.6, 180}},
    {"kitchen_to_living", {2.2, 2.0, 180}, {-3.5, -1.6, 180}},
    {"living_to_kitchen", {-3.5, 1.6, 0}, {2.2, 2.0, 0}},
};

std::string apartment_yaml(const Task& task, int stop_after) {
  const auto pose = [](const double p[3]) {
    return "[" + std::to_string(p[0]) + ", " + std::to_string(p[1]) + ", " + std::to_string(p[2]) + "]";
  };
  const auto tray = [](const double p[3]) {
    const double heading = p[2] * core::kPi / 180;
    return "{position: [" + std::to_string(p[0] + 0.4 * std::cos(heading)) + ", " +
           std::to_string(p[1] + 0.4 * std::sin(heading)) + ", 1.0], rpy: [0, 0, " + std::to_string(p[2]) +
           "]}";
  };
  return "format: eugene-scene/1\n"
         "name: apartment\n"
         "seed: 1\n"
         "environment:\n"
         "  - {name: outer_south, box: {size: [10.2, 0.1, 2.5]}, pose: {position: [0, -3.55, 1.25]}}\n"
         "  - {name: outer_north, box: {size: [10.2, 0.1, 2.5]}, pose: {position: [0, 3.55, 1.25]}}\n"
         "  - {name: outer_west, box: {size: [0.1, 7.2, 2.5]}, pose: {position: [-5.05, 0, 1.25]}}\n"
         "  - {name: outer_east, box: {size: [0.1, 7.2, 2.5]}, pose: {position: [5.05, 0, 1.25]}}\n"
         // x = 0: doors at y in [1.3, 2.2] (kitchen) and [-2.2, -1.3] (bedroom).
         "  - {name: inner_north, box: {size: [0.1, 1.3, 2.5]}, pose: {position: [0, 2.85, 1.25]}}\n"
         "  - {name: inner_middle, box: {size: [0.1, 2.6, 2.5]}, pose: {position: [0, 0, 1.25]}}\n"
         "  - {name: inner_south, box: {size: [0.1, 1.3, 2.5]}, pose: {position: [0, -2.85, 1.25]}}\n"
         "  - {name: kitchen_bedroom, box: {size: [5.0, 0.1, 2.5]}, pose: {position: [2.5, 0, 1.25]}}\n"
         "actors:\n"
         "  - {name: waiter, motion_library: motion, radius: 0.3, height: 1.75, start: " +
         pose(task.start) + ", goal: " + pose(task.goal) +
         "}\n"
         "object:\n"
         "  name: tray\n"
         "  parts:\n"
         "    - {name: board, box: {size: [0.4, 0.3, 0.02]}}\n"
         "  start: " +
         tray(task.start) + "\n  goal: " + tray(task.goal) +
         "\n"
         "  constraints: [keep_horizontal]\n"
         "  grasps:\n"
         "    - {actor: waiter, hand: left, frame: {position: [-0.1, 0.15, 0]}}\n"
         "    - {actor: waiter, hand: right, frame: {position: [-0.1, -0.15, 0]}}\n"
         "planning:\n"
         "  stop_after: " +
         std::to_string(stop_after) +
         "\n"
         "  time_budget: 60\n"
         "  resolution: 0.02\n";
}

// The furniture: (kind of bench/furniture.h, x, y, yaw) per piece.
std::vector<scenes::Body> apartment_furniture(double detail) {
  struct Piece {
    int kind;
    double x, y, yaw;
  };
  constexpr double kHalf = core::kPi / 2;
  constexpr Piece kPieces[] = {// living room
                               {1, -4.75, 1.5, kHalf},
                               {1, -2.5, 3.25, 0.0},
                               {0, -3.0, 0.0, 0.0},
                               {2, -3.0, 0.8, 0.0},
                               {2, -3.0, -0.8, core::kPi},
                               {3, -4.6, -3.1, 0.0},
                               {3, -0.5, 3.1, 0.0},
                               {1, -2.0, -3.25, core::kPi},
                               // kitchen
                               {1, 4.75, 2.2, -kHalf},
                               {0, 4.0, 0.8, 0.0},
                               {2, 3.4, 0.8, kHalf},
                               {3, 0.5, 3.1, 0.0},
                               // bedroom
                               {0, 3.8, -2.7, 0.0},
                               {1, 1.5, -3.25, core::kPi},
                               {2, 1.6, -0.5, 0.0},
                               {3, 4.6, -0.4, 0.0}};
  core::Rng rng = core::Rng::stream(1, "bench-apartment");
  std::vector<scenes::Body> bodies;
  for (const Piece& piece : kPieces) {
    core::Transform pose(Eigen::AngleAxisd(piece.yaw, core::Vec3::UnitZ()));
    pose.translation() = core::Vec3(piece.x, piece.y, 0.0);
    bodies.push_back(
        {"piece" + std::to_string(bodies.size()), bench::furniture(piece.kind, pose, detail, rng)});
  }
  return bodies;
}

std::size_t triangle_count(const std::vector<scenes::Body>& bodies) {
  std::size_t count = 0;
  for (const auto& b : bodies) count += std::get<scenes::TriangleMesh>(b.shape).triangles.size();
  return count;
}

constexpr std::size_t kApartmentTriangles = 25000;

const std::vector<scenes::Body>& furniture_of_25k_triangles() {
  static const std::vector<scenes::Body> bodies = [] {
    double best = 1.0;
    std::size_t best_error = SIZE_MAX;
    for (double detail = 1.0; detail <= 12.0; detail += 0.125) {
      const std::size_t n = triangle_count(apartment_furniture(detail));
      const std::size_t error = n > kApartmentTriangles ? n - kApartmentTriangles : kApartmentTriangles - n;
      if (error < best_error) best_error = error, best = detail;
    }
    return apartment_furniture(best);
  }();
  return bodies;
}

scenes::Scene apartment(const Task& task, int stop_after = 60) {
  const auto dir = std::filesystem::temp_directory_path() / "eugene_bench_apartment";
  std::filesystem::create_directories(dir / "motion");
  auto s = scenes::parse_scene(apartment_yaml(task, stop_after), dir / "scene.yaml");
  if (!s) std::abort();
  for (const auto& body : furniture_of_25k_triangles()) s->environment.push_back(body);
  return *s;
}

// Learning the apartment's roadmap for its first task, as learning() says.
void BM_EugeneApartmentLearning(benchmark::State& state) {
  furniture_of_25k_triangles();  // built before timing
  learning(state, [](std::uint64_t seed) {
    scenes::Scene s = apartment(kTasks[0]);
    s.seed = seed;
    return s;
  });
  state.SetLabel(std::to_string(triangle_count(furniture_of_25k_triangles())) + " mesh triangles");
}
BENCHMARK(BM_EugeneApartmentLearning)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->Iterations(3);

// Queries on a roadmap learnt once (stop rule) and loaded from its file, the
// use `eugene animate --roadmap` makes of it: each of the six tasks linked,
// searched (A*) and shortcut, timed without the file's reading and writing.
void BM_EugeneApartmentQuery(benchmark::State& state) {
  const auto dir = std::filesystem::temp_directory_path() / "eugene_bench_apartment";
  const auto learnt = dir / "learnt.roadmap", file = dir / "query.roadmap";
  {
    planning::PlannerSettings settings;
    settings.roadmap_file = learnt;
    std::filesystem::remove(learnt);
    const scenes::Scene s = apartment(kTasks[0]);
    auto planner = planning::Planner::make(s, planning::default_reach(s), settings);
    if (!planner || !planner->plan(s.seed)) std::abort();
  }
  std::vector<double> seconds;
  int found = 0, queries = 0;
  for (auto _ : state) {
    const Task& task = kTasks[queries % std::size(kTasks)];
    scenes::Scene s = apartment(task);
    s.seed = static_cast<std::uint64_t>(queries + 1);
    planning::PlannerSettings settings;
    settings.roadmap_file = file;
    settings.learn_until_connected = true;
    std::filesystem::copy_file(learnt, file, std::filesystem::copy_options::overwrite_existing);
    auto planner = planning::Planner::make(s, planning::default_reach(s), settings);
    core::StageContext context;
    auto outcome = planner->plan(s.seed, context);
    seconds.push_back(context.seconds("roadmap_learning") + context.seconds("path"));
    state.SetIterationTime(seconds.back());
    found += outcome->found && outcome->roadmap_note == "loaded";
    ++queries;
  }
  std::sort(seconds.begin(), seconds.end());
  state.counters["found"] = static_cast<double>(found) / queries;
  state.counters["median_ms"] = 1e3 * seconds[seconds.size() / 2];
  state.counters["p99_ms"] = 1e3 * seconds[std::min(seconds.size() - 1, seconds.size() * 99 / 100)];
}
BENCHMARK(BM_EugeneApartmentQuery)->UseManualTime()->Unit(benchmark::kMillisecond)->Iterations(120);

// The success figure: one query per seed (learning until the goal is
// reachable) on seeds 1..N within the scene's time budget; counters give how
// many found a path and the learning time's median, p99 and largest.
void BM_EugeneNarrowDoorsSeeds(benchmark::State& state) {
  const int seeds = static_cast<int>(state.range(0));
  std::vector<double> learning, nodes;
  int found = 0;
  std::string failed;
  for (auto _ : state) {
    learning.clear(), nodes.clear(), found = 0, failed.clear();
    for (int seed = 1; seed <= seeds; ++seed) {
      const scenes::Scene s = scene(static_cast<std::uint64_t>(seed));
      planning::PlannerSettings settings;
      settings.learn_until_connected = true;
      auto planner = planning::Planner::make(s, planning::default_reach(s), settings);
      core::StageContext context;
      auto outcome = planner->plan(s.seed, context);
      found += outcome->found;
      if (!outcome->found) failed += " " + std::to_string(seed);
      learning.push_back(context.seconds("roadmap_learning"));
      nodes.push_back(outcome->roadmap.nodes);
    }
  }
  std::sort(learning.begin(), learning.end());
  std::sort(nodes.begin(), nodes.end());
  const auto quantile = [](const std::vector<double>& v, double p) {
    return v[std::min(v.size() - 1, static_cast<std::size_t>(p * static_cast<double>(v.size())))];
  };
  state.counters["found"] = found;
  state.counters["seeds"] = seeds;
  state.counters["learn_median_s"] = quantile(learning, 0.5);
  state.counters["learn_p99_s"] = quantile(learning, 0.99);
  state.counters["learn_max_s"] = learning.back();
  state.counters["nodes_median"] = quantile(nodes, 0.5);
  if (!failed.empty()) state.SetLabel("no path for seeds" + failed);
}
BENCHMARK(BM_EugeneNarrowDoorsSeeds)->Arg(100)->Unit(benchmark::kSecond)->Iterations(1);

#ifdef EUGENE_WITH_OMPL
// SE(2) for the waiter, R³ and SO(2) for the tray's position and yaw.
struct OmplProblem {
  std::shared_ptr<const planning::ReducedModel> model;
  std::unique_ptr<planning::ModelData> data;
  og::SimpleSetupPtr setup;
};

planning::Configuration to_configuration(const ob::State* state) {
  const auto* compound = state->as<ob::CompoundState>();
  const auto* base = compound->as<ob::SE2StateSpace::StateType>(0);
  const auto* position = compound->as<ob::RealVectorStateSpace::StateType>(1);
  const auto* yaw = compound->as<ob::SO2StateSpace::StateType>(2);
  planning::Configuration q;
  q.actors.push_back({base->getX(), base->getY(), base->getYaw()});
  q.object_position = core::Vec3(position->values[0], position->values[1], position->values[2]);
  q.object_rotation = core::Quat(Eigen::AngleAxisd(yaw->value, core::Vec3::UnitZ()));
  return q;
}

OmplProblem ompl_problem(const scenes::Scene& s) {
  OmplProblem problem;
  problem.model = std::move(*planning::ReducedModel::make(s, planning::default_reach(s)));
  problem.data = std::make_unique<planning::ModelData>(std::move(*planning::ModelData::make(*problem.model)));
  auto se2 = std::make_shared<ob::SE2StateSpace>();
  ob::RealVectorBounds floor(2);
  floor.setLow(0, problem.model->bounds_min().x()), floor.setHigh(0, problem.model->bounds_max().x());
  floor.setLow(1, problem.model->bounds_min().y()), floor.setHigh(1, problem.model->bounds_max().y());
  se2->setBounds(floor);
  auto r3 = std::make_shared<ob::RealVectorStateSpace>(3);
  ob::RealVectorBounds box(3);
  for (int i = 0; i < 2; ++i) box.setLow(i, floor.low[i]), box.setHigh(i, floor.high[i]);
  box.setLow(2, 0.8), box.setHigh(2, 1.6);
  r3->setBounds(box);
  auto space = std::make_shared<ob::CompoundStateSpace>();
  space->addSubspace(se2, 1.0);
  space->addSubspace(r3, 1.0);
  space->addSubspace(std::make_shared<ob::SO2StateSpace>(), problem.model->object_radius());
  problem.setup = std::make_shared<og::SimpleSetup>(space);
  const planning::ReducedModel* model = problem.model.get();
  planning::ModelData* data = problem.data.get();
  problem.setup->setStateValidityChecker(
      [data](const ob::State* state) { return data->valid(to_configuration(state)); });
  problem.setup->getSpaceInformation()->setStateValidityCheckingResolution(s.planning.resolution /
                                                                           space->getMaximumExtent());
  ob::ScopedState<> start(space), goal(space);
  for (auto [state, q] : {std::pair{&start, model->start()}, std::pair{&goal, model->goal()}}) {
    (*state)[0] = q.actors[0].x, (*state)[1] = q.actors[0].y, (*state)[2] = q.actors[0].theta;
    (*state)[3] = q.object_position.x(), (*state)[4] = q.object_position.y(),
    (*state)[5] = q.object_position.z();
    (*state)[6] = planning::yaw_of(q.object_rotation);
  }
  // A heading of 180° read from the scene may lie a rounding error above
  // OMPL's [-pi, pi) range.
  space->enforceBounds(start.get());
  space->enforceBounds(goal.get());
  problem.setup->setStartAndGoalStates(start, goal);
  return problem;
}

template <class PlannerType>
void BM_Ompl(benchmark::State& state) {
  ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
  int found = 0, runs = 0;
  double nodes = 0;
  std::vector<double> seconds;
  for (auto _ : state) {
    state.PauseTiming();
    // Narrow doors (arg 0), or the apartment's tasks in turn (arg 1).
    OmplProblem problem =
        ompl_problem(state.range(0) == 0 ? scene(1) : apartment(kTasks[runs % std::size(kTasks)]));
    auto planner = std::make_shared<PlannerType>(problem.setup->getSpaceInformation());
    problem.setup->setPlanner(planner);
    state.ResumeTiming();
    const auto t0 = std::chrono::steady_clock::now();
    found += problem.setup->solve(kOmplTimeLimit) == ob::PlannerStatus::EXACT_SOLUTION;
    seconds.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    ob::PlannerData data(problem.setup->getSpaceInformation());
    planner->getPlannerData(data);
    nodes += data.numVertices();
    ++runs;
  }
  std::sort(seconds.begin(), seconds.end());
  state.counters["found"] = static_cast<double>(found) / runs;
  state.counters["nodes"] = nodes / runs;
  state.counters["median_ms"] = 1e3 * seconds[seconds.size() / 2];
  state.counters["p99_ms"] = 1e3 * seconds[std::min(seconds.size() - 1, seconds.size() * 99 / 100)];
}
BENCHMARK(BM_Ompl<og::PRM>)->Name("BM_OmplPRM")->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->Iterations(6);
BENCHMARK(BM_Ompl<og::LazyPRM>)
    ->Name("BM_OmplLazyPRM")
    ->Arg(0)
    ->Arg(1)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(2);
BENCHMARK(BM_Ompl<og::RRTConnect>)
    ->Name("BM_OmplRRTConnect")
    ->Arg(0)
    ->Arg(1)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(60);
#endif

}  // namespace
