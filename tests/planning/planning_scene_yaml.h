#pragma once
// Scene texts for the planner: the tests load them through the real loader,
// and bench/bench_planner.cpp plans on the same scene. No GoogleTest here.

#include <cstdint>
#include <string>

namespace eugene::testing {

// Three rooms in a row joined by two doors 0.8 m wide (actor diameter
// 0.6 m + 0.2 m), offset 1.2 m to opposite sides so that the path must weave; one
// waiter carries a tray kept horizontal from the west room to the east room.
// `sealed` closes the second door: the goal room cannot be entered.
inline std::string narrow_doors_yaml(std::uint64_t seed, bool sealed = false, int stop_after = 60,
                                     int budget = 60) {
  // Walls at x = -1.8 and 1.8; doors 0.8 m wide centred at y = +0.6 and -0.6.
  std::string second_wall =
      sealed
          ? "  - {name: wall_b, box: {size: [0.1, 5.0, 2.5]}, pose: {position: [1.8, 0, 1.25]}}\n"
          : "  - {name: wall_b_south, box: {size: [0.1, 1.5, 2.5]}, pose: {position: [1.8, -1.75, 1.25]}}\n"
            "  - {name: wall_b_north, box: {size: [0.1, 2.7, 2.5]}, pose: {position: [1.8, 1.15, 1.25]}}\n";
  return "format: eugene-scene/1\n"
         "name: narrow_doors\n"
         "seed: " +
         std::to_string(seed) +
         "\n"
         "environment:\n"
         "  - {name: outer_south, box: {size: [11.2, 0.1, 2.5]}, pose: {position: [0, -2.55, 1.25]}}\n"
         "  - {name: outer_north, box: {size: [11.2, 0.1, 2.5]}, pose: {position: [0, 2.55, 1.25]}}\n"
         "  - {name: outer_west, box: {size: [0.1, 5.2, 2.5]}, pose: {position: [-5.55, 0, 1.25]}}\n"
         "  - {name: outer_east, box: {size: [0.1, 5.2, 2.5]}, pose: {position: [5.55, 0, 1.25]}}\n"
         "  - {name: wall_a_south, box: {size: [0.1, 2.7, 2.5]}, pose: {position: [-1.8, -1.15, 1.25]}}\n"
         "  - {name: wall_a_north, box: {size: [0.1, 1.5, 2.5]}, pose: {position: [-1.8, 1.75, 1.25]}}\n" +
         second_wall +
         "actors:\n"
         "  - name: waiter\n"
         "    motion_library: motion\n"
         "    radius: 0.3\n"
         "    height: 1.75\n"
         "    start: [-4.5, 0, 0]\n"
         "    goal: [4.3, 0, 0]\n"
         "object:\n"
         "  name: tray\n"
         "  parts:\n"
         "    - {name: board, box: {size: [0.4, 0.3, 0.02]}}\n"
         "  start: {position: [-4.1, 0, 1.0]}\n"
         "  goal: {position: [4.7, 0, 1.0]}\n"
         "  constraints: [keep_horizontal]\n"
         "  grasps:\n"
         "    - {actor: waiter, hand: left, frame: {position: [-0.1, 0.15, 0]}}\n"
         "    - {actor: waiter, hand: right, frame: {position: [-0.1, -0.15, 0]}}\n"
         "planning:\n"
         "  stop_after: " +
         std::to_string(stop_after) +
         "\n"
         "  time_budget: " +
         std::to_string(budget) +
         "\n"
         "  resolution: 0.02\n";
}

// Two porters side by side carry a 1.2 m plate (6 DOF) by its ends, one hand
// each, between two columns and on to a goal shifted sideways.
inline std::string two_porters_yaml(std::uint64_t seed, int budget = 60) {
  return "format: eugene-scene/1\n"
         "name: two_porters\n"
         "seed: " +
         std::to_string(seed) +
         "\n"
         "environment:\n"
         "  - {name: column_north, cylinder: {radius: 0.25, height: 2.5}, pose: {position: [0, 1.75, "
         "1.25]}}\n"
         "  - {name: column_south, cylinder: {radius: 0.25, height: 2.5}, pose: {position: [0, -1.75, "
         "1.25]}}\n"
         "  - {name: crate, box: {size: [0.6, 0.6, 0.8]}, pose: {position: [-1.6, -1.8, 0.4]}}\n"
         "actors:\n"
         "  - {name: porter_left, motion_library: motion, radius: 0.3, height: 1.75, start: [-3, 0.8, 0], "
         "goal: [3, 1.3, 0]}\n"
         "  - {name: porter_right, motion_library: motion, radius: 0.3, height: 1.75, start: [-3, -0.8, 0], "
         "goal: [3, -0.3, 0]}\n"
         "object:\n"
         "  name: plate\n"
         "  parts:\n"
         "    - {name: board, box: {size: [0.5, 1.2, 0.02]}}\n"
         "  start: {position: [-2.7, 0, 1.0]}\n"
         "  goal: {position: [3.3, 0.5, 1.0]}\n"
         "  grasps:\n"
         "    - {actor: porter_left, hand: right, frame: {position: [0, 0.55, 0]}}\n"
         "    - {actor: porter_right, hand: left, frame: {position: [0, -0.55, 0]}}\n"
         "planning:\n"
         "  stop_after: 40\n"
         "  time_budget: " +
         std::to_string(budget) +
         "\n"
         "  resolution: 0.02\n";
}

}  // namespace eugene::testing
