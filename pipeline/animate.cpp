#include "pipeline/animate.h"

#include <algorithm>

#include "kinematics/grasp.h"

namespace eugene::pipeline {
namespace {

int hand_index(scenes::Hand hand) { return hand == scenes::Hand::kLeft ? 0 : 1; }

const double kOutwardStep = core::deg_to_rad(1.0);       // [rad] swivel search step
const double kMaxOutwardTurn = core::deg_to_rad(120.0);  // [rad]

}  // namespace

double ActorAnimation::max_grasp_error() const {
  double worst = 0.0;
  for (const HandTrack& hand : hands)
    for (double e : hand.error) worst = std::max(worst, e);
  return worst;
}

int HandTrack::frames_beyond_limits() const {
  return static_cast<int>(std::count(beyond_limits.begin(), beyond_limits.end(), 1));
}

core::Result<Animation> animate(const planning::TimedPath& timed, const scenes::Scene& scene,
                                const Cast& cast, core::StageContext& context) {
  Animation animation;
  animation.fps = timed.fps;
  for (const planning::Configuration& q : timed.frames) {
    core::Transform pose = core::Transform::Identity();
    pose.linear() = q.object_rotation.toRotationMatrix();
    pose.translation() = q.object_position;
    animation.object.push_back(pose);
  }
  {
    const auto timer = context.time("locomotion");
    for (std::size_t a = 0; a < scene.actors.size(); ++a) {
      auto actor = cast.actor(static_cast<int>(a)).animate(timed.actors[a]);
      if (!actor) return std::unexpected(actor.error());
      actor->clip.name = scene.actors[a].name;
      animation.actors.push_back(std::move(*actor));
    }
  }

  const auto timer = context.time("manipulation");
  for (const scenes::Grasp& grasp : scene.object.grasps) {
    if (cast.actor(grasp.actor).arm(grasp.hand) == nullptr) {
      return core::bad_input(scene.file.string(), scene.object.line,
                             "object: '" + scene.actors[grasp.actor].name + "' has no arm for its " +
                                 (grasp.hand == scenes::Hand::kLeft ? "left" : "right") + " grasp");
    }
    HandTrack& hand = animation.actors[grasp.actor].hands[hand_index(grasp.hand)];
    hand.holds = true;
    hand.grasp = grasp;
  }
  const int frames = animation.frame_count();
  for (std::size_t a = 0; a < animation.actors.size(); ++a) {
    ActorAnimation& actor = animation.actors[a];
    for (auto& hand : actor.hands) {
      if (!hand.holds) continue;
      hand.swivel.assign(frames, 0.0);
      hand.error.assign(frames, 0.0);
      hand.beyond_limits.assign(frames, 0);
    }
    for (int f = 0; f < frames; ++f) resolve_grasps(animation, cast, static_cast<int>(a), f, true);
    for (auto& hand : actor.hands)
      if (hand.holds) bridge_infeasible_runs(animation, cast, static_cast<int>(a), hand, 0, frames - 1);
  }
  return animation;
}

namespace {

// An elbow tucked in by the swivel's continuity can put the arm through the
// belly when the object turns against the body; the elbow is then turned out,
// to the nearest swivel either way that keeps the arm out of the body (the
// hand stays on its grasp), so the next frame follows from there.
void keep_arm_out_of_body(Animation& animation, const Cast& cast, int actor, int frame, HandTrack& hand) {
  ActorAnimation& animated = animation.actors[actor];
  const Actor& member = cast.actor(actor);
  const kinematics::SkeletonArm& arm = *member.arm(hand.grasp.hand);
  const BodyChain chain = hand.grasp.hand == scenes::Hand::kLeft ? BodyChain::kLeftArm : BodyChain::kRightArm;
  const mocap::Skeleton& skeleton = animated.clip.skeleton;
  const core::Transform palm = palm_world(animation.object[frame], hand.grasp);
  std::vector<core::Transform> world;
  auto overlap = [&](const mocap::Pose& pose) {
    mocap::forward_kinematics(skeleton, pose, world);
    return member.body().deepest_self_overlap(world, chain).first;
  };
  if (overlap(animated.clip.frames[frame]) <= kSelfContactTolerance) return;
  for (int k = 1; k * kOutwardStep <= kMaxOutwardTurn; ++k) {
    for (double sign : {1.0, -1.0}) {
      mocap::Pose trial = animated.clip.frames[frame];
      const kinematics::GraspResult result =
          kinematics::solve_grasp(arm, skeleton, palm, hand.swivel[frame] + sign * k * kOutwardStep, trial);
      if (result.status != kinematics::ArmIkStatus::kOk || overlap(trial) > kSelfContactTolerance) continue;
      animated.clip.frames[frame] = trial;
      hand.swivel[frame] = result.swivel;
      hand.error[frame] = result.error;
      return;
    }
  }
}

}  // namespace

void resolve_grasps(Animation& animation, const Cast& cast, int actor, int frame, bool arms_out_of_body) {
  ActorAnimation& animated = animation.actors[actor];
  const Actor& member = cast.actor(actor);
  const mocap::Skeleton& skeleton = animated.clip.skeleton;
  std::vector<core::Transform> previous;
  if (frame > 0) mocap::forward_kinematics(skeleton, animated.clip.frames[frame - 1], previous);
  for (int h = 0; h < 2; ++h) {
    HandTrack& hand = animated.hands[h];
    if (!hand.holds) continue;
    const kinematics::SkeletonArm& arm = *member.arm(hand.grasp.hand);
    const core::Transform palm = palm_world(animation.object[frame], hand.grasp);
    mocap::Pose& pose = animated.clip.frames[frame];
    // Elbow-down to begin with, then where the elbow was.
    const kinematics::GraspResult result =
        frame > 0 ? kinematics::follow_grasp(arm, skeleton, palm, previous[arm.elbow].translation(), pose)
                  : kinematics::solve_grasp(arm, skeleton, palm, 0.0, pose);
    hand.swivel[frame] = result.swivel;
    hand.error[frame] = result.error;
    hand.beyond_limits[frame] = result.status == kinematics::ArmIkStatus::kNoFeasibleSwivel;
    if (arms_out_of_body && !hand.beyond_limits[frame])
      keep_arm_out_of_body(animation, cast, actor, frame, hand);
  }
}

// Where no swivel is within the limits the IK keeps the elbow where it was,
// so the swivel drifts and jumps back when the limits allow it again; instead
// the run is bridged: the swivel goes linearly from the last feasible value
// before it to the first after it (the motion is known in advance).
void bridge_infeasible_runs(Animation& animation, const Cast& cast, int actor, HandTrack& hand, int from,
                            int to) {
  ActorAnimation& animated = animation.actors[actor];
  const kinematics::SkeletonArm& arm = *cast.actor(actor).arm(hand.grasp.hand);
  const int frames = animation.frame_count();
  const int end = std::min(frames - 1, to);
  for (int first = std::max(0, from); first <= end;) {
    if (!hand.beyond_limits[first]) {
      ++first;
      continue;
    }
    // A run is cut at the window's ends: frames outside it stay as they are
    // and their swivels are the values bridged to.
    int last = first;
    while (last + 1 <= end && hand.beyond_limits[last + 1]) ++last;
    const double before =
        first > 0 ? hand.swivel[first - 1] : hand.swivel[last + 1 < frames ? last + 1 : first];
    const double after = last + 1 < frames ? hand.swivel[last + 1] : before;
    for (int f = first; f <= last; ++f) {
      const double t = static_cast<double>(f - first + 1) / (last - first + 2);
      const kinematics::GraspResult result =
          kinematics::solve_grasp(arm, animated.clip.skeleton, palm_world(animation.object[f], hand.grasp),
                                  (1 - t) * before + t * after, animated.clip.frames[f], true);
      hand.swivel[f] = result.swivel;
      hand.error[f] = result.error;
    }
    first = last + 1;
  }
}

}  // namespace eugene::pipeline
