// eugene robot inspect: what Eugene reads of a URDF file; eugene robot
// export: the robot alone as a GLB, at rest or sweeping its joints.

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include <nlohmann/json.hpp>

#include "app/args.h"
#include "app/commands.h"
#include "core/files.h"
#include "jobs/robot_preview.h"
#include "robots/urdf_loader.h"

namespace eugene::app {

namespace {

using nlohmann::ordered_json;
using robots::Geometry;
using robots::Joint;
using robots::JointType;
using robots::RobotModel;

const char* type_name(JointType type) {
  switch (type) {
    case JointType::kRevolute:
      return "revolute";
    case JointType::kContinuous:
      return "continuous";
    case JointType::kPrismatic:
      return "prismatic";
    case JointType::kFixed:
      break;
  }
  return "fixed";
}

// JSON has no infinity: an unbounded limit is null.
ordered_json limit_json(double value) { return std::isfinite(value) ? ordered_json(value) : ordered_json(); }

std::string limit_text(double value) {
  if (!std::isfinite(value)) return value < 0 ? "-inf" : "inf";
  char text[32];
  std::snprintf(text, sizeof text, "%.4g", value);
  return text;
}

// snprintf into a string of the size the text needs (names can be long).
template <class... Values>
std::string format(const char* pattern, Values... values) {
  const int size = std::snprintf(nullptr, 0, pattern, values...);
  std::string text(static_cast<std::size_t>(std::max(size, 0)) + 1, '\0');
  std::snprintf(text.data(), text.size(), pattern, values...);
  text.pop_back();
  return text;
}

struct Counts {
  int visuals = 0, collisions = 0, meshes = 0;
  double mass = 0.0;  // [kg]
};

Counts count(const RobotModel& model) {
  Counts counts;
  for (const robots::Link& link : model.links) {
    counts.visuals += static_cast<int>(link.visuals.size());
    counts.collisions += static_cast<int>(link.collisions.size());
    for (const auto* geometries : {&link.visuals, &link.collisions}) {
      for (const Geometry& geometry : *geometries) counts.meshes += geometry.kind == Geometry::Kind::kMesh;
    }
    if (link.inertial) counts.mass += link.inertial->mass;
  }
  return counts;
}

ordered_json robot_json(const RobotModel& model) {
  const Counts counts = count(model);
  ordered_json dofs = ordered_json::array(), mimics = ordered_json::array();
  for (const Joint& joint : model.joints) {
    if (joint.mimic) {
      mimics.push_back({{"name", joint.name},
                        {"follows", model.joints[static_cast<std::size_t>(joint.mimic->joint)].name},
                        {"multiplier", joint.mimic->multiplier},
                        {"offset", joint.mimic->offset}});
    }
    if (joint.dof < 0) continue;
    dofs.push_back({{"name", joint.name},
                    {"type", type_name(joint.type)},
                    {"line", joint.line},
                    {"lower", limit_json(joint.limits.lower)},
                    {"upper", limit_json(joint.limits.upper)},
                    {"velocity", limit_json(joint.limits.velocity)},
                    {"effort", limit_json(joint.limits.effort)}});
  }
  return {{"file", model.file.string()},
          {"name", model.name},
          {"root_link", model.links[static_cast<std::size_t>(model.root_link)].name},
          {"links", model.links.size()},
          {"joints", model.joints.size()},
          {"dof", model.dof_count()},
          {"mass_kg", counts.mass},
          {"visuals", counts.visuals},
          {"collisions", counts.collisions},
          {"meshes", counts.meshes},
          {"dofs", dofs},
          {"mimic_joints", mimics}};
}

std::string robot_text(const RobotModel& model) {
  const Counts counts = count(model);
  std::string text = model.file.string() + "\n";
  text += format(
      "  robot      %s, root link %s\n  links      %zu (%.2f kg), joints %zu, %d degrees of freedom\n"
      "  geometry   %d visual, %d collision (%d meshes)\n",
      model.name.c_str(), model.links[static_cast<std::size_t>(model.root_link)].name.c_str(),
      model.links.size(), counts.mass, model.joints.size(), model.dof_count(), counts.visuals,
      counts.collisions, counts.meshes);
  text += "      #  joint                           type         lower      upper   velocity     effort\n";
  for (int d = 0; d < model.dof_count(); ++d) {
    const Joint& joint =
        model.joints[static_cast<std::size_t>(model.dof_joints[static_cast<std::size_t>(d)])];
    text +=
        format("    %3d  %-30s  %-10s  %9s  %9s  %9s  %9s\n", d, joint.name.c_str(), type_name(joint.type),
               limit_text(joint.limits.lower).c_str(), limit_text(joint.limits.upper).c_str(),
               limit_text(joint.limits.velocity).c_str(), limit_text(joint.limits.effort).c_str());
  }
  for (const Joint& joint : model.joints) {
    if (!joint.mimic) continue;
    text +=
        format("  mimic      %s = %.4g * %s + %.4g\n", joint.name.c_str(), joint.mimic->multiplier,
               model.joints[static_cast<std::size_t>(joint.mimic->joint)].name.c_str(), joint.mimic->offset);
  }
  return text;
}

}  // namespace

core::Result<int> run_robot_inspect(const Argv& argv) {
  const auto args = parse_args(argv, {"-o", "--search-path"}, {"--json"});
  if (!args) return std::unexpected(args.error());
  if (args->positional.size() != 1)
    return core::fail(core::ErrorCode::kUsage, "robot inspect needs one URDF file (see eugene --help)");
  const std::filesystem::path input = args->positional.front();
  if (const auto output = args->value("-o")) {
    if (auto usable = check_output_files({*output}, {input}); !usable) return std::unexpected(usable.error());
  }
  auto model = robots::load_urdf(input, {.search_path = search_path_option(*args)});
  if (!model) return std::unexpected(model.error());
  const std::string text = args->flag("--json") ? robot_json(*model).dump(2) + "\n" : robot_text(*model);
  if (const auto output = args->value("-o")) {
    if (auto written = core::write_file_atomic(*output, text); !written)
      return std::unexpected(written.error());
  } else {
    std::fputs(text.c_str(), stdout);
  }
  return 0;
}

core::Result<int> run_robot_export(const Argv& argv) {
  const auto args = parse_args(argv, {"-o", "--search-path", "--sweep", "--trajectory"}, {});
  if (!args) return std::unexpected(args.error());
  if (args->positional.size() != 1 || !args->value("-o"))
    return core::fail(core::ErrorCode::kUsage,
                      "robot export needs one URDF file and -o OUT.glb (see eugene --help)");
  const std::filesystem::path input = args->positional.front(), output = *args->value("-o");
  std::vector<std::string> outputs{output.string()};
  std::optional<std::filesystem::path> trajectory;
  if (const auto file = args->value("--trajectory")) {
    trajectory = *file;
    outputs.push_back(*file);
  }
  if (auto usable = check_output_files(outputs, {input}); !usable) return std::unexpected(usable.error());
  jobs::RobotPreviewSettings settings;
  settings.search_path = search_path_option(*args);
  if (const auto sweep = args->value("--sweep")) {
    auto seconds = parse_number("--sweep", *sweep);
    if (!seconds) return std::unexpected(seconds.error());
    if (!(*seconds >= 0.0 && *seconds <= 60.0))
      return core::fail(core::ErrorCode::kUsage, "--sweep takes 0 to 60 seconds per joint");
    settings.seconds_per_joint = *seconds;
  }
  if (auto written = jobs::write_robot_preview(input, settings, output, trajectory); !written)
    return std::unexpected(written.error());
  return 0;
}

}  // namespace eugene::app
