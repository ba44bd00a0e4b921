#pragma once
// The context the stages of a run report to (after Recast's rcContext):
// progress lines for a person or a farm, and wall-clock seconds per row of
// the thesis' timing tables. For reports only: no result depends on them.

#include <chrono>
#include <functional>
#include <map>
#include <string>

namespace eugene::core {

class StageContext {
 public:
  using Listener = std::function<void(const std::string& stage, const std::string& detail)>;
  explicit StageContext(Listener listener = {});

  // Tells the listener a stage begins; nothing without one.
  void progress(const std::string& stage, const std::string& detail = {}) const;

  // Adds its scope's wall-clock time to a row when it ends.
  class ScopedTimer {
   public:
    ScopedTimer(ScopedTimer&& other) noexcept;  // the other stops counting
    ScopedTimer(const ScopedTimer&) = delete;
    ScopedTimer& operator=(const ScopedTimer&) = delete;
    ScopedTimer& operator=(ScopedTimer&&) = delete;
    ~ScopedTimer();

   private:
    friend class StageContext;
    ScopedTimer(StageContext& context, std::string row);
    StageContext* context_;
    std::string row_;
    std::chrono::steady_clock::time_point begin_;
  };
  [[nodiscard]] ScopedTimer time(std::string row);

  void add(const std::string& row, double seconds);  // [s]
  double seconds(const std::string& row) const;      // [s] summed; 0 for a row never timed

 private:
  Listener listener_;
  std::map<std::string, double> seconds_;
};

}  // namespace eugene::core
