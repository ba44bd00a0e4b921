#include "planning/planner.h"

#include <chrono>
#include <limits>

#include "planning/roadmap_file.h"

namespace eugene::planning {
namespace {

using Clock = std::chrono::steady_clock;

const char* stop_name(LearnStop stop) {
  switch (stop) {
    case LearnStop::kUseless:
      return "stop_after useless samples";
    case LearnStop::kMaxNodes:
      return "max_nodes";
    case LearnStop::kDeadline:
      return "time budget";
    case LearnStop::kConnected:
      return "start and goal connected";
  }
  return "?";
}

}  // namespace

std::string PlannerSettings::validate() const {
  if (auto reason = path.validate(); !reason.empty()) return reason;
  if (auto reason = model.validate(); !reason.empty()) return reason;
  if (auto reason = sampler.validate(); !reason.empty()) return reason;
  if (shortcut_rounds < 0) return "shortcut_rounds must not be negative";
  if (learning_rounds < 1) return "learning_rounds must be at least 1";
  return {};
}

std::vector<ReachModel> default_reach(const scenes::Scene& scene) {
  return std::vector<ReachModel>(scene.actors.size(), ReachModel::human_default());
}

struct Planner::Impl {
  std::shared_ptr<const ReducedModel> shared;
  ModelData data;
  const ReducedModel& model;
  PlannerSettings settings;
  LearnSettings learn;
  Roadmap roadmap;
  std::uint64_t key = 0;
  int start_node = -1, goal_node = -1;
  // A roadmap file is trusted for nothing but what it saves: every edge a
  // path of a loaded roadmap uses is steered and checked again, once.
  bool from_file = false;
  Forbidden verified{}, invalid{};

  PlannedPath path_of(const std::vector<int>& nodes) const;
  // The roadmap without the edges that failed re-checking, for saving.
  Roadmap trusted_roadmap() const;
  // A cheaper path over the same ends: random waypoint pairs whose direct
  // local path is valid replace the stretch between them.
  PlannedPath shortcut(PlannedPath path, const Forbidden& forbidden, core::Rng& rng);
  int query_node(VisibilityPrm& prm, const Configuration& q);
  void search(PlanOutcome& outcome, const Forbidden& forbidden, std::uint64_t seed,
              core::StageContext& context);
};

PlannedPath Planner::Impl::path_of(const std::vector<int>& nodes) const {
  PlannedPath path;
  path.nodes = nodes;
  for (int n : nodes) path.waypoints.push_back(roadmap.nodes()[n].q);
  for (std::size_t i = 0; i + 1 < nodes.size(); ++i) {
    // The same deterministic steering that validated the edge.
    auto piece =
        LocalPath::steer(path.waypoints[i], path.waypoints[i + 1], learn.path, model.object_radius());
    if (!piece) return {};  // cannot happen for an edge that was validated with this steering
    path.cost += piece->cost();
    path.pieces.push_back(std::move(*piece));
  }
  return path;
}

Roadmap Planner::Impl::trusted_roadmap() const {
  if (invalid.empty()) return roadmap;
  Roadmap kept;
  for (const Node& node : roadmap.nodes()) kept.add_node(node.q, node.kind);
  for (const Edge& edge : roadmap.edges())
    if (!invalid.contains({edge.from, edge.to})) kept.add_edge(edge.from, edge.to, edge.cost);
  return kept;
}

PlannedPath Planner::Impl::shortcut(PlannedPath path, const Forbidden& forbidden, core::Rng& rng) {
  for (int round = 0; round < settings.shortcut_rounds && path.waypoints.size() > 2; ++round) {
    const std::size_t n = path.waypoints.size();
    const std::size_t i = rng.below(n - 2);
    const std::size_t j = i + 2 + rng.below(n - i - 2);
    if (forbidden.contains({path.nodes[i], path.nodes[j]})) continue;
    double stretch = 0.0;
    for (std::size_t k = i; k < j; ++k) stretch += path.pieces[k].cost();
    auto direct = LocalPath::steer(path.waypoints[i], path.waypoints[j], learn.path, model.object_radius());
    if (!direct || !(direct->cost() < stretch - 1e-9)) continue;
    if (!path_valid(data, *direct, learn.path.resolution)) continue;
    path.cost += direct->cost() - stretch;
    path.waypoints.erase(path.waypoints.begin() + i + 1, path.waypoints.begin() + j);
    path.nodes.erase(path.nodes.begin() + i + 1, path.nodes.begin() + j);
    path.pieces.erase(path.pieces.begin() + i + 1, path.pieces.begin() + j);
    path.pieces[i] = std::move(*direct);
  }
  return path;
}

int Planner::Impl::query_node(VisibilityPrm& prm, const Configuration& q) {
  const auto& nodes = roadmap.nodes();
  for (int i = 0; i < static_cast<int>(nodes.size()); ++i) {
    if (nodes[i].kind == NodeKind::kQuery && same_configuration(nodes[i].q, q)) return i;
  }
  return prm.add_query(q);
}

void Planner::Impl::search(PlanOutcome& outcome, const Forbidden& forbidden, std::uint64_t seed,
                           core::StageContext& context) {
  const auto timer = context.time("path");
  const Configuration& goal = roadmap.nodes()[goal_node].q;
  const auto heuristic = [&](int node) {
    return cost_lower_bound(roadmap.nodes()[node].q, goal, learn.path, model.object_radius());
  };
  std::optional<std::vector<int>> nodes;
  // A loaded roadmap's edges are checked lazily, on the paths found. This ends:
  // a pass that is not clean drops at least one edge of a finite roadmap.
  for (;;) {
    Forbidden avoided = forbidden;
    avoided.insert(invalid.begin(), invalid.end());
    nodes = planning::search(roadmap, start_node, goal_node, avoided, heuristic);
    if (!nodes || !from_file) break;
    bool clean = true;
    for (std::size_t i = 0; i + 1 < nodes->size(); ++i) {
      const std::pair<int, int> edge{(*nodes)[i], (*nodes)[i + 1]};
      if (verified.contains(edge)) continue;
      const Configuration& from = roadmap.nodes()[edge.first].q;
      const Configuration& to = roadmap.nodes()[edge.second].q;
      auto piece = LocalPath::steer(from, to, learn.path, model.object_radius());
      // path_valid samples the interior; the ends are the file's nodes, checked here.
      const auto free = [&](const Configuration& q) { return data.valid(q); };
      if (piece && free(from) && free(to) && path_valid(data, *piece, learn.path.resolution)) {
        verified.insert(edge);
      } else {
        invalid.insert(edge);
        clean = false;
      }
    }
    if (clean) break;
  }
  outcome.roadmap = roadmap.stats();
  if (!nodes) {
    outcome.found = false;
    // Where the search got stuck tells a user which end to look at.
    const auto from_start = roadmap.reachable(start_node, forbidden, true).size();
    const auto to_goal = roadmap.reachable(goal_node, forbidden, false).size();
    outcome.reason = "no path: the goal is not reachable from the start on the roadmap (" +
                     std::to_string(outcome.roadmap.nodes) + " nodes, " +
                     std::to_string(outcome.roadmap.edges) + " edges" +
                     (forbidden.empty() ? "" : ", " + std::to_string(forbidden.size()) + " forbidden") +
                     "; the start reaches " + std::to_string(from_start) + " nodes, " +
                     std::to_string(to_goal) + " reach the goal)";
    return;
  }
  outcome.found = true;
  outcome.reason.clear();
  outcome.roadmap_path = path_of(*nodes);
  core::Rng rng = core::Rng::stream(seed, "shortcut", static_cast<int>(forbidden.size()));
  outcome.path = shortcut(outcome.roadmap_path, forbidden, rng);
}

Planner::Planner(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
Planner::Planner(Planner&&) noexcept = default;
Planner& Planner::operator=(Planner&&) noexcept = default;
Planner::~Planner() = default;

core::Result<Planner> Planner::make(std::shared_ptr<const ReducedModel> model,
                                    const PlannerSettings& settings) {
  const scenes::Scene& scene = model->scene();
  // The model was built with its own settings; a planner told otherwise
  // would report figures for a model it does not use.
  if (settings.model.collision_margin != model->settings().collision_margin ||
      settings.model.max_tilt != model->settings().max_tilt)
    return core::fail(core::ErrorCode::kInternal,
                      "planner settings: model settings differ from the model's own");
  PlannerSettings s = settings;
  s.path.resolution = scene.planning.resolution;
  if (auto reason = s.validate(); !reason.empty()) {
    return core::fail(core::ErrorCode::kBadInput, "planner settings: " + reason);
  }
  LearnSettings learn;
  learn.stop_after = scene.planning.stop_after;
  learn.max_nodes = scene.planning.max_nodes;
  learn.links_per_component = s.links_per_component;
  learn.query_links_per_component = s.query_links_per_component;
  learn.cycle_ratio = s.cycle_ratio;
  learn.sampler = s.sampler;
  learn.path = s.path;
  if (auto reason = learn.validate(); !reason.empty()) {
    return core::fail(core::ErrorCode::kBadInput, "planning: " + reason, scene.file.string());
  }
  if (!(scene.planning.time_budget > 0)) {
    return core::fail(core::ErrorCode::kBadInput, "planning: time_budget must be positive",
                      scene.file.string());
  }
  learn.path.object_carriers = model->carriers();
  auto data = ModelData::make(*model);
  if (!data) return std::unexpected(data.error());
  const ReducedModel& constant = *model;
  auto impl =
      std::make_unique<Impl>(Impl{std::move(model), std::move(*data), constant, s, learn, {}, 0, -1, -1});
  impl->key = roadmap_key(impl->model, impl->learn);
  return Planner(std::move(impl));
}

core::Result<Planner> Planner::make(const scenes::Scene& scene, std::vector<ReachModel> reach,
                                    const PlannerSettings& settings) {
  auto model = ReducedModel::make(scene, std::move(reach), settings.model);
  if (!model) return std::unexpected(model.error());
  return make(std::move(*model), settings);
}

core::Result<PlanOutcome> Planner::plan(std::uint64_t seed) {
  core::StageContext discarded;
  return plan(seed, discarded);
}

core::Result<PlanOutcome> Planner::replan(const Forbidden& forbidden, std::uint64_t seed) {
  core::StageContext discarded;
  return replan(forbidden, seed, discarded);
}

core::Result<PlanOutcome> Planner::plan(std::uint64_t seed, core::StageContext& context) {
  Impl& m = *impl_;
  PlanOutcome outcome;
  const auto t0 = Clock::now();
  const auto deadline = t0 + std::chrono::duration_cast<Clock::duration>(
                                 std::chrono::duration<double>(m.model.scene().planning.time_budget));

  const scenes::Scene& scene = m.model.scene();
  const Configuration start = m.model.start(), goal = m.model.goal();
  for (const auto& [label, q] : {std::pair{"start", &start}, std::pair{"goal", &goal}}) {
    if (auto broken = m.model.link_break(*q)) {
      outcome.reason = std::string("no path: the ") + label + " breaks the link: " + broken->describe(scene);
      return outcome;
    }
    if (auto contact = m.data.collision(*q)) {
      outcome.reason = std::string("no path: at the ") + label + " '" + contact->first + "' is within " +
                       std::to_string(m.model.settings().collision_margin) + " m of '" + contact->second +
                       "'";
      return outcome;
    }
  }

  std::optional<core::StageContext::ScopedTimer> timer(context.time("roadmap_load"));
  bool loaded = false;
  if (!m.settings.roadmap_file.empty()) {
    LoadedRoadmap file = load_roadmap(m.settings.roadmap_file, m.key, m.model.actor_count());
    loaded = file.roadmap.has_value();
    m.from_file = loaded;
    if (loaded) m.roadmap = std::move(*file.roadmap);
    outcome.roadmap_note = loaded ? "loaded" : file.note;
  } else {
    outcome.roadmap_note = "learnt";
  }
  timer.reset();
  timer.emplace(context.time("roadmap_learning"));

  VisibilityPrm prm(m.data, m.roadmap, m.learn);
  const int nodes_before = static_cast<int>(m.roadmap.nodes().size());
  m.start_node = m.query_node(prm, start);
  m.goal_node = m.query_node(prm, goal);
  const auto reachable = [&] { return m.roadmap.reaches(m.start_node, m.goal_node); };
  if (!loaded || !reachable()) {
    std::optional<std::pair<int, int>> until;
    if (m.settings.learn_until_connected) until = std::pair{m.start_node, m.goal_node};
    // Visibility stops at coverage of the undirected kind; while start and
    // goal share a component without a forward-only route between them,
    // learning resumes (cycle nodes add such routes): for a reusable roadmap
    // `learning_rounds` times, for a single query while passes add nodes,
    // within the time budget.
    for (int round = 0; m.settings.learn_until_connected || round < m.settings.learning_rounds; ++round) {
      const auto stream = static_cast<int>((nodes_before + 7919LL * round) % std::numeric_limits<int>::max());
      core::Rng rng = core::Rng::stream(seed, "plan", stream);
      const std::size_t nodes_at_round = m.roadmap.nodes().size();
      const LearnReport report = prm.learn(rng, deadline, until);
      outcome.learning.samples += report.samples;
      outcome.learning.in_collision += report.in_collision;
      outcome.learning.construction_failures += report.construction_failures;
      outcome.learning.stop = report.stop;
      if (report.stop != LearnStop::kUseless || reachable()) break;
      if (m.roadmap.weak_component(m.start_node) != m.roadmap.weak_component(m.goal_node)) break;
      // A pass that adds nothing ends it too, however long the budget.
      if (m.roadmap.nodes().size() == nodes_at_round) break;
    }
  }
  timer.reset();

  m.search(outcome, {}, seed, context);
  if (!outcome.found)
    outcome.reason += "; learning stopped at " + std::string(stop_name(outcome.learning.stop));
  if (!m.invalid.empty()) {
    outcome.roadmap_note += "; " + std::to_string(m.invalid.size()) +
                            " of its edges failed re-checking (collision or link) and were dropped";
  }
  if (!m.settings.roadmap_file.empty()) {
    if (auto saved = save_roadmap(m.settings.roadmap_file, m.trusted_roadmap(), m.key); !saved) {
      return std::unexpected(saved.error());
    }
  }
  return outcome;
}

core::Result<PlanOutcome> Planner::replan(const Forbidden& forbidden, std::uint64_t seed,
                                          core::StageContext& context) {
  Impl& m = *impl_;
  if (m.start_node < 0) return core::fail(core::ErrorCode::kInternal, "replan before plan");
  PlanOutcome outcome;
  outcome.roadmap_note = "reused";
  std::optional<core::StageContext::ScopedTimer> timer(context.time("roadmap_learning"));
  const auto t0 = Clock::now();
  if (!m.roadmap.reaches(m.start_node, m.goal_node, forbidden)) {
    // Learning resumes until a route avoiding the forbidden edges exists
    // (or a stop criterion), within a fresh time budget.
    const auto deadline = t0 + std::chrono::duration_cast<Clock::duration>(
                                   std::chrono::duration<double>(m.model.scene().planning.time_budget));
    VisibilityPrm prm(m.data, m.roadmap, m.learn);
    core::Rng rng = core::Rng::stream(seed, "replan", static_cast<int>(m.roadmap.nodes().size()));
    outcome.learning = prm.learn(rng, deadline, std::pair{m.start_node, m.goal_node}, forbidden);
  }
  timer.reset();
  m.search(outcome, forbidden, seed, context);
  if (!outcome.found)
    outcome.reason += "; learning stopped at " + std::string(stop_name(outcome.learning.stop));
  return outcome;
}

const Roadmap& Planner::roadmap() const { return impl_->roadmap; }
const ReducedModel& Planner::model() const { return impl_->model; }
ModelData& Planner::data() { return impl_->data; }
const LearnSettings& Planner::learn_settings() const { return impl_->learn; }

}  // namespace eugene::planning
