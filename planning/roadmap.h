#pragma once
// A directed roadmap of reduced-model configurations (DESIGN §4 "Roadmap").
// Edges are one-way because the actors' local paths are forward-only; both
// directions are stored when both were found valid. The Visibility PRM's
// components are the weakly connected ones (any edge joins); whether one node
// can actually reach another is a directed search.

#include <cstdint>
#include <functional>
#include <optional>
#include <set>
#include <utility>
#include <vector>

#include "planning/reduced_model.h"

namespace eugene::planning {

enum class NodeKind : std::uint8_t {
  kGuard = 0,      // seen by no earlier guard
  kConnector = 1,  // links components
  kQuery = 2,      // a start or goal; acts as a guard for later samples
  kCycle = 3,      // seen by one component only, but shortens a detour a lot (useful cycle)
};

struct Node {
  Configuration q;
  NodeKind kind = NodeKind::kGuard;
};

struct Edge {
  int from = 0, to = 0;
  double cost = 0.0;  // [m] LocalPath::cost()
};

// Directed pairs of node indices that a search may not use (failure recovery).
using Forbidden = std::set<std::pair<int, int>>;

struct RoadmapStats {
  int nodes = 0, edges = 0, guards = 0, connectors = 0, queries = 0, cycles = 0;
  int components = 0;         // weakly connected
  int strong_components = 0;  // strongly connected
};

class Roadmap {
 public:
  int add_node(Configuration q, NodeKind kind);
  // Adds from → to unless present; returns whether it was added.
  bool add_edge(int from, int to, double cost);
  bool has_edge(int from, int to) const;

  const std::vector<Node>& nodes() const { return nodes_; }
  const std::vector<Edge>& edges() const { return edges_; }
  // Indices into edges() leaving / entering a node, in insertion order.
  const std::vector<int>& out_edges(int node) const { return out_[node]; }
  const std::vector<int>& in_edges(int node) const { return in_[node]; }

  // A representative of the node's weakly connected component.
  int weak_component(int node) const;
  // Strongly connected component of every node; recomputed lazily after a change.
  const std::vector<int>& components() const;
  int component_count() const;
  // Whether `to` can be reached from `from` along directed edges, not using
  // the forbidden ones.
  bool reaches(int from, int to, const std::set<std::pair<int, int>>& forbidden = {}) const;
  // Nodes reachable from `node` along directed edges (forward) or reaching
  // it (backward), itself included, in index order; forbidden edges unused.
  std::vector<int> reachable(int node, const Forbidden& forbidden, bool forward) const;
  // [m] cheapest roadmap cost from `from` to `to`, or nullopt when above `limit`.
  std::optional<double> distance(int from, int to, double limit) const;

  RoadmapStats stats() const;
  bool operator==(const Roadmap& other) const;

 private:
  void update_components() const;

  std::vector<Node> nodes_;
  std::vector<Edge> edges_;
  std::vector<std::vector<int>> out_, in_;
  mutable std::vector<int> weak_parent_;  // union-find over the undirected graph
  mutable std::vector<int> component_;
  mutable int component_count_ = 0;
  mutable bool components_stale_ = true;
};

// A* over the roadmap from `start` to `goal` avoiding forbidden edges; node
// indices of the cheapest path (start and goal included) or nullopt.
// `heuristic(node)` must not overestimate the remaining cost [m].
std::optional<std::vector<int>> search(const Roadmap& roadmap, int start, int goal,
                                       const Forbidden& forbidden,
                                       const std::function<double(int)>& heuristic);

bool same_configuration(const Configuration& a, const Configuration& b);

}  // namespace eugene::planning
