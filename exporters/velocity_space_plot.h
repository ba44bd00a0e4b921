#pragma once
// A picture of the locomotion controller's velocity space: the gait cycles as
// labelled points in the (v, ω) plane, their Delaunay triangulation, the
// convex hull the planner must stay in, and optionally the (v, ω) a
// trajectory asks for over time. Rendered with OpenCV into PNG bytes; the
// same inputs give the same bytes.

#include <array>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "core/error.h"
#include "core/geometry.h"
#include "exporters/colour.h"
#include "locomotion/velocity_space.h"

namespace eugene::exporters {

// The filled centre of every cycle's marker has exactly this colour.
inline constexpr Rgb kCycleColour{21, 101, 192};

enum class PointLabels {
  kNone,
  kId,     // "12": readable with many cycles
  kLabel,  // VelocityPoint::label, the id when the label is empty
};

struct VelocityPlotSettings {
  int width = 1100;              // [px] 320..8000
  int height = 800;              // [px] 240..8000
  bool omega_in_degrees = true;  // vertical axis in deg/s, else rad/s
  PointLabels labels = PointLabels::kId;
  std::string title = "Velocity space";
};

// Where data lands on the image, so callers and tests can find a cycle.
struct VelocityPlotLayout {
  double v_min = 0.0, v_max = 1.0;               // [m/s] shown along x
  double omega_min = -1.0, omega_max = 1.0;      // [rad/s] shown along y
  int left = 0, right = 0, top = 0, bottom = 0;  // plot area [px], y grows down

  std::array<int, 2> pixel(double v, double omega) const;  // (x, y) [px]
};

// `trace` is a sequence of (v [m/s], ω [rad/s]) over time, may be empty.
VelocityPlotLayout velocity_plot_layout(const locomotion::VelocitySpace& space,
                                        const std::vector<core::Vec2>& trace,
                                        const VelocityPlotSettings& settings = {});

// PNG bytes; kBadInput for an image size out of range or a non-finite trace.
core::Result<std::string> render_velocity_space_png(const locomotion::VelocitySpace& space,
                                                    const std::vector<core::Vec2>& trace,
                                                    const VelocityPlotSettings& settings = {});

// The same written atomically to `path`.
core::Result<void> write_velocity_space_png(const std::filesystem::path& path,
                                            const locomotion::VelocitySpace& space,
                                            const std::vector<core::Vec2>& trace,
                                            const VelocityPlotSettings& settings = {});

}  // namespace eugene::exporters
