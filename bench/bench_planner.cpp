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
#include <filesystem>
#include <fstream>

#include <benchmark/benchmark.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/base/spaces/SO2StateSpace.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/geometric/planners/prm/LazyPRM.h>
#include <ompl/geometric/planners/prm/PRM.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/util/Console.h>

#include "pipeline/planner.h"
#include "scenes/scene_loader.h"
#include "tests/pipeline/planning_scene_yaml.h"

namespace {

namespace ob = ompl::base;
namespace og = ompl::geometric;
using namespace eugene;

constexpr double kOmplTimeLimit = 20.0;  // [s] per solve

scenes::Scene scene(std::uint64_t seed) {
  const auto dir = std::filesystem::temp_directory_path() / "eugene_bench_planner";
  std::filesystem::create_directories(dir / "motion");
  return *scenes::parse_scene(testing::narrow_doors_yaml(seed), dir / "scene.yaml");
}

void BM_EugeneVisibilityPrm(benchmark::State& state) {
  int found = 0, runs = 0;
  double nodes = 0, edges = 0;
  for (auto _ : state) {
    const scenes::Scene s = scene(static_cast<std::uint64_t>(runs + 1));
    pipeline::PlannerSettings settings;
    settings.learn_until_connected = state.range(0) != 0;
    auto planner = pipeline::Planner::make(s, pipeline::default_reach(s), settings);
    auto outcome = planner->plan();
    found += outcome->found;
    nodes += outcome->roadmap.nodes;
    edges += outcome->roadmap.edges;
    ++runs;
  }
  state.counters["found"] = static_cast<double>(found) / runs;
  state.counters["nodes"] = nodes / runs;
  state.counters["edges"] = edges / runs;
}
BENCHMARK(BM_EugeneVisibilityPrm)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->Iterations(3);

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
      pipeline::PlannerSettings settings;
      settings.learn_until_connected = true;
      auto planner = pipeline::Planner::make(s, pipeline::default_reach(s), settings);
      auto outcome = planner->plan();
      found += outcome->found;
      if (!outcome->found) failed += " " + std::to_string(seed);
      learning.push_back(outcome->timings.learning);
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

// SE(2) for the waiter, R³ and SO(2) for the tray's position and yaw.
struct OmplProblem {
  std::unique_ptr<pipeline::ReducedModel> model;
  og::SimpleSetupPtr setup;
};

pipeline::Configuration to_configuration(const ob::State* state) {
  const auto* compound = state->as<ob::CompoundState>();
  const auto* base = compound->as<ob::SE2StateSpace::StateType>(0);
  const auto* position = compound->as<ob::RealVectorStateSpace::StateType>(1);
  const auto* yaw = compound->as<ob::SO2StateSpace::StateType>(2);
  pipeline::Configuration q;
  q.actors.push_back({base->getX(), base->getY(), base->getYaw()});
  q.object_position = core::Vec3(position->values[0], position->values[1], position->values[2]);
  q.object_rotation = core::Quat(Eigen::AngleAxisd(yaw->value, core::Vec3::UnitZ()));
  return q;
}

OmplProblem ompl_problem(const scenes::Scene& s) {
  OmplProblem problem;
  problem.model = std::make_unique<pipeline::ReducedModel>(
      std::move(*pipeline::ReducedModel::make(s, pipeline::default_reach(s))));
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
  pipeline::ReducedModel* model = problem.model.get();
  problem.setup->setStateValidityChecker(
      [model](const ob::State* state) { return model->valid(to_configuration(state)); });
  problem.setup->getSpaceInformation()->setStateValidityCheckingResolution(s.planning.resolution /
                                                                           space->getMaximumExtent());
  ob::ScopedState<> start(space), goal(space);
  for (auto [state, q] : {std::pair{&start, model->start()}, std::pair{&goal, model->goal()}}) {
    (*state)[0] = q.actors[0].x, (*state)[1] = q.actors[0].y, (*state)[2] = q.actors[0].theta;
    (*state)[3] = q.object_position.x(), (*state)[4] = q.object_position.y(),
    (*state)[5] = q.object_position.z();
    (*state)[6] = pipeline::yaw_of(q.object_rotation);
  }
  problem.setup->setStartAndGoalStates(start, goal);
  return problem;
}

template <class PlannerType>
void BM_Ompl(benchmark::State& state) {
  ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
  int found = 0, runs = 0;
  double nodes = 0;
  for (auto _ : state) {
    state.PauseTiming();
    OmplProblem problem = ompl_problem(scene(1));
    auto planner = std::make_shared<PlannerType>(problem.setup->getSpaceInformation());
    problem.setup->setPlanner(planner);
    state.ResumeTiming();
    found += problem.setup->solve(kOmplTimeLimit) == ob::PlannerStatus::EXACT_SOLUTION;
    ob::PlannerData data(problem.setup->getSpaceInformation());
    planner->getPlannerData(data);
    nodes += data.numVertices();
    ++runs;
  }
  state.counters["found"] = static_cast<double>(found) / runs;
  state.counters["nodes"] = nodes / runs;
}
BENCHMARK(BM_Ompl<og::PRM>)->Name("BM_OmplPRM")->Unit(benchmark::kMillisecond)->Iterations(2);
BENCHMARK(BM_Ompl<og::LazyPRM>)->Name("BM_OmplLazyPRM")->Unit(benchmark::kMillisecond)->Iterations(2);
BENCHMARK(BM_Ompl<og::RRTConnect>)->Name("BM_OmplRRTConnect")->Unit(benchmark::kMillisecond)->Iterations(3);

}  // namespace
