# Eugene's mannequin: joint axes and limits for IK and tuning.
# Skeleton: tools/gaitgen/mannequin.cpp; rest skeleton: mannequin.bvh (one frame).
# Rest pose: standing T-pose facing +X, left = +Y, Z up, metres, feet flat on
# the floor. Every joint frame is parallel to the world at rest, so local axes
# read X forward, Y left, Z up. Angles in degrees.
# Segment lengths: fractions of stature (1.75 m) after Drillis & Contini 1966,
# as tabulated in Winter, "Biomechanics and Motor Control of Human Movement", 2009.
# Limits: typical adult active ranges (American Academy of Orthopaedic Surgeons,
# "Joint Motion: Method of Measuring and Recording", 1965), rounded.
stature: 1.75
root: pelvis          # 6 channels; every other joint carries 3 rotation channels in BVH
hinges:               # these joints only ever rotate about this local axis
  knee_l:  {axis: [0, 1, 0],  flexion: [0, 150]}   # +angle bends the shank backward
  knee_r:  {axis: [0, 1, 0],  flexion: [0, 150]}
  elbow_l: {axis: [0, 0, -1], flexion: [0, 150]}   # +angle brings the forearm forward in the T-pose
  elbow_r: {axis: [0, 0, 1],  flexion: [0, 150]}
spherical:            # ranges about the local X (roll), Y (pitch), Z (yaw) axes
  hip:       {flexion: [-30, 120], adduction: [-45, 30], internal_rotation: [-45, 45]}
  ankle:     {dorsiflexion: [-50, 20], inversion: [-35, 15], rotation: [-20, 20]}
  toe:       {extension: [-40, 70]}
  shoulder:  {flexion: [-60, 180], abduction: [-30, 180], internal_rotation: [-90, 70]}
  wrist:     {flexion: [-80, 70], radial_deviation: [-30, 20], pronation: [-80, 80]}
  clavicle:  {elevation: [-10, 30], protraction: [-15, 15]}
  spine_lower: {flexion: [-20, 45], lateral: [-20, 20], rotation: [-15, 15]}
  spine_upper: {flexion: [-15, 35], lateral: [-15, 15], rotation: [-30, 30]}
  neck:      {flexion: [-40, 45], lateral: [-30, 30], rotation: [-60, 60]}
  head:      {flexion: [-20, 20], lateral: [-10, 10], rotation: [-20, 20]}
# Signs: flexion of the hip = rotation about -Y; of the ankle (dorsiflexion) about -Y;
# toe extension about -Y; left-leg adduction about -X, right-leg about +X.
foot:                 # contact geometry [m], in the ankle/toe frames at rest
  heel: [-0.04375, 0, -0.06825]   # below/behind the ankle: first contact
  ball: [0, 0, -0.021]            # below the toe joint: the forefoot rocker
  toe_tip: [0.077, 0, -0.021]     # from the toe joint
