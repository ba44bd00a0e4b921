# A small test scene: two rooms joined by a door, one actor carrying a tray.
format: eugene-scene/1
name: two_rooms
units: m
fps: 30
seed: 7
environment:
  - name: wall_south
    box: {size: [8, 0.1, 2.5]}
    pose: {position: [0, -2, 1.25]}
  - name: wall_north
    box: {size: [8, 0.1, 2.5]}
    pose: {position: [0, 2, 1.25]}
  - name: divider_left
    box: {size: [0.1, 1.5, 2.5]}
    pose: {position: [0, -1.25, 1.25]}
  - name: divider_right
    box: {size: [0.1, 1.5, 2.5]}
    pose: {position: [0, 1.25, 1.25]}
  - name: column
    cylinder: {radius: 0.2, height: 2.5}
    pose: {position: [-2, 1, 1.25]}
actors:
  - name: waiter
    kind: human
    motion_library: motion
    radius: 0.3
    height: 1.8
    limits: {max_speed: 1.2, max_acceleration: 0.8, max_turn_rate: 60, max_turn_acceleration: 120}
    start: [-3, 0, 0]
    goal: [3, 0, 0]
object:
  name: tray
  parts:
    - box: {size: [0.4, 0.3, 0.02]}
  start: {position: [-2.6, 0, 1.0]}
  goal: {position: [3.4, 0, 1.0]}
  constraints: [keep_horizontal]
  grasps:
    - {actor: waiter, hand: left, frame: {position: [-0.1, 0.15, 0], rpy: [0, 0, 0]}}
    - {actor: waiter, hand: right, frame: {position: [-0.1, -0.15, 0]}}
planning:
  stop_after: 100
  resolution: 0.02
cameras:
  - {name: overview, eye: [0, -6, 4], target: [0, 0, 1]}
