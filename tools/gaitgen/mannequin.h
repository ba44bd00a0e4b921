#pragma once
// Eugene's mannequin: 21 joints after the thesis' digital actor (Esteves 2007,
// Fig. 3.2: a 6-DOF root on the waist, 3-DOF spherical joints, 1-DOF knees and
// elbows, 7-DOF arms). Segment lengths are fractions of stature from Drillis &
// Contini (1966) as tabulated in D. A. Winter, "Biomechanics and Motor Control
// of Human Movement", 4th ed., Wiley 2009, Fig. 4.1.
//
// Rest pose: a standing T-pose facing +X, left = +Y, Z up, metres, feet flat on
// z = 0. Every joint frame is parallel to the world at rest (the BVH
// convention), so a joint's local axes read as: X forward, Y to the left,
// Z up. Hinges (assets/mannequin/mannequin.yaml lists them with the limits):
// knee flexion is +angle about local +Y; left elbow flexion about local -Z,
// right elbow about local +Z (forearm forward in the T-pose).

#include "mocap/skeleton.h"

namespace eugene::gaitgen {

struct MannequinDims {
  double stature = 1.75;  // [m]
  // Derived below from Drillis & Contini fractions [m].
  double hip_height = 0.0;      // hip joint centre above the floor
  double thigh = 0.0;           // hip to knee
  double shank = 0.0;           // knee to ankle
  double ankle_height = 0.0;    // ankle joint above the floor
  double hip_half_width = 0.0;  // hip joint centre from the mid-sagittal plane
  double heel_back = 0.0;       // heel contact point behind the ankle
  double ball_forward = 0.0;    // ball (toe joint) ahead of the ankle
  double toe_height = 0.0;      // toe joint above the floor at rest
  double toe_length = 0.0;      // toe joint to toe tip
};

MannequinDims mannequin_dims(double stature = 1.75);

// The skeleton in its rest pose; the root `pelvis` has 6 channels, every other
// joint 3 rotation channels (ZXY as BVH writers default to).
mocap::Skeleton mannequin_skeleton(const MannequinDims& dims);

}  // namespace eugene::gaitgen
