#include "app/job_options.h"

#include <charconv>
#include <cstdint>
#include <cstdio>

#include <nlohmann/json.hpp>

namespace eugene::app {

core::Result<jobs::JobOptions> job_options(const Args& args) {
  jobs::JobOptions options;
  options.search_path = search_path_option(args);
  if (auto roadmap = args.value("--roadmap")) options.roadmap = *roadmap;
  if (auto budget = args.value("--time-budget")) {
    auto seconds = parse_number("--time-budget", *budget);
    if (!seconds) return std::unexpected(seconds.error());
    if (!(*seconds > 0)) return core::fail(core::ErrorCode::kUsage, "--time-budget must be positive");
    options.time_budget = *seconds;
  }
  if (auto seed = args.value("--seed")) {
    std::uint64_t value = 0;
    const auto [end, error] = std::from_chars(seed->data(), seed->data() + seed->size(), value);
    if (error != std::errc{} || end != seed->data() + seed->size()) {
      return core::fail(core::ErrorCode::kUsage, "--seed: '" + *seed + "' is not a non-negative integer");
    }
    options.seed = value;
  }
  options.full_roadmap = args.flag("--full-roadmap");
  return options;
}

Progress::Progress(const Args& args) {
  if (args.flag("--quiet")) mode_ = Mode::kQuiet;
  if (args.flag("--json-progress")) mode_ = Mode::kJson;
}

core::StageContext::Listener Progress::listener() const {
  const Mode mode = mode_;
  return [mode](const std::string& name, const std::string& detail) {
    if (mode == Mode::kQuiet) return;
    if (mode == Mode::kJson) {
      std::fprintf(stderr, "%s\n", nlohmann::json({{"stage", name}, {"detail", detail}}).dump().c_str());
    } else {
      std::fprintf(stderr, "eugene: %s%s%s\n", name.c_str(), detail.empty() ? "" : ": ", detail.c_str());
    }
  };
}

}  // namespace eugene::app
