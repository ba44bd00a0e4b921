# Pizza delivery service (Esteves 2007, thesis 4.4.2): the delivery boy
# carries a pizza box, kept horizontal so the toppings stay on, from one
# office to another through two narrow doors (0.76 m: his diameter + 0.2 m)
# and a corridor; a bookshelf stands right inside the second office's door.
# Built by the project from primitives at real scale.
format: eugene-scene/1
name: pizza
units: m
fps: 30
seed: 9

environment:
  # Outer walls: 9.4 m x 5 m, 2.7 m high.
  - {name: wall_north, box: {size: [9.6, 0.1, 2.7]}, pose: {position: [0, 2.55, 1.35]}}
  - {name: wall_south, box: {size: [9.6, 0.1, 2.7]}, pose: {position: [0, -2.55, 1.35]}}
  - {name: wall_west, box: {size: [0.1, 5.2, 2.7]}, pose: {position: [-4.75, 0, 1.35]}}
  - {name: wall_east, box: {size: [0.1, 5.2, 2.7]}, pose: {position: [4.75, 0, 1.35]}}
  # Office A (west) | corridor | office B (east). Door A at y = 1.0, door B at y = -0.4.
  - {name: wall_a_north, box: {size: [0.1, 1.12, 2.7]}, pose: {position: [-0.8, 1.94, 1.35]}}
  - {name: wall_a_south, box: {size: [0.1, 3.12, 2.7]}, pose: {position: [-0.8, -0.94, 1.35]}}
  - {name: lintel_a, box: {size: [0.1, 0.76, 0.6]}, pose: {position: [-0.8, 1.0, 2.4]}}
  - {name: wall_b_north, box: {size: [0.1, 2.52, 2.7]}, pose: {position: [1.6, 1.24, 1.35]}}
  - {name: wall_b_south, box: {size: [0.1, 1.72, 2.7]}, pose: {position: [1.6, -1.64, 1.35]}}
  - {name: lintel_b, box: {size: [0.1, 0.76, 0.6]}, pose: {position: [1.6, -0.4, 2.4]}}
  # Office A: a desk and its chair, a filing cabinet.
  - {name: desk_a, box: {size: [1.4, 0.7, 0.75]}, pose: {position: [-3.4, 1.9, 0.375]}}
  - {name: chair_a, box: {size: [0.5, 0.5, 0.9]}, pose: {position: [-3.4, 1.25, 0.45]}}
  - {name: cabinet_a, box: {size: [0.5, 0.6, 1.3]}, pose: {position: [-4.4, -2.0, 0.65]}}
  # The corridor: a coat stand.
  - {name: coat_stand, cylinder: {radius: 0.04, height: 1.8}, pose: {position: [1.2, 2.2, 0.9]}}
  - {name: coat_stand_top, sphere: {radius: 0.18}, pose: {position: [1.2, 2.2, 1.7]}}
  # Office B: the bookshelf against the wall right beside the door, a desk.
  - {name: bookshelf, box: {size: [0.32, 0.9, 2.0]}, pose: {position: [1.81, -1.25, 1.0]}}
  - {name: bookshelf_top_books, box: {size: [0.25, 0.8, 0.3]}, pose: {position: [1.8, -1.25, 2.15]}}
  - {name: desk_b, box: {size: [1.6, 0.8, 0.75]}, pose: {position: [3.8, 1.6, 0.375]}}
  - {name: plant_b, cylinder: {radius: 0.25, height: 1.1}, pose: {position: [4.3, -2.1, 0.55]}}

actors:
  - name: delivery_boy
    kind: human
    motion_library: ../motion
    radius: 0.28
    height: 1.75
    start: [-3.6, -0.6, 30]
    goal: [3.3, -0.3, 0]

object:
  name: pizza_boxes
  parts:
    - {name: box_bottom, box: {size: [0.4, 0.4, 0.05]}}
    - {name: box_top, box: {size: [0.4, 0.4, 0.05]}, pose: {position: [0, 0, 0.05]}}
  start: {position: [-3.30, -0.43, 1.0], rpy: [0, 0, 30]}
  goal: {position: [3.68, -0.3, 1.0]}
  constraints: [keep_horizontal]
  grasps:
    - {actor: delivery_boy, hand: left, frame: {position: [-0.04, 0.21, 0], rpy: [90, 0, 0]}}
    - {actor: delivery_boy, hand: right, frame: {position: [-0.04, -0.21, 0], rpy: [-90, 0, 0]}}

planning:
  stop_after: 150
  time_budget: 30
  resolution: 0.02

cameras:
  - {name: overview, eye: [0.1, -2.4, 5.5], target: [0.1, 0.0, 0.5], fov: 80}
