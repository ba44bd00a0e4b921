#pragma once
// What `eugene plan` and `eugene animate` share on the command line: the
// job options (--search-path, --roadmap, --time-budget, --seed,
// --full-roadmap) and progress on stderr.

#include <string>

#include "app/args.h"
#include "core/error.h"
#include "core/stage.h"
#include "jobs/scene_job.h"

namespace eugene::app {

// kUsage for a value that is not what its option takes.
core::Result<jobs::JobOptions> job_options(const Args& args);

// Progress on stderr as a stage context's listener: a line per stage, one
// JSON object a line for farms (--json-progress), or nothing (--quiet).
class Progress {
 public:
  enum class Mode { kText, kJson, kQuiet };
  explicit Progress(const Args& args);
  core::StageContext::Listener listener() const;
  bool quiet() const { return mode_ == Mode::kQuiet; }

 private:
  Mode mode_ = Mode::kText;
};

}  // namespace eugene::app
