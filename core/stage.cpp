#include "core/stage.h"

#include <utility>

namespace eugene::core {

StageContext::StageContext(Listener listener) : listener_(std::move(listener)) {}

void StageContext::progress(const std::string& stage, const std::string& detail) const {
  if (listener_) listener_(stage, detail);
}

StageContext::ScopedTimer::ScopedTimer(StageContext& context, std::string row)
    : context_(&context), row_(std::move(row)), begin_(std::chrono::steady_clock::now()) {}

StageContext::ScopedTimer::ScopedTimer(ScopedTimer&& other) noexcept
    : context_(other.context_), row_(std::move(other.row_)), begin_(other.begin_) {
  other.context_ = nullptr;
}

StageContext::ScopedTimer::~ScopedTimer() {
  if (context_ == nullptr) return;
  context_->add(row_, std::chrono::duration<double>(std::chrono::steady_clock::now() - begin_).count());
}

StageContext::ScopedTimer StageContext::time(std::string row) { return ScopedTimer(*this, std::move(row)); }

void StageContext::add(const std::string& row, double seconds) { seconds_[row] += seconds; }

double StageContext::seconds(const std::string& row) const {
  const auto it = seconds_.find(row);
  return it == seconds_.end() ? 0.0 : it->second;
}

}  // namespace eugene::core
