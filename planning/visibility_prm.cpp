#include "planning/visibility_prm.h"

#include <algorithm>
#include <map>

namespace eugene::planning {

std::string LearnSettings::validate() const {
  if (stop_after < 1) return "stop_after must be at least 1";
  if (max_nodes < 2) return "max_nodes must be at least 2";
  if (links_per_component < 1 || query_links_per_component < 1)
    return "links per component must be at least 1";
  if (!(cycle_ratio > 1)) return "cycle_ratio must exceed 1";
  if (other_neighbours < 0) return "other_neighbours must not be negative";
  if (!(between_fraction >= 0 && between_fraction <= 1)) return "between_fraction must be in [0, 1]";
  if (auto reason = sampler.validate(); !reason.empty()) return reason;
  return path.validate();
}

VisibilityPrm::VisibilityPrm(ModelData& data, Roadmap& roadmap, const LearnSettings& settings)
    : data_(data), model_(data.model()), roadmap_(roadmap), settings_(settings) {}

VisibilityPrm::Links VisibilityPrm::find_links(const Configuration& q, int per_component) {
  const auto& nodes = roadmap_.nodes();
  const double radius = model_.object_radius();
  // Nodes nearest first (ties by index), within the longest edge tried:
  // every guard, and the nearest other nodes too, because with one-way edges
  // a route must pass through connectors, not only start or end at them.
  std::vector<std::pair<double, int>> order;
  for (int i = 0; i < static_cast<int>(nodes.size()); ++i) {
    if (largest_chord(nodes[i].q, q) > settings_.path.max_edge_length) continue;
    order.push_back({cost_lower_bound(nodes[i].q, q, settings_.path, radius), i});
  }
  std::sort(order.begin(), order.end());
  std::map<int, std::pair<int, int>> found;  // component → (in, out) links so far
  Links links;
  int others = 0;
  for (const auto& [bound, g] : order) {
    const bool guard = nodes[g].kind == NodeKind::kGuard || nodes[g].kind == NodeKind::kQuery;
    if (!guard && others++ >= settings_.other_neighbours) continue;
    auto& [in, out] = found[roadmap_.weak_component(g)];
    if (in < per_component) {
      if (auto path = LocalPath::steer(nodes[g].q, q, settings_.path, radius);
          path && path->extent() <= 3 * settings_.path.max_edge_length &&
          path_valid(data_, *path, settings_.path.resolution)) {
        links.in.push_back({g, path->cost()});
        ++in;
      }
    }
    if (out < per_component) {
      if (auto path = LocalPath::steer(q, nodes[g].q, settings_.path, radius);
          path && path->extent() <= 3 * settings_.path.max_edge_length &&
          path_valid(data_, *path, settings_.path.resolution)) {
        links.out.push_back({g, path->cost()});
        ++out;
      }
    }
  }
  return links;
}

std::optional<NodeKind> VisibilityPrm::classify(const Links& links) const {
  if (links.in.empty() && links.out.empty()) return NodeKind::kGuard;
  std::vector<int> touched;
  for (const Link& l : links.in) touched.push_back(roadmap_.weak_component(l.node));
  for (const Link& l : links.out) touched.push_back(roadmap_.weak_component(l.node));
  if (std::any_of(touched.begin(), touched.end(), [&](int c) { return c != touched.front(); })) {
    return NodeKind::kConnector;
  }
  // Within one component: kept when g → q → g' is a route the roadmap lacks
  // (distance() finds none within the factor, or none at all).
  for (const Link& in : links.in) {
    for (const Link& out : links.out) {
      if (in.node == out.node) continue;
      const double direct = in.cost + out.cost;
      if (!roadmap_.distance(in.node, out.node, settings_.cycle_ratio * direct)) return NodeKind::kCycle;
    }
  }
  return std::nullopt;
}

int VisibilityPrm::insert(const Configuration& q, NodeKind kind, const Links& links) {
  const int node = roadmap_.add_node(q, kind);
  for (const Link& l : links.in) roadmap_.add_edge(l.node, node, l.cost);
  for (const Link& l : links.out) roadmap_.add_edge(node, l.node, l.cost);
  return node;
}

int VisibilityPrm::add_query(const Configuration& q) {
  return insert(q, NodeKind::kQuery, find_links(q, settings_.query_links_per_component));
}

LearnReport VisibilityPrm::learn(core::Rng& rng, std::optional<Clock::time_point> deadline,
                                 std::optional<std::pair<int, int>> until_reached,
                                 const Forbidden& forbidden) {
  LearnReport report;
  const auto connected = [&] {
    return until_reached && roadmap_.reaches(until_reached->first, until_reached->second, forbidden);
  };
  if (connected()) {
    report.stop = LearnStop::kConnected;
    return report;
  }
  // What the start reaches and what reaches the goal, refreshed when the
  // roadmap has grown, for the samples drawn between them.
  std::vector<int> from_start, to_goal;
  std::size_t sets_at_size = 0;
  const auto draw_between = [&]() -> std::optional<Configuration> {
    if (!until_reached || !(rng.uniform() < settings_.between_fraction)) return std::nullopt;
    if (sets_at_size != roadmap_.nodes().size()) {
      from_start = roadmap_.reachable(until_reached->first, forbidden, true);
      to_goal = roadmap_.reachable(until_reached->second, forbidden, false);
      sets_at_size = roadmap_.nodes().size();
    }
    const Configuration& a = roadmap_.nodes()[from_start[rng.below(from_start.size())]].q;
    // A partner within reach of one or two local paths.
    std::vector<int> near;
    for (int n : to_goal) {
      if (largest_chord(a, roadmap_.nodes()[n].q) <= 2 * settings_.path.max_edge_length) near.push_back(n);
    }
    if (near.empty()) return std::nullopt;
    return sample_between(model_, a, roadmap_.nodes()[near[rng.below(near.size())]].q, rng);
  };
  int useless = 0;
  while (true) {
    if (useless >= settings_.stop_after) {
      report.stop = LearnStop::kUseless;
      break;
    }
    if (static_cast<int>(roadmap_.nodes().size()) >= settings_.max_nodes) {
      report.stop = LearnStop::kMaxNodes;
      break;
    }
    if (deadline && Clock::now() >= *deadline) {
      report.stop = LearnStop::kDeadline;
      break;
    }
    auto q = draw_between();
    if (!q) q = sample_linked(data_, settings_.sampler, rng);
    if (!q) {
      ++report.construction_failures;
      ++useless;
      continue;
    }
    ++report.samples;
    if (data_.collision(*q)) {
      ++report.in_collision;
      continue;
    }
    const Links links = find_links(*q, settings_.links_per_component);
    const auto kind = classify(links);
    if (!kind) {
      ++useless;
      continue;
    }
    insert(*q, *kind, links);
    // A cycle node shortens routes but adds no coverage or connectivity, so
    // it does not restart the count that ends learning.
    useless = *kind == NodeKind::kCycle ? useless + 1 : 0;
    if ((*kind == NodeKind::kConnector || *kind == NodeKind::kCycle) && connected()) {
      report.stop = LearnStop::kConnected;
      break;
    }
  }
  return report;
}

}  // namespace eugene::planning
