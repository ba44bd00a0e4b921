#pragma once
// Visibility PRM (Siméon, Laumond & Nissoux 2000) over directed local paths.
//
// A sample no guard links to, in either direction, becomes a guard; one
// linked to guards of two or more components (weakly connected: any edge
// joins) becomes a connector, with the links found. Otherwise it is dropped,
// except that a sample whose links g → q → g' give a route the roadmap lacks
// — none at all in the directed graph, or one cycle_ratio times costlier — is
// kept as a cycle node (Nissoux's "useful cycles"): it makes forward-only
// routes exist inside a component, and leaves alternatives when failure
// recovery removes an edge.
// Learning stops after `stop_after` consecutive useless samples, at
// `max_nodes`, or at the deadline — the only clock reading, used only to stop.

#include <chrono>
#include <optional>
#include <string>

#include "core/rng.h"
#include "planning/local_path.h"
#include "planning/roadmap.h"
#include "planning/sampler.h"

namespace eugene::planning {

struct LearnSettings {
  int stop_after = 200;               // consecutive useless samples (scene planning.stop_after)
  int max_nodes = 5000;               // (scene planning.max_nodes)
  int links_per_component = 2;        // links tried per component and direction for a sample
  int query_links_per_component = 4;  // the same for a start or goal
  double cycle_ratio = 3.0;           // [1] detour factor that makes a sample a cycle node
  // Non-guard nodes (connectors, cycle nodes) also tried as links, nearest
  // first: one-way routes need them as way points.
  int other_neighbours = 8;
  // While learning for one query (until_reached), the fraction of samples
  // drawn between a node the start reaches and a nearby one that reaches
  // the goal (sample_between) instead of over the whole space.
  double between_fraction = 0.3;
  SamplerSettings sampler;
  PathSettings path;
  std::string validate() const;
};

enum class LearnStop { kUseless, kMaxNodes, kDeadline, kConnected };

struct LearnReport {
  int samples = 0;                // configurations drawn (linked by construction)
  int in_collision = 0;           // of those, rejected by the collision check
  int construction_failures = 0;  // draws where no linked configuration could be built
  LearnStop stop = LearnStop::kUseless;
};

class VisibilityPrm {
 public:
  // The roadmap may already hold nodes (a loaded roadmap); learning resumes.
  VisibilityPrm(ModelData& data, Roadmap& roadmap, const LearnSettings& settings);

  // Adds a start or goal (always kept, linked like any sample); its index.
  int add_query(const Configuration& q);

  // Grows the roadmap until a stop criterion. When `until_reached` is given
  // (start, goal), learning also stops as soon as goal is reachable from
  // start without the `forbidden` edges.
  using Clock = std::chrono::steady_clock;
  LearnReport learn(core::Rng& rng, std::optional<Clock::time_point> deadline,
                    std::optional<std::pair<int, int>> until_reached = std::nullopt,
                    const Forbidden& forbidden = {});

 private:
  struct Link {
    int node = 0;
    double cost = 0.0;  // [m]
  };
  struct Links {
    std::vector<Link> in, out;  // guard → q, q → guard
  };
  Links find_links(const Configuration& q, int per_component);
  int insert(const Configuration& q, NodeKind kind, const Links& links);
  // The kind q earns from its links, or nullopt when it is useless.
  std::optional<NodeKind> classify(const Links& links) const;

  ModelData& data_;
  const ReducedModel& model_;
  Roadmap& roadmap_;
  LearnSettings settings_;
};

}  // namespace eugene::planning
