# Eugenio, "el Mariachi" (Esteves 2007, thesis 4.4.1): a waiter carries a tray
# with a bottle and two glasses, kept horizontal, across a small living room,
# along the narrow walkway between a grand piano and a wall hung with
# paintings, past the desk and its reading lamp. Built by the project from
# primitives at real scale; the default scene of `eugene animate`.
format: eugene-scene/1
name: mariachi
units: m
fps: 30
seed: 2

environment:
  # Room: 6.4 m x 4.6 m, walls 2.6 m high.
  - {name: wall_north, box: {size: [6.6, 0.1, 2.6]}, pose: {position: [0, 2.35, 1.3]}}
  - {name: wall_south, box: {size: [6.6, 0.1, 2.6]}, pose: {position: [0, -2.35, 1.3]}}
  - {name: wall_west, box: {size: [0.1, 4.6, 2.6]}, pose: {position: [-3.25, 0, 1.3]}}
  - {name: wall_east, box: {size: [0.1, 4.6, 2.6]}, pose: {position: [3.25, 0, 1.3]}}
  # Paintings on the north wall, at tray and shoulder height: they narrow the
  # walkway above the piano's case.
  - {name: painting_west, box: {size: [0.9, 0.06, 0.7]}, pose: {position: [-1.0, 2.27, 1.45]}}
  - {name: painting_centre, box: {size: [1.1, 0.06, 0.8]}, pose: {position: [0.4, 2.27, 1.5]}}
  - {name: painting_east, box: {size: [0.6, 0.06, 0.6]}, pose: {position: [1.7, 2.27, 1.35]}}
  # Grand piano: case 1.55 m x 1.65 m at 0.68-1.0 m, tail toward the wall,
  # raised lid, three legs; its bench to the south-west.
  - {name: piano_case, box: {size: [1.55, 1.2, 0.32]}, pose: {position: [0.3, 0.2, 0.84]}}
  - {name: piano_tail, cylinder: {radius: 0.45, height: 0.32}, pose: {position: [0.55, 0.7, 0.84]}}
  - {name: piano_lid, box: {size: [1.5, 1.1, 0.02]}, pose: {position: [0.3, -0.05, 1.35], rpy: [40, 0, 0]}}
  - {name: piano_keyboard, box: {size: [1.5, 0.3, 0.12]}, pose: {position: [0.3, -0.5, 0.76]}}
  - {name: piano_leg_sw, cylinder: {radius: 0.06, height: 0.68}, pose: {position: [-0.35, -0.35, 0.34]}}
  - {name: piano_leg_se, cylinder: {radius: 0.06, height: 0.68}, pose: {position: [0.95, -0.35, 0.34]}}
  - {name: piano_leg_n, cylinder: {radius: 0.06, height: 0.68}, pose: {position: [0.55, 0.95, 0.34]}}
  - {name: piano_bench, box: {size: [0.8, 0.38, 0.5]}, pose: {position: [0.3, -0.9, 0.25]}}
  # Desk against the south wall with a long-armed reading lamp leaning over
  # the walkway where the waiter stops.
  - {name: desk_top, box: {size: [1.4, 0.7, 0.04]}, pose: {position: [1.9, -1.9, 0.74]}}
  - {name: desk_drawers, box: {size: [0.45, 0.65, 0.72]}, pose: {position: [2.35, -1.9, 0.36]}}
  - {name: desk_leg_w, box: {size: [0.05, 0.65, 0.72]}, pose: {position: [1.23, -1.9, 0.36]}}
  - {name: lamp_base, cylinder: {radius: 0.09, height: 0.03}, pose: {position: [1.45, -2.0, 0.775]}}
  - {name: lamp_arm, capsule: {radius: 0.012, length: 1.418}, pose: {position: [1.625, -1.275, 0.955], rpy: [-71.6, 46.7, 0]}}
  - {name: lamp_shade, sphere: {radius: 0.11}, pose: {position: [1.80, -0.55, 1.12]}}
  - {name: desk_chair, box: {size: [0.5, 0.5, 0.48]}, pose: {position: [2.0, -1.3, 0.24]}}
  # Sofa and coffee table in the west half, for the guests.
  - {name: sofa_seat, box: {size: [0.9, 2.0, 0.45]}, pose: {position: [-2.7, -0.9, 0.225]}}
  - {name: sofa_back, box: {size: [0.2, 2.0, 0.5]}, pose: {position: [-3.1, -0.9, 0.7]}}
  - {name: coffee_table, box: {size: [0.6, 1.0, 0.42]}, pose: {position: [-1.6, -1.0, 0.21]}}

actors:
  - name: eugenio
    kind: human
    motion_library: ../motion
    radius: 0.28
    height: 1.75
    start: [-2.4, 1.75, 0]
    goal: [2.2, -0.65, -90]

object:
  name: tray
  parts:
    - {name: board, box: {size: [0.44, 0.3, 0.015]}}
    - {name: bottle, cylinder: {radius: 0.04, height: 0.3}, pose: {position: [0.05, 0, 0.158]}}
    - {name: glass_left, cylinder: {radius: 0.03, height: 0.1}, pose: {position: [-0.08, 0.08, 0.058]}}
    - {name: glass_right, cylinder: {radius: 0.03, height: 0.1}, pose: {position: [-0.08, -0.08, 0.058]}}
  start: {position: [-1.98, 1.75, 1.0]}
  goal: {position: [2.2, -1.07, 1.0], rpy: [0, 0, -90]}
  constraints: [keep_horizontal]
  grasps:
    # Palm frames: x along the fingers, z out of the palm toward the tray.
    - {actor: eugenio, hand: left, frame: {position: [-0.06, 0.17, 0], rpy: [90, 0, 0]}}
    - {actor: eugenio, hand: right, frame: {position: [-0.06, -0.17, 0], rpy: [-90, 0, 0]}}

planning:
  stop_after: 150
  time_budget: 10
  resolution: 0.02

cameras:
  - {name: overview, eye: [-3.1, -2.2, 2.5], target: [0.6, 0.4, 0.8], fov: 60}
