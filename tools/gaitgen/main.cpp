// eugene-gaitgen [ASSETS_DIR]: regenerates the project's own walking library
// (ASSETS_DIR/motion/*.bvh) and the mannequin's rest skeleton
// (ASSETS_DIR/mannequin/mannequin.bvh); ASSETS_DIR defaults to ./assets.
// Prints the measured speed, turn rate and foot-contact figures of each clip.

#include <cstdio>
#include <filesystem>

#include "core/geometry.h"
#include "tools/gaitgen/clip_stats.h"
#include "tools/gaitgen/gait_model.h"
#include "tools/gaitgen/library.h"

int main(int argc, char** argv) {
  using namespace eugene;
  if (argc > 2) {
    std::fprintf(stderr, "usage: eugene-gaitgen [ASSETS_DIR]\n");
    return 64;
  }
  const std::filesystem::path assets = argc == 2 ? argv[1] : "assets";
  auto written = gaitgen::write_library(assets);
  if (!written) {
    std::fprintf(stderr, "eugene-gaitgen: %s\n", written.error().what().c_str());
    return static_cast<int>(written.error().code);
  }
  const gaitgen::MannequinDims dims = gaitgen::mannequin_dims();
  std::printf("%-20s %7s %7s %8s %8s %7s %7s %7s %7s %7s %7s %7s\n", "clip", "v", "v_meas", "w[deg/s]",
              "w_meas", "cad", "slide", "h_err", "h_min", "clear", "skate", "skate_x");
  for (const gaitgen::WalkSpec& spec : gaitgen::default_library()) {
    auto clip = gaitgen::generate_walk(spec, dims);
    if (!clip) return static_cast<int>(clip.error().code);
    const gaitgen::WalkStats s = gaitgen::measure_walk(*clip, dims);
    // Foot figures in mm (per frame for slide and skate).
    std::printf("%-20s %7.3f %7.3f %8.2f %8.2f %7.1f %7.3f %7.2f %7.2f %7.1f %7.2f %7.2f\n",
                spec.name.c_str(), spec.speed, s.speed, core::rad_to_deg(spec.turn_rate),
                core::rad_to_deg(s.turn_rate), gaitgen::gait_timing(spec.speed).cadence,
                1e3 * s.feet.max_sole_slide, 1e3 * s.feet.max_contact_height_error,
                1e3 * s.feet.min_sole_height, 1e3 * s.feet.min_swing_clearance, 1e3 * s.feet.mean_joint_skate,
                1e3 * s.feet.max_joint_skate);
  }
  for (const auto& path : *written) std::printf("wrote %s\n", path.string().c_str());
  return 0;
}
