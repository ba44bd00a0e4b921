#include "app/commands.h"

namespace eugene::app {

core::Result<int> run_mocap_inspect(const Argv&) {
  return core::fail(core::ErrorCode::kInternal, "mocap inspect: not built yet");
}

}  // namespace eugene::app
