#pragma once
// Sampling the reduced model by construction, in the spirit of the Random
// Loop Generator (Cortés & Siméon 2005): the object (the active part) is drawn
// first, uniformly over its free DOF within the scene's bounds and at a height
// its carriers can hold; then each carrier's base is placed around its grasp
// points so that they fall inside its hand shells. Only collisions are left to
// rejection, not the link. A fraction of the draws starts instead from one
// carrier placed in a narrow gap (bridge test), the object and the other
// carriers following from it.

#include <optional>
#include <string>

#include "core/rng.h"
#include "planning/reduced_model.h"

namespace eugene::planning {

struct SamplerSettings {
  // [rad] a carrier's heading is drawn within ± this of the heading it has
  // relative to the object at the start (facing its grasp points); several
  // carriers share one such offset, each departing from it by ± a quarter
  // more (so within ± 1.25 times this in all). Never wider than the model's
  // rest hold allows (ModelSettings::max_hold_turn / 1.25); the object is
  // placed within max_hold_shift of each carrier's rest hold.
  double heading_spread = 0.6;
  int attempts = 100;  // constructions tried per draw before giving up
  // Fraction of draws that first put a carrier in a narrow gap of the
  // environment (a door) by a bridge test and build the object from it: the
  // narrow passages a uniform draw almost never hits with the right heading.
  double bridge_fraction = 0.3;
  std::string validate() const;
};

// A configuration between two of a roadmap's, for joining what a start
// reaches to what reaches a goal: `a` moved rigidly (the carriers and the
// object together, so the link holds as at `a`; other actors stay) to near the midpoint of the
// carriers' mean floor positions at `a` and `b` (± 0.25 m), facing along
// the line from one to the other (± 0.3 rad). The headings a passage needs
// (an S-bend between offset doors) are ones a uniform draw almost never
// hits. Not yet checked for collision.
Configuration sample_between(const ReducedModel& model, const Configuration& a, const Configuration& b,
                             core::Rng& rng);

// A configuration satisfying the link constraint, not yet checked for
// collision; nullopt when `attempts` constructions all failed (e.g. the
// carriers' height bands do not overlap).
std::optional<Configuration> sample_linked(ModelData& data, const SamplerSettings& settings, core::Rng& rng);

}  // namespace eugene::planning
