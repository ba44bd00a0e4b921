#include "planning/roadmap.h"

#include <algorithm>
#include <limits>
#include <queue>
#include <tuple>

namespace eugene::planning {

int Roadmap::add_node(Configuration q, NodeKind kind) {
  nodes_.push_back(Node{std::move(q), kind});
  out_.emplace_back();
  in_.emplace_back();
  weak_parent_.push_back(static_cast<int>(nodes_.size()) - 1);
  components_stale_ = true;
  return static_cast<int>(nodes_.size()) - 1;
}

bool Roadmap::add_edge(int from, int to, double cost) {
  if (from == to || has_edge(from, to)) return false;
  const int index = static_cast<int>(edges_.size());
  edges_.push_back(Edge{from, to, cost});
  out_[from].push_back(index);
  in_[to].push_back(index);
  // The smaller root wins, so representatives do not depend on edge order.
  const int a = weak_component(from), b = weak_component(to);
  if (a != b) weak_parent_[std::max(a, b)] = std::min(a, b);
  components_stale_ = true;
  return true;
}

int Roadmap::weak_component(int node) const {
  int root = node;
  while (weak_parent_[root] != root) root = weak_parent_[root];
  while (weak_parent_[node] != root) {
    const int next = weak_parent_[node];
    weak_parent_[node] = root;
    node = next;
  }
  return root;
}

bool Roadmap::reaches(int from, int to, const std::set<std::pair<int, int>>& forbidden) const {
  std::vector<char> seen(nodes_.size(), 0);
  std::vector<int> todo{from};
  seen[from] = 1;
  while (!todo.empty()) {
    const int node = todo.back();
    todo.pop_back();
    if (node == to) return true;
    for (int e : out_[node]) {
      const int next = edges_[e].to;
      if (!seen[next] && !forbidden.contains({node, next})) seen[next] = 1, todo.push_back(next);
    }
  }
  return false;
}

std::vector<int> Roadmap::reachable(int node, const Forbidden& forbidden, bool forward) const {
  std::vector<char> seen(nodes_.size(), 0);
  std::vector<int> todo{node};
  seen[node] = 1;
  while (!todo.empty()) {
    const int n = todo.back();
    todo.pop_back();
    for (int e : forward ? out_[n] : in_[n]) {
      const Edge& edge = edges_[e];
      if (forbidden.contains({edge.from, edge.to})) continue;
      const int next = forward ? edge.to : edge.from;
      if (!seen[next]) seen[next] = 1, todo.push_back(next);
    }
  }
  std::vector<int> nodes;
  for (int i = 0; i < static_cast<int>(seen.size()); ++i)
    if (seen[i]) nodes.push_back(i);
  return nodes;
}

bool Roadmap::has_edge(int from, int to) const {
  return std::any_of(out_[from].begin(), out_[from].end(), [&](int e) { return edges_[e].to == to; });
}

// Kosaraju, iteratively: finishing order on the graph, then components on
// the reversed graph in reverse finishing order. Component numbers follow the
// smallest-index order of the passes, so they are deterministic.
void Roadmap::update_components() const {
  const int n = static_cast<int>(nodes_.size());
  std::vector<int> order;
  order.reserve(n);
  std::vector<char> seen(n, 0);
  std::vector<std::pair<int, std::size_t>> stack;
  for (int root = 0; root < n; ++root) {
    if (seen[root]) continue;
    seen[root] = 1;
    stack.push_back({root, 0});
    while (!stack.empty()) {
      auto& [node, next] = stack.back();
      if (next < out_[node].size()) {
        const int to = edges_[out_[node][next++]].to;
        if (!seen[to]) seen[to] = 1, stack.push_back({to, 0});
      } else {
        order.push_back(node);
        stack.pop_back();
      }
    }
  }
  component_.assign(n, -1);
  component_count_ = 0;
  std::vector<int> todo;
  for (auto it = order.rbegin(); it != order.rend(); ++it) {
    if (component_[*it] >= 0) continue;
    component_[*it] = component_count_;
    todo.push_back(*it);
    while (!todo.empty()) {
      const int node = todo.back();
      todo.pop_back();
      for (int e : in_[node]) {
        const int from = edges_[e].from;
        if (component_[from] < 0) component_[from] = component_count_, todo.push_back(from);
      }
    }
    ++component_count_;
  }
  components_stale_ = false;
}

const std::vector<int>& Roadmap::components() const {
  if (components_stale_) update_components();
  return component_;
}

int Roadmap::component_count() const {
  if (components_stale_) update_components();
  return component_count_;
}

std::optional<double> Roadmap::distance(int from, int to, double limit) const {
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> open;
  std::vector<double> best(nodes_.size(), std::numeric_limits<double>::infinity());
  best[from] = 0.0;
  open.push({0.0, from});
  while (!open.empty()) {
    const auto [d, node] = open.top();
    open.pop();
    if (d > limit) return std::nullopt;
    if (node == to) return d;
    if (d > best[node]) continue;
    for (int e : out_[node]) {
      const double next = d + edges_[e].cost;
      if (next < best[edges_[e].to]) best[edges_[e].to] = next, open.push({next, edges_[e].to});
    }
  }
  return std::nullopt;
}

RoadmapStats Roadmap::stats() const {
  RoadmapStats s;
  s.nodes = static_cast<int>(nodes_.size());
  s.edges = static_cast<int>(edges_.size());
  for (const Node& node : nodes_) {
    switch (node.kind) {
      case NodeKind::kGuard:
        ++s.guards;
        break;
      case NodeKind::kConnector:
        ++s.connectors;
        break;
      case NodeKind::kQuery:
        ++s.queries;
        break;
      case NodeKind::kCycle:
        ++s.cycles;
        break;
    }
  }
  for (int i = 0; i < s.nodes; ++i) s.components += weak_component(i) == i;
  s.strong_components = component_count();
  return s;
}

bool same_configuration(const Configuration& a, const Configuration& b) {
  if (a.actors.size() != b.actors.size()) return false;
  for (std::size_t i = 0; i < a.actors.size(); ++i) {
    if (a.actors[i].x != b.actors[i].x || a.actors[i].y != b.actors[i].y ||
        a.actors[i].theta != b.actors[i].theta) {
      return false;
    }
  }
  return a.object_position == b.object_position && a.object_rotation.coeffs() == b.object_rotation.coeffs();
}

bool Roadmap::operator==(const Roadmap& other) const {
  if (nodes_.size() != other.nodes_.size() || edges_.size() != other.edges_.size()) return false;
  for (std::size_t i = 0; i < nodes_.size(); ++i) {
    if (nodes_[i].kind != other.nodes_[i].kind || !same_configuration(nodes_[i].q, other.nodes_[i].q))
      return false;
  }
  for (std::size_t i = 0; i < edges_.size(); ++i) {
    const Edge &a = edges_[i], &b = other.edges_[i];
    if (a.from != b.from || a.to != b.to || a.cost != b.cost) return false;
  }
  return true;
}

std::optional<std::vector<int>> search(const Roadmap& roadmap, int start, int goal,
                                       const Forbidden& forbidden,
                                       const std::function<double(int)>& heuristic) {
  const int n = static_cast<int>(roadmap.nodes().size());
  std::vector<double> g(n, std::numeric_limits<double>::infinity());
  std::vector<int> parent(n, -1);
  std::vector<char> closed(n, 0);
  // Ties broken by node index so that the path never depends on heap internals.
  using Item = std::tuple<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> open;
  g[start] = 0.0;
  open.push({heuristic(start), start});
  while (!open.empty()) {
    const auto [f, node] = open.top();
    open.pop();
    if (closed[node]) continue;
    closed[node] = 1;
    if (node == goal) {
      std::vector<int> path;
      for (int at = goal; at >= 0; at = parent[at]) path.push_back(at);
      std::reverse(path.begin(), path.end());
      return path;
    }
    for (int e : roadmap.out_edges(node)) {
      const Edge& edge = roadmap.edges()[e];
      if (closed[edge.to] || forbidden.contains({edge.from, edge.to})) continue;
      const double next = g[node] + edge.cost;
      if (next < g[edge.to]) {
        g[edge.to] = next, parent[edge.to] = node;
        open.push({next + heuristic(edge.to), edge.to});
      }
    }
  }
  return std::nullopt;
}

}  // namespace eugene::planning
