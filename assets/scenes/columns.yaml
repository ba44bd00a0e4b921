# Buren's Columns (Esteves 2007, thesis 4.4.4): Eugène and his cousin carry
# a large plate, kept horizontal, side by side through a courtyard of
# striped columns of increasing height; the plate must rise over the taller
# ones, and a bar near the end is lower than the porters' heads. Built by the
# project from primitives at real scale.
#
# The porters' planning cylinders are 1.5 m high: they bound the body up to
# the shoulders (legs, hips and trunk are the planner's business); the head
# and the arms are checked after animation, so the bar is passed by bending
# the spine and head (tuning), not by a detour.
format: eugene-scene/1
name: columns
units: m
fps: 30
seed: 3

environment:
  - {name: wall_north, box: {size: [11.0, 0.2, 1.0]}, pose: {position: [0, 2.9, 0.5]}}
  - {name: wall_south, box: {size: [11.0, 0.2, 1.0]}, pose: {position: [0, -2.9, 0.5]}}
  # Columns, 0.4 m across, growing from 0.3 m to 0.9 m: the plate passes over
  # them while the porters walk either side.
  - {name: column_1, cylinder: {radius: 0.2, height: 0.3}, pose: {position: [-2.0, 0.0, 0.15]}}
  - {name: column_2, cylinder: {radius: 0.2, height: 0.5}, pose: {position: [-0.6, 0.1, 0.25]}}
  - {name: column_3, cylinder: {radius: 0.2, height: 0.7}, pose: {position: [0.8, -0.1, 0.35]}}
  - {name: column_4, cylinder: {radius: 0.2, height: 0.9}, pose: {position: [2.2, 0.0, 0.45]}}
  # Tall columns outside the porters' lane.
  - {name: column_n1, cylinder: {radius: 0.2, height: 2.4}, pose: {position: [-1.3, 2.1, 1.2]}}
  - {name: column_n2, cylinder: {radius: 0.2, height: 2.4}, pose: {position: [1.5, 2.1, 1.2]}}
  - {name: column_s1, cylinder: {radius: 0.2, height: 2.4}, pose: {position: [-1.3, -2.1, 1.2]}}
  - {name: column_s2, cylinder: {radius: 0.2, height: 2.4}, pose: {position: [1.5, -2.1, 1.2]}}
  # The bar across the lane, on two posts, 1.70 m up: lower than a head.
  - {name: bar, capsule: {radius: 0.04, length: 5.0}, pose: {position: [3.6, 0, 1.70], rpy: [90, 0, 0]}}
  - {name: bar_post_north, cylinder: {radius: 0.06, height: 1.70}, pose: {position: [3.6, 2.5, 0.85]}}
  - {name: bar_post_south, cylinder: {radius: 0.06, height: 1.70}, pose: {position: [3.6, -2.5, 0.85]}}

actors:
  - name: eugene
    kind: human
    motion_library: ../motion
    radius: 0.26
    height: 1.5
    start: [-4.6, 0.75, 0]
    goal: [4.8, 0.75, 0]
  - name: cousin
    kind: human
    motion_library: ../motion
    radius: 0.26
    height: 1.5
    start: [-4.6, -0.75, 0]
    goal: [4.8, -0.75, 0]

object:
  name: plate
  parts:
    - {name: board, box: {size: [0.6, 1.1, 0.03]}}
  start: {position: [-4.3, 0, 1.0]}
  goal: {position: [5.1, 0, 1.0]}
  constraints: [keep_horizontal]
  grasps:
    # One hand each on the plate's near edge, palm down on it, fingers forward
    # (palm toward the plate would turn the forearm beyond its limits).
    - {actor: eugene, hand: right, frame: {position: [0.0, 0.53, 0], rpy: [180, 0, 0]}}
    - {actor: cousin, hand: left, frame: {position: [0.0, -0.53, 0], rpy: [180, 0, 0]}}

planning:
  stop_after: 100
  time_budget: 30
  resolution: 0.02

cameras:
  - {name: overview, eye: [-2, -8, 5], target: [0.5, 0, 0.8], fov: 55}
