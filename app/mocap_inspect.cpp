// eugene mocap inspect: what the motion library would make of BVH files.

#include <cstdio>
#include <filesystem>
#include <string>
#include <system_error>

#include <nlohmann/json.hpp>

#include "app/args.h"
#include "app/commands.h"
#include "core/files.h"
#include "mocap/clip_report.h"

namespace eugene::app {

namespace {

namespace fs = std::filesystem;
using core::ErrorCode;
using mocap::ClipReport;
using nlohmann::ordered_json;

std::string printf_string(const char* pattern, auto... values) {
  const int size = std::snprintf(nullptr, 0, pattern, values...);
  std::string text(static_cast<std::size_t>(size) + 1, '\0');
  std::snprintf(text.data(), text.size(), pattern, values...);
  text.pop_back();
  return text;
}

ordered_json phase_json(const mocap::PhaseInterval& interval) { return {interval.start, interval.end}; }

ordered_json report_json(const ClipReport& report) {
  const mocap::FrameConversion& conversion = report.conversion;
  ordered_json roles = ordered_json::object();
  for (const auto& [role, joint] : report.role_names) roles[role] = joint;
  ordered_json cycles = ordered_json::array();
  for (const mocap::GaitCycle& cycle : report.gait.cycles) {
    cycles.push_back({{"start_frame", cycle.start_frame},
                      {"end_frame", cycle.end_frame},
                      {"duration", cycle.duration},
                      {"v", cycle.v},
                      {"omega", cycle.omega},
                      {"right_strike_phase", cycle.right_strike_phase},
                      {"left_stance", phase_json(cycle.left_stance)},
                      {"right_stance", phase_json(cycle.right_stance)},
                      {"steady", cycle.steady},
                      {"issue", cycle.issue}});
  }
  const mocap::Clip& clip = report.clip;
  return {{"file", report.file},
          {"name", clip.name},
          {"joints", clip.skeleton.size()},
          {"roles", roles},
          {"conversion",
           {{"metres_per_unit", conversion.metres_per_unit},
            {"unit", conversion.unit_name},
            {"unit_guessed", conversion.unit_guessed},
            {"up_axis", mocap::to_string(conversion.up_axis)},
            {"up_guessed", conversion.up_guessed},
            {"posed_height_units", conversion.posed_height_units},
            {"reason", conversion.reason}}},
          {"frames", clip.frame_count()},
          {"fps", clip.fps},
          {"duration", clip.duration()},
          {"floor_height", report.gait.floor_height},
          {"root_path_length", report.root_path_length},
          {"steady_cycles", report.gait.steady_count()},
          {"cycles", cycles},
          {"gait_analysis", report.no_gait.empty() ? "done" : report.no_gait}};
}

std::string report_text(const ClipReport& report) {
  const mocap::Clip& clip = report.clip;
  const mocap::FrameConversion& conversion = report.conversion;
  std::string roles;
  for (const auto& [role, joint] : report.role_names)
    roles += (roles.empty() ? "" : " ") + role + "=" + joint;
  const char* guessed_unit = conversion.unit_guessed ? "guessed" : "given";
  const char* guessed_up = conversion.up_guessed ? "guessed" : "given";
  const double duration = clip.duration();
  std::string text = report.file + "\n";
  text += printf_string("  skeleton   %d joints, root %s\n", clip.skeleton.size(),
                        clip.skeleton.joints.empty() ? "-" : clip.skeleton.joints.front().name.c_str());
  text += "  roles      " + roles + "\n";
  text += printf_string("  unit       %s (%.6g m per unit, %s)\n", conversion.unit_name.c_str(),
                        conversion.metres_per_unit, guessed_unit);
  text += printf_string("  up axis    %s (%s)\n", mocap::to_string(conversion.up_axis), guessed_up);
  text += "  reason     " + conversion.reason + "\n";
  text += printf_string("  frames     %d at %.6g fps, %.3f s\n", clip.frame_count(), clip.fps, duration);
  if (!report.no_gait.empty()) return text + "  gait       " + report.no_gait + "\n";
  text += printf_string("  floor      z = %.3f m (lowest resting foot joint)\n", report.gait.floor_height);
  text += printf_string("  root path  %.2f m, %.2f m/s on average\n", report.root_path_length,
                        duration > 0.0 ? report.root_path_length / duration : 0.0);
  text +=
      printf_string("  cycles     %zu (%d steady)\n", report.gait.cycles.size(), report.gait.steady_count());
  if (report.gait.cycles.empty()) return text;
  text +=
      "      #  start    end  duration [s]  v [m/s]  omega [rad/s]  R strike  L stance     R stance     "
      "steady\n";
  int number = 0;
  for (const mocap::GaitCycle& c : report.gait.cycles) {
    text += printf_string("    %3d %6d %6d  %12.3f  %7.3f  %13.3f  %8.2f  %.2f..%.2f   %.2f..%.2f   %s\n",
                          ++number, c.start_frame, c.end_frame, c.duration, c.v, c.omega,
                          c.right_strike_phase, c.left_stance.start, c.left_stance.end, c.right_stance.start,
                          c.right_stance.end, c.steady ? "yes" : ("no: " + c.issue).c_str());
  }
  return text;
}

core::Result<mocap::UpAxis> parse_up(const std::string& text) {
  if (text == "X" || text == "x") return mocap::UpAxis::kX;
  if (text == "Y" || text == "y") return mocap::UpAxis::kY;
  if (text == "Z" || text == "z") return mocap::UpAxis::kZ;
  return core::fail(ErrorCode::kUsage, "option --up needs X, Y or Z, got '" + text + "'");
}

core::Result<mocap::ClipReportOptions> parse_options(const Args& args) {
  mocap::ClipReportOptions options;
  if (const auto unit = args.value("--unit")) {
    const auto value = parse_number("--unit", *unit);
    if (!value) return std::unexpected(value.error());
    if (!(*value > 0.0))
      return core::fail(ErrorCode::kUsage, "option --unit needs a positive number of metres");
    options.bvh.metres_per_unit = *value;
  }
  if (const auto up = args.value("--up")) {
    const auto axis = parse_up(*up);
    if (!axis) return std::unexpected(axis.error());
    options.bvh.up_axis = *axis;
  }
  if (const auto roles = args.value("--roles")) {
    auto mapping = mocap::read_role_mapping(*roles);
    if (!mapping) return std::unexpected(mapping.error());
    options.roles = std::move(*mapping);
  }
  return options;
}

}  // namespace

core::Result<int> run_mocap_inspect(const Argv& argv) {
  const auto args = parse_args(argv, {"-o", "--unit", "--up", "--roles"}, {"--json"});
  if (!args) return std::unexpected(args.error());
  if (args->positional.size() != 1) {
    return core::fail(ErrorCode::kUsage, "mocap inspect needs one FILE or DIR (see eugene --help)");
  }
  const auto options = parse_options(*args);
  if (!options) return std::unexpected(options.error());

  const fs::path input = args->positional.front();
  std::error_code ec;
  const bool batch = fs::is_directory(input, ec);
  std::vector<fs::path> files{input};
  if (batch) {
    auto listed = mocap::list_bvh_files(input);
    if (!listed) return std::unexpected(listed.error());
    if (listed->empty())
      return core::fail(ErrorCode::kMissingInput, "no .bvh files in folder", input.string());
    files = std::move(*listed);
  }

  if (const auto output = args->value("-o")) {
    if (auto usable = check_output_files({*output}, files); !usable) return std::unexpected(usable.error());
  }

  const bool json = args->flag("--json");
  ordered_json clips = ordered_json::array(), errors = ordered_json::array();
  std::string text;
  for (const fs::path& file : files) {
    const auto report = mocap::inspect_clip(file, *options);
    if (!report) {
      if (!batch) return std::unexpected(report.error());
      std::fprintf(stderr, "%s\n", report.error().what().c_str());
      errors.push_back({{"file", file.string()}, {"error", report.error().what()}});
      continue;
    }
    if (json) {
      clips.push_back(report_json(*report));
    } else {
      text += (text.empty() ? "" : "\n") + report_text(*report);
    }
  }
  if (json) {
    ordered_json document = {{"clips", clips}};
    if (batch) document["errors"] = errors;
    text = document.dump(2) + "\n";
  }
  if (const auto output = args->value("-o")) {
    if (auto written = core::write_file_atomic(*output, text); !written)
      return std::unexpected(written.error());
  } else {
    std::fputs(text.c_str(), stdout);
  }
  return errors.empty() ? 0 : static_cast<int>(ErrorCode::kJobsFailed);
}

}  // namespace eugene::app
