#pragma once
// The residual-collision check of the tuning stage (thesis 4.3.3.3): every
// actor's body as capsules against the environment — the collision world of
// the run's one reduced model — and the carried object against it and the
// carriers' reach.

#include <memory>
#include <optional>
#include <string>

#include "core/error.h"
#include "core/geometry.h"
#include "pipeline/animation.h"
#include "pipeline/body_model.h"
#include "pipeline/cast.h"
#include "planning/reduced_model.h"
#include "planning/timing.h"

namespace eugene::pipeline {

// The environment (the run's reduced model's world) and every actor's body.
class ResidualChecker {
 public:
  static core::Result<ResidualChecker> make(const Cast& cast,
                                            std::shared_ptr<const planning::ReducedModel> model);
  ResidualChecker(ResidualChecker&&) noexcept;
  ResidualChecker& operator=(ResidualChecker&&) noexcept;
  ~ResidualChecker();

  // The first environment body that a part of `chain` (or any chain, when
  // nullopt) of actor `actor` touches at frame `frame`, or, for an arm (or
  // nullopt), "own <part>" when the arm enters its own body by more than
  // kSelfContactTolerance; nullopt when neither.
  std::optional<std::string> collision(const Animation& animation, int actor, int frame,
                                       std::optional<BodyChain> chain = std::nullopt);
  // True when the object at `pose` [world] touches nothing and every grasp
  // lies in its carrier's reach, the actors being where frame `frame` has them.
  bool object_valid(const planning::TimedPath& timed, int frame, const core::Transform& pose);
  const BodyModel& body(int actor) const;

 private:
  struct Impl;
  explicit ResidualChecker(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

// Frames [0, n) where any actor's body touches the environment or an arm
// its own body: the independent dense pass of the result (no margin, every
// part, every frame).
int count_colliding_frames(const Animation& animation, ResidualChecker& checker);

}  // namespace eugene::pipeline
