#pragma once
// The `eugene` subcommands. Each returns its exit status, or an Error the
// dispatcher prints as one line and maps to its ErrorCode's status.

#include <string>
#include <vector>

#include "core/error.h"

namespace eugene::app {

using Argv = std::vector<std::string>;

core::Result<int> run_mocap_inspect(const Argv& argv);
core::Result<int> run_mocap_space(const Argv& argv);
core::Result<int> run_robot_inspect(const Argv& argv);
core::Result<int> run_robot_export(const Argv& argv);
core::Result<int> run_locomotion(const Argv& argv);
core::Result<int> run_plan(const Argv& argv);
core::Result<int> run_animate(const Argv& argv);
core::Result<int> run_render(const Argv& argv);
core::Result<int> run_compare(const Argv& argv);

}  // namespace eugene::app
