// eugene mocap space: the velocity space of a motion library, as a picture
// and a table.

#include <cstdio>

#include "app/args.h"
#include "app/commands.h"
#include "exporters/velocity_space_plot.h"
#include "locomotion/motion_library.h"
#include "locomotion/path_spec.h"

namespace eugene::app {

core::Result<int> run_mocap_space(const Argv& argv) {
  auto args = parse_args(argv, {"--png", "--trace", "--labels", "--size"}, {"--no-mirror"});
  if (!args) return std::unexpected(args.error());
  if (args->positional.size() != 1) {
    return core::fail(core::ErrorCode::kUsage,
                      "usage: eugene mocap space DIR [--png FILE] [--trace PATH_SPEC]");
  }
  if (const auto png = args->value("--png")) {
    std::vector<std::filesystem::path> inputs;
    if (const auto spec = args->value("--trace")) inputs.emplace_back(*spec);
    if (auto usable = check_output_files({*png}, inputs); !usable) return std::unexpected(usable.error());
  }
  locomotion::MotionLibrarySettings settings;
  settings.add_mirrored = !args->flag("--no-mirror");
  auto library = locomotion::MotionLibrary::load(args->positional[0], settings);
  if (!library) return std::unexpected(library.error());

  std::printf("%s\n", library->summary().c_str());
  std::printf("%4s  %-44s %8s %10s %8s\n", "id", "cycle", "v [m/s]", "w [deg/s]", "T [s]");
  for (std::size_t i = 0; i < library->cycles().size(); ++i) {
    const locomotion::LibraryCycle& cycle = library->cycles()[i];
    std::printf("%4zu  %-44s %8.3f %10.2f %8.3f\n", i, cycle.label.c_str(), cycle.v,
                core::rad_to_deg(cycle.omega), cycle.period);
  }

  const auto png = args->value("--png");
  if (!png) return 0;
  std::vector<core::Vec2> trace;
  if (const auto spec = args->value("--trace")) {
    auto trajectory = locomotion::read_path_spec(*spec, 30.0);
    if (!trajectory) return std::unexpected(trajectory.error());
    for (const auto& sample : trajectory->samples) trace.emplace_back(sample.v, sample.omega);
  }
  exporters::VelocityPlotSettings plot;
  if (const auto labels = args->value("--labels")) {
    if (*labels == "none") {
      plot.labels = exporters::PointLabels::kNone;
    } else if (*labels == "id") {
      plot.labels = exporters::PointLabels::kId;
    } else if (*labels == "label") {
      plot.labels = exporters::PointLabels::kLabel;
    } else {
      return core::fail(core::ErrorCode::kUsage, "--labels takes none, id or label");
    }
  }
  if (const auto size = args->value("--size")) {
    char rest = 0;
    if (std::sscanf(size->c_str(), "%dx%d%c", &plot.width, &plot.height, &rest) != 2 || plot.width < 200 ||
        plot.height < 200 || plot.width > 8192 || plot.height > 8192) {
      return core::fail(core::ErrorCode::kUsage,
                        "--size takes WIDTHxHEIGHT within 200 .. 8192 px, e.g. 1100x800");
    }
  }
  plot.title = "Velocity space of " + args->positional[0];
  if (auto written = exporters::write_velocity_space_png(*png, library->velocity_space(), trace, plot);
      !written) {
    return std::unexpected(written.error());
  }
  std::printf("wrote %s\n", png->c_str());
  return 0;
}

}  // namespace eugene::app
