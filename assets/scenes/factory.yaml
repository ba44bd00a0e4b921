# In the factory (Esteves 2007, thesis 4.4.3, the human part): two workers
# carry a slab side by side through a hall with pipes, drums, steel beams
# and a low balcony. The balcony hangs over the left-hand lane only, lower
# than a head, so the worker on that side ducks under it while the other
# walks upright; drums stand close to the lanes. (In the thesis the second
# carrier is a robot; robots come later.) Built by the project from
# primitives at real scale.
#
# As in `columns`, the workers' planning cylinders are 1.5 m high: head and
# arms are checked after animation and tuned.
format: eugene-scene/1
name: factory
units: m
fps: 30
seed: 4

environment:
  - {name: wall_north, box: {size: [14.0, 0.2, 4.0]}, pose: {position: [0, 3.6, 2.0]}}
  - {name: wall_south, box: {size: [14.0, 0.2, 4.0]}, pose: {position: [0, -3.6, 2.0]}}
  # Steel beams (columns of the hall) and a cross beam overhead.
  - {name: beam_nw, box: {size: [0.3, 0.3, 4.0]}, pose: {position: [-3.0, 2.4, 2.0]}}
  - {name: beam_ne, box: {size: [0.3, 0.3, 4.0]}, pose: {position: [3.0, 2.4, 2.0]}}
  - {name: beam_sw, box: {size: [0.3, 0.3, 4.0]}, pose: {position: [-3.0, -2.4, 2.0]}}
  - {name: beam_se, box: {size: [0.3, 0.3, 4.0]}, pose: {position: [3.0, -2.4, 2.0]}}
  - {name: cross_beam, box: {size: [0.3, 5.1, 0.4]}, pose: {position: [3.0, 0, 3.4]}}
  # Pipes along the hall, high, and one coming down to a valve.
  - {name: pipe_high_n, capsule: {radius: 0.12, length: 13.0}, pose: {position: [0, 2.0, 3.0], rpy: [0, 90, 0]}}
  - {name: pipe_high_s, capsule: {radius: 0.12, length: 13.0}, pose: {position: [0, -2.0, 3.1], rpy: [0, 90, 0]}}
  - {name: pipe_down, capsule: {radius: 0.08, length: 2.6}, pose: {position: [-5.0, -2.0, 1.7]}}
  - {name: valve, box: {size: [0.3, 0.3, 0.3]}, pose: {position: [-5.0, -2.0, 0.4]}}
  # The balcony over the north lane: its underside at 1.72 m.
  - {name: balcony, box: {size: [2.4, 3.0, 0.2]}, pose: {position: [0.5, 2.0, 1.82]}}
  - {name: balcony_post, cylinder: {radius: 0.08, height: 1.72}, pose: {position: [-0.6, 2.9, 0.86]}}
  # Drums on the floor beside the lanes, two of them within a swinging hand's reach.
  - {name: drum_1, cylinder: {radius: 0.3, height: 0.9}, pose: {position: [-3.8, 1.40, 0.45]}}
  - {name: drum_2, cylinder: {radius: 0.3, height: 0.9}, pose: {position: [-1.8, -1.8, 0.45]}}
  - {name: drum_3, cylinder: {radius: 0.3, height: 0.9}, pose: {position: [2.0, -1.40, 0.45]}}
  - {name: drum_4, cylinder: {radius: 0.3, height: 0.9}, pose: {position: [4.4, 1.8, 0.45]}}
  # A ventilation unit and crates.
  - {name: ventilation, box: {size: [1.2, 0.8, 1.6]}, pose: {position: [5.8, -2.8, 0.8]}}
  - {name: crate_1, box: {size: [0.8, 0.8, 0.8]}, pose: {position: [-5.9, 2.9, 0.4]}}
  - {name: crate_2, box: {size: [0.8, 0.8, 0.8]}, pose: {position: [1.0, -3.0, 0.4]}}

actors:
  - name: worker_left
    kind: human
    motion_library: ../motion
    radius: 0.26
    height: 1.5
    start: [-5.6, 0.8, 0]
    goal: [5.6, 0.8, 0]
  - name: worker_right
    kind: human
    motion_library: ../motion
    radius: 0.26
    height: 1.5
    start: [-5.6, -0.8, 0]
    goal: [5.6, -0.8, 0]

object:
  name: slab
  parts:
    - {name: slab, box: {size: [0.5, 1.2, 0.05]}}
  start: {position: [-5.3, 0, 1.0]}
  goal: {position: [5.9, 0, 1.0]}
  grasps:
    # One hand each on the slab's near edge, palm down on it, fingers forward.
    - {actor: worker_left, hand: right, frame: {position: [0.0, 0.58, 0], rpy: [180, 0, 0]}}
    - {actor: worker_right, hand: left, frame: {position: [0.0, -0.58, 0], rpy: [180, 0, 0]}}

planning:
  stop_after: 100
  time_budget: 30
  resolution: 0.02

cameras:
  - {name: overview, eye: [-6.6, -3.3, 3.4], target: [1.0, 0.6, 1.0], fov: 60}
