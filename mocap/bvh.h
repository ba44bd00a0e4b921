#pragma once
// BVH reading and writing.
//
// Reading accepts what real tools write: any rotation channel order, 3 or 6
// channels (or fewer, no axis repeated) on any joint, End Sites, CRLF/CR/LF
// line ends, tabs, a UTF-8 BOM, no final newline. A file with several ROOTs is
// refused (one skeleton per clip is what every later stage needs). Every
// problem is reported as kBadInput with the file and line. Sizes and counts
// are checked against the limits below before anything is allocated.
//
// The clip is converted to Eugene's frame (metres, Z up); the unit and up axis
// are guessed from posed frames (mocap/units.h) unless the caller fixes them.

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

#include "core/error.h"
#include "mocap/skeleton.h"
#include "mocap/units.h"

namespace eugene::mocap {

struct BvhLimits {
  std::size_t max_file_bytes = 512u << 20;  // 512 MiB
  std::size_t max_line_bytes = 1u << 20;    // 1 MiB
  int max_joints = 1024;
  int max_depth = 256;
  long max_frames = 10'000'000;
  std::size_t max_values = 400'000'000;  // channels x frames, i.e. 3.2 GB of doubles
  // joints x frames: poses take 56 bytes per joint, and joints without
  // channels cost memory without costing file bytes.
  std::size_t max_joint_frames = 20'000'000;
  // Frame time [s]: 10 000 down to 0.1 frames a second.
  double min_frame_time = 1e-4, max_frame_time = 10.0;
  // |offset| and |position channel| in file units (1e7 mm is still 10 km), and
  // |rotation channel| [deg]: beyond them a file is broken, not a capture.
  double max_length = 1e7, max_angle = 1e5;
};

struct BvhReadOptions {
  std::optional<double> metres_per_unit;  // fixes the unit instead of guessing it
  std::optional<UpAxis> up_axis;          // fixes the up axis instead of guessing it
  BvhLimits limits;
};

struct BvhClip {
  Clip clip;                   // metres, Z up
  FrameConversion conversion;  // what was decided, and why
};

// `display_name` is what error messages call the file (usually its path); its
// stem names the clip. Joints are stored in file order (depth first). Position
// channels replace the offset's coordinate on their axis (the MotionBuilder
// convention, which the Bandai Namco files rely on). A frame time that is an
// integer rate to its printed precision (0.0333333) gives that integer fps.
core::Result<BvhClip> parse_bvh(std::string_view text, const std::string& display_name,
                                const BvhReadOptions& options = {});
core::Result<BvhClip> read_bvh(const std::filesystem::path& path, const BvhReadOptions& options = {});

struct BvhWriteOptions {
  double units_per_metre = 100.0;  // centimetres, as most tools expect
  UpAxis up_axis = UpAxis::kY;     // Y up, as most tools expect
};

// BVH text of the clip, joints depth first (children in index order, so a clip
// read from BVH keeps its joint indices). Joints keep their channel layout;
// joints without channels get 3 rotation channels (ZXY), the root 6; a layout
// that cannot express some frame (an animated translation on an axis without a
// position channel, a rotation outside the joint's 1 or 2 rotation axes) gets
// the missing channels added. Euler angles are unwrapped frame to frame.
// Numbers are written in shortest round-trip form, so reading the text back
// with the same unit and up axis reproduces the clip.
std::string write_bvh(const Clip& clip, const BvhWriteOptions& options = {});
core::Result<void> save_bvh(const std::filesystem::path& path, const Clip& clip,
                            const BvhWriteOptions& options = {});

}  // namespace eugene::mocap
