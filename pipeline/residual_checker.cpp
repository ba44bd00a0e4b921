#include "pipeline/residual_checker.h"

#include <vector>

#include "scenes/collision_world.h"

namespace eugene::pipeline {
namespace {

using core::Quat;
using core::Transform;

struct ActorBody {
  BodyModel body;
  std::vector<scenes::Probe> probes;  // one capsule per part
};

}  // namespace

struct ResidualChecker::Impl {
  std::shared_ptr<const planning::ReducedModel> model;  // its world is the environment
  planning::ModelData data;
  std::vector<ActorBody> actors;
  std::vector<Transform> joint_world;  // scratch
};

ResidualChecker::ResidualChecker(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
ResidualChecker::ResidualChecker(ResidualChecker&&) noexcept = default;
ResidualChecker& ResidualChecker::operator=(ResidualChecker&&) noexcept = default;
ResidualChecker::~ResidualChecker() = default;

core::Result<ResidualChecker> ResidualChecker::make(const Cast& cast,
                                                    std::shared_ptr<const planning::ReducedModel> model) {
  auto data = planning::ModelData::make(*model);
  if (!data) return std::unexpected(data.error());
  std::vector<ActorBody> actors;
  for (const auto& member : cast.actors) {
    ActorBody actor{member->body(), {}};
    for (int p = 0; p < static_cast<int>(actor.body.parts().size()); ++p) {
      auto probe = scenes::Probe::make(actor.body.capsule(p));
      if (!probe) return std::unexpected(probe.error());
      actor.probes.push_back(std::move(*probe));
    }
    actors.push_back(std::move(actor));
  }
  return ResidualChecker(
      std::make_unique<Impl>(Impl{std::move(model), std::move(*data), std::move(actors), {}}));
}

const BodyModel& ResidualChecker::body(int actor) const { return impl_->actors[actor].body; }

std::optional<std::string> ResidualChecker::collision(const Animation& animation, int actor, int frame,
                                                      std::optional<BodyChain> chain) {
  const mocap::Clip& clip = animation.actors[actor].clip;
  mocap::forward_kinematics(clip.skeleton, clip.frames[frame], impl_->joint_world);
  ActorBody& body = impl_->actors[actor];
  for (int p = 0; p < static_cast<int>(body.probes.size()); ++p) {
    if (chain && body.body.parts()[p].chain != *chain) continue;
    if (auto hit =
            impl_->model->world().collides(body.probes[p], body.body.part_pose(p, impl_->joint_world))) {
      return std::string(*hit);
    }
  }
  // An arm through its own body is a residual collision too, cleared by the
  // same arm tools; the torso is not bent for it.
  if (chain == BodyChain::kSpineHead || chain == BodyChain::kLegs) return std::nullopt;
  const auto [overlap, pair] = body.body.deepest_self_overlap(impl_->joint_world, chain);
  if (overlap > kSelfContactTolerance) {
    const SelfPair& p = body.body.self_pairs()[pair];
    const BodyPart& arm = body.body.parts()[p.arm_part];
    const BodyPart& other = body.body.parts()[p.other_part];
    // Named from the tuned chain's side: the right arm hit by the left one is "own <left arm part>".
    return "own " + (chain && arm.chain != *chain ? arm.name : other.name);
  }
  return std::nullopt;
}

bool ResidualChecker::object_valid(const planning::TimedPath& timed, int frame, const Transform& pose) {
  planning::Configuration q = timed.frames[frame];
  q.object_position = pose.translation();
  q.object_rotation = Quat(pose.linear()).normalized();
  return !impl_->model->link_break(q) && !impl_->data.collision(q, false);
}

int count_colliding_frames(const Animation& animation, ResidualChecker& checker) {
  int count = 0;
  for (int f = 0; f < animation.frame_count(); ++f) {
    bool hit = false;
    for (int a = 0; a < static_cast<int>(animation.actors.size()) && !hit; ++a)
      hit = checker.collision(animation, a, f).has_value();
    count += hit;
  }
  return count;
}

}  // namespace eugene::pipeline
