#pragma once
// Unit and up-axis decisions for captured clips (DESIGN §3).
//
// Rest offsets need not describe a standing pose (the Bandai Namco files'
// bones lie along X at rest), so both guesses come from posed frames: the up
// axis is the one along which the head is highest and the feet lowest across
// frames, and the unit is the candidate that makes the actor's posed height
// (head above the lower foot, median over frames) closest to a human's.

#include <optional>
#include <string>

#include "core/geometry.h"
#include "mocap/skeleton.h"

namespace eugene::mocap {

// The file's up axis; its sign is always positive in the files seen in practice
// and the axes are right-handed, so the axis alone fixes the rotation to Z up.
enum class UpAxis { kX, kY, kZ };

struct FrameConversion {
  double metres_per_unit = 1.0;
  std::string unit_name;     // "m", "cm", "mm", "in", "cmu (0.05644 m)", or "given"
  bool unit_guessed = true;  // false when the caller fixed it
  UpAxis up_axis = UpAxis::kZ;
  bool up_guessed = true;
  double posed_height_units = 0.0;  // median head-above-foot height in file units
  std::string reason;               // one line a person reads in `mocap inspect`
};

const char* to_string(UpAxis axis);

// Rotation taking the file's frame to Eugene's Z-up frame.
core::Quat up_axis_to_z_up(UpAxis axis);

// Guesses the conversion for a clip still in file units and axes, keeping
// what the caller fixes. Uses the head and feet from the joint roles when they
// can be found, otherwise the chain tips highest and lowest along each axis.
FrameConversion guess_conversion(const Clip& raw_clip, std::optional<double> metres_per_unit = {},
                                 std::optional<UpAxis> up_axis = {});

// Rescales and rotates a clip from file units/axes to metres, Z up.
void apply_conversion(Clip& clip, double metres_per_unit, UpAxis up_axis);

}  // namespace eugene::mocap
