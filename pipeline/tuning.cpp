#include "pipeline/tuning.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <set>

#include "kinematics/grasp.h"
#include "scenes/collision_world.h"

namespace eugene::pipeline {
namespace {

using core::Quat;
using core::Transform;
using core::Vec3;

constexpr double kGraspTolerance = 1e-3;  // [m] a hand further than this from its grasp frame has let go

struct Block {
  int first = 0, last = 0;
  std::string obstacle;
};

// 1 inside [first, last], a smoothstep ramp over `blend` frames on each side, 0 beyond.
double profile(int f, const Block& block, int blend) {
  if (f >= block.first && f <= block.last) return 1.0;
  const int d = f < block.first ? block.first - f : f - block.last;
  if (d > blend) return 0.0;
  return core::smoothstep(1.0 - static_cast<double>(d) / (blend + 1));
}

int hand_slot(BodyChain chain) { return chain == BodyChain::kLeftArm ? 0 : 1; }

}  // namespace

namespace {

// The tuning of one actor's blocks; every change goes through a trial on a
// copy of the frames it touches, so a failed attempt leaves nothing behind.
class Tuner {
 public:
  Tuner(Animation& animation, const planning::TimedPath& timed, const Cast& cast, ResidualChecker& checker,
        core::Rng& rng, const TuningSettings& settings)
      : animation_(animation),
        timed_(timed),
        cast_(cast),
        checker_(checker),
        rng_(rng),
        settings_(settings),
        blend_(std::max(1, static_cast<int>(std::lround(settings.blend * animation.fps)))) {}

  void run(TuningReport& report) {
    for (int a = 0; a < static_cast<int>(animation_.actors.size()); ++a) {
      // The spine first: bending it moves the arms, which are tuned after.
      for (BodyChain chain :
           {BodyChain::kSpineHead, BodyChain::kLeftArm, BodyChain::kRightArm, BodyChain::kLegs}) {
        for (const Block& block : blocks(a, chain)) report.actions.push_back(solve(a, chain, block, report));
      }
    }
    // Hands that cannot reach their grasp frame (the planner's reach shell
    // is a model; the animated shoulder sways): the object is re-sampled
    // nearby, as for a grasp chain the arms cannot solve.
    for (int a = 0; a < static_cast<int>(animation_.actors.size()); ++a) {
      for (int h = 0; h < 2; ++h) {
        const BodyChain chain = h == 0 ? BodyChain::kLeftArm : BodyChain::kRightArm;
        for (const Block& block : reach_blocks(a, h))
          report.actions.push_back(reach(a, chain, block, report));
      }
    }
  }

 private:
  struct Saved {
    int first = 0;
    std::vector<std::vector<mocap::Pose>> poses;  // per actor, frames first..
    std::vector<std::array<std::vector<double>, 2>> swivel, error;
    std::vector<std::array<std::vector<unsigned char>, 2>> beyond_limits;
    std::vector<Transform> object;
  };

  int frames() const { return animation_.frame_count(); }
  int lo(const Block& b) const { return std::max(0, b.first - blend_); }
  int hi(const Block& b) const { return std::min(frames() - 1, b.last + blend_); }

  std::vector<Block> blocks(int actor, BodyChain chain) {
    std::vector<Block> found;
    for (int f = 0; f < frames(); ++f) {
      auto hit = checker_.collision(animation_, actor, f, chain);
      if (!hit) continue;
      if (!found.empty() && f - found.back().last <= settings_.merge_gap) {
        found.back().last = f;
      } else {
        found.push_back({f, f, *hit});
      }
    }
    return found;
  }

  std::vector<Block> reach_blocks(int actor, int slot) const {
    std::vector<Block> found;
    const HandTrack& hand = animation_.actors[actor].hands[slot];
    if (!hand.holds) return found;
    for (int f = 0; f < frames(); ++f) {
      if (hand.error[f] <= kGraspTolerance) continue;
      if (!found.empty() && f - found.back().last <= settings_.merge_gap) {
        found.back().last = f;
      } else {
        found.push_back({f, f, "out of reach"});
      }
    }
    return found;
  }

  TuningAction reach(int actor, BodyChain chain, const Block& block, TuningReport& report) {
    actor_ = actor, chain_ = chain;
    TuningAction action{actor, chain, block.first, block.last, block.obstacle, "unsolved", 0.0};
    const int grow_step = std::max(1, blend_ / 3);
    for (int grow = 0; grow <= 3 * blend_; grow += grow_step) {
      const Block b{std::max(0, block.first - grow), std::min(frames() - 1, block.last + grow),
                    block.obstacle};
      if (auto shift = move_object(b)) {
        action.method = "object re-sampling", action.amount = *shift, action.first = b.first,
        action.last = b.last;
        return action;
      }
    }
    mark_unsolved(block, report);
    return action;
  }

  void mark_unsolved(const Block& block, TuningReport& report) const {
    std::set<int> pieces(report.unsolved_pieces.begin(), report.unsolved_pieces.end());
    for (int f = block.first; f <= block.last; ++f) pieces.insert(timed_.piece[f]);
    report.unsolved_pieces.assign(pieces.begin(), pieces.end());
  }

  Saved save(int first, int last) const {
    Saved s;
    s.first = first;
    for (const ActorAnimation& actor : animation_.actors) {
      s.poses.emplace_back(actor.clip.frames.begin() + first, actor.clip.frames.begin() + last + 1);
      std::array<std::vector<double>, 2> sw, er;
      std::array<std::vector<unsigned char>, 2> beyond;
      for (int h = 0; h < 2; ++h) {
        const HandTrack& hand = actor.hands[h];
        if (!hand.holds) continue;
        sw[h].assign(hand.swivel.begin() + first, hand.swivel.begin() + last + 1);
        er[h].assign(hand.error.begin() + first, hand.error.begin() + last + 1);
        beyond[h].assign(hand.beyond_limits.begin() + first, hand.beyond_limits.begin() + last + 1);
      }
      s.swivel.push_back(sw), s.error.push_back(er), s.beyond_limits.push_back(beyond);
    }
    s.object.assign(animation_.object.begin() + first, animation_.object.begin() + last + 1);
    return s;
  }

  void restore(const Saved& s) {
    for (std::size_t a = 0; a < animation_.actors.size(); ++a) {
      ActorAnimation& actor = animation_.actors[a];
      std::copy(s.poses[a].begin(), s.poses[a].end(), actor.clip.frames.begin() + s.first);
      for (int h = 0; h < 2; ++h) {
        if (!actor.hands[h].holds) continue;
        std::copy(s.swivel[a][h].begin(), s.swivel[a][h].end(), actor.hands[h].swivel.begin() + s.first);
        std::copy(s.error[a][h].begin(), s.error[a][h].end(), actor.hands[h].error.begin() + s.first);
        std::copy(s.beyond_limits[a][h].begin(), s.beyond_limits[a][h].end(),
                  actor.hands[h].beyond_limits.begin() + s.first);
      }
    }
    std::copy(s.object.begin(), s.object.end(), animation_.object.begin() + s.first);
  }

  // Per frame and actor, a bit per chain (BodyChain order) that touches the
  // environment: what a change must not make worse for the other actors.
  using Hits = std::vector<std::vector<unsigned>>;
  Hits hits(int first, int last) {
    Hits h(last - first + 1, std::vector<unsigned>(animation_.actors.size(), 0));
    for (int f = first; f <= last; ++f)
      for (int a = 0; a < static_cast<int>(animation_.actors.size()); ++a)
        for (BodyChain chain : {BodyChain::kSpineHead, BodyChain::kLeftArm, BodyChain::kRightArm})
          if (checker_.collision(animation_, a, f, chain)) h[f - first][a] |= 1u << static_cast<int>(chain);
    return h;
  }

  // Whether frames [first, last] are clear for what tuning may change: the
  // tuned chain, no new contact of any other chain (its own blocks are solved
  // in their turn: both arms in the belly are two blocks, neither of which
  // could clear both), every hand on its grasp.
  bool clear(int first, int last, const Hits& before) {
    const Hits after = hits(first, last);
    for (int f = first; f <= last; ++f) {
      for (int a = 0; a < static_cast<int>(animation_.actors.size()); ++a) {
        const unsigned tuned = a == actor_ ? 1u << static_cast<int>(chain_) : 0u;
        const unsigned allowed = before[f - first][a] & ~tuned;
        if (after[f - first][a] & ~allowed) return false;
        for (const HandTrack& hand : animation_.actors[a].hands)
          if (hand.holds && hand.error[f] > kGraspTolerance) return false;
      }
    }
    return true;
  }

  // A change of frame f by weight w; false when it made the frame invalid
  // in a way the collision check does not see (an object outside reach).
  using Change = std::function<bool(int, double)>;

  // Whether the change clears the block at full weight; nothing is kept.
  bool clears(const Block& block, const Change& change) {
    const Saved saved = save(block.first, block.last);
    const Hits before = hits(block.first, block.last);
    bool ok = true;
    for (int f = block.first; f <= block.last; ++f) ok = change(f, 1.0) && ok;
    bridge_all(block.first, block.last);
    ok = ok && clear(block.first, block.last, before);
    restore(saved);
    return ok;
  }

  // Applies the change over the block, blended in and out, and keeps it when
  // everything is clear afterwards; otherwise the frames are put back.
  bool apply(const Block& block, const Change& change) {
    const int first = lo(block), last = hi(block);
    const Saved saved = save(first, last);
    const Hits before = hits(first, last);
    const std::vector<std::vector<double>> steps_before = largest_steps(first, last);
    bool ok = true;
    for (int f = first; f <= last; ++f) ok = change(f, profile(f, block, blend_)) && ok;
    bridge_all(first, last);
    if (ok && clear(first, last, before) && no_new_pop(first, last, steps_before)) return true;
    restore(saved);
    return false;
  }

  // Re-solved arms that found no feasible swivel in frames first..last are
  // bridged, as the manipulation stage does.
  void bridge_all(int first, int last) {
    for (int a = 0; a < static_cast<int>(animation_.actors.size()); ++a) {
      for (HandTrack& hand : animation_.actors[a].hands)
        if (hand.holds) bridge_infeasible_runs(animation_, cast_, a, hand, first, last);
    }
  }

  // Per actor and joint, the largest frame-to-frame rotation [rad] over
  // frames first - 1 .. last + 1.
  std::vector<std::vector<double>> largest_steps(int first, int last) const {
    std::vector<std::vector<double>> largest;
    for (const ActorAnimation& actor : animation_.actors) {
      std::vector<double>& steps = largest.emplace_back(actor.clip.skeleton.joints.size(), 0.0);
      for (int f = std::max(1, first); f <= std::min(frames() - 1, last + 1); ++f) {
        const mocap::Pose& a = actor.clip.frames[f - 1];
        const mocap::Pose& b = actor.clip.frames[f];
        for (std::size_t j = 0; j < steps.size(); ++j)
          steps[j] = std::max(steps[j], core::rotation_angle_between(a.rotations[j], b.rotations[j]));
      }
    }
    return largest;
  }

  // A change may not make any joint move faster between frames than it did
  // there before, beyond the largest step of the walk itself: no pop.
  bool no_new_pop(int first, int last, const std::vector<std::vector<double>>& before) const {
    const std::vector<std::vector<double>> after = largest_steps(first, last);
    for (std::size_t a = 0; a < after.size(); ++a) {
      const auto& walked = animation_.actors[a].locomotion;
      const double walk = walked ? walked->report.max_joint_step_rad : 0.0;
      for (std::size_t j = 0; j < after[a].size(); ++j)
        if (after[a][j] > std::max(before[a][j], walk) + 1e-9) return false;
    }
    return true;
  }

  // Smallest x in (0, max] for which test(x) holds, assuming monotonicity; nullopt when test(max) fails.
  static std::optional<double> smallest(double max, const std::function<bool(double)>& test) {
    if (!test(max)) return std::nullopt;
    double bad = 0.0, good = max;
    for (int i = 0; i < 10; ++i) {
      const double mid = 0.5 * (bad + good);
      (test(mid) ? good : bad) = mid;
    }
    return good;
  }

  void resolve_all(int f) {
    for (int a = 0; a < static_cast<int>(animation_.actors.size()); ++a)
      resolve_grasps(animation_, cast_, a, f);
  }

  TuningAction solve(int actor, BodyChain chain, const Block& block, TuningReport& report) {
    actor_ = actor, chain_ = chain;
    TuningAction action{actor, chain, block.first, block.last, block.obstacle, "unsolved", 0.0};
    // An earlier block's change may have cleared this one already.
    bool still = false;
    for (int f = block.first; f <= block.last && !still; ++f)
      still = checker_.collision(animation_, actor, f, chain).has_value();
    if (!still) {
      action.method = "cleared by an earlier change";
      return action;
    }
    // A change that clears the block may hit something while it blends in
    // (a head bending forward meets the bar early): the block then grows
    // so that the change is complete sooner and released later.
    const int grow_step = std::max(1, blend_ / 3);
    for (int grow = 0; grow <= 3 * blend_ && action.method == "unsolved"; grow += grow_step) {
      const Block b{std::max(0, block.first - grow), std::min(frames() - 1, block.last + grow),
                    block.obstacle};
      if (chain == BodyChain::kSpineHead) {
        if (auto bend = bend_spine(actor, b)) action.method = "spine-head bend", action.amount = *bend;
      } else if (chain != BodyChain::kLegs) {
        const HandTrack& hand = animation_.actors[actor].hands[hand_slot(chain)];
        if (hand.holds) {
          if (auto turn = swivel(actor, chain, b)) {
            action.method = "swivel", action.amount = *turn;
          } else if (auto shift = move_object(b)) {
            action.method = "object re-sampling", action.amount = *shift;
          }
        } else if (auto warp = warp_free_arm(actor, chain, b)) {
          action.method = "random + warp", action.amount = *warp;
        }
      } else {
        break;
      }
      if (action.method != "unsolved") action.first = b.first, action.last = b.last;
    }
    if (action.method == "unsolved") mark_unsolved(block, report);
    return action;
  }

  std::optional<double> swivel(int actor, BodyChain chain, const Block& block) {
    ActorAnimation& animated = animation_.actors[actor];
    HandTrack& hand = animated.hands[hand_slot(chain)];
    const kinematics::SkeletonArm& arm = *cast_.actor(actor).arm(hand.grasp.hand);
    const std::vector<double> original = hand.swivel;
    auto change_by = [&](double delta) -> Change {
      return [&, delta](int f, double w) {
        const kinematics::GraspResult result =
            kinematics::solve_grasp(arm, animated.clip.skeleton, palm_world(animation_.object[f], hand.grasp),
                                    original[f] + delta * w, animated.clip.frames[f]);
        hand.swivel[f] = result.swivel;
        hand.error[f] = result.error;
        return true;
      };
    };
    // Nearest first, both ways round the shoulder–wrist axis.
    for (int k = 1; k * settings_.swivel_step <= settings_.max_swivel_change; ++k) {
      for (double sign : {1.0, -1.0}) {
        const double delta = sign * k * settings_.swivel_step;
        if (clears(block, change_by(delta)) && apply(block, change_by(delta))) return std::abs(delta);
      }
    }
    return std::nullopt;
  }

  std::optional<double> bend_spine(int actor, const Block& block) {
    ActorAnimation& animated = animation_.actors[actor];
    const mocap::JointRoles& roles = cast_.actor(actor).roles();
    std::vector<int> joints = roles.spine;
    if (roles.neck >= 0) joints.push_back(roles.neck);
    if (roles.head >= 0) joints.push_back(roles.head);
    if (joints.empty()) return std::nullopt;
    const std::vector<mocap::Pose> original = animated.clip.frames;
    // Axes in the actor's heading frame: about its left axis bends forward
    // (and back), about its forward axis sideways.
    const std::array<std::pair<Vec3, double>, 4> directions = {
        std::pair{Vec3::UnitY(), 1.0}, {Vec3::UnitX(), 1.0}, {Vec3::UnitX(), -1.0}, {Vec3::UnitY(), -1.0}};
    auto bend = [&](const Vec3& local_axis, double angle) -> Change {
      return [&, local_axis, angle](int f, double w) {
        mocap::Pose pose = original[f];
        const double heading = timed_.actors[actor].samples[f].heading;
        const Vec3 axis = Eigen::AngleAxisd(heading, Vec3::UnitZ()) * local_axis;
        const double share = angle * w / static_cast<double>(joints.size());
        for (int j : joints) {
          const std::vector<Transform> world = mocap::forward_kinematics(animated.clip.skeleton, pose);
          const int parent = animated.clip.skeleton.joints[j].parent;
          const core::Mat3 parent_rotation =
              parent >= 0 ? core::Mat3(world[parent].linear()) : core::Mat3::Identity();
          pose.rotations[j] =
              (Quat(Eigen::AngleAxisd(share, parent_rotation.transpose() * axis)) * pose.rotations[j])
                  .normalized();
        }
        animated.clip.frames[f] = pose;
        resolve_all(f);
        return true;
      };
    };
    std::optional<std::pair<Vec3, double>> best;
    for (const auto& [axis, sign] : directions) {
      const Vec3 a = axis;
      const double s = sign;
      auto angle = smallest(settings_.max_bend, [&](double x) { return clears(block, bend(a, s * x)); });
      if (angle && (!best || *angle < std::abs(best->second))) best = std::pair{a, s * *angle};
    }
    if (!best) return std::nullopt;
    if (!apply(block, bend(best->first, best->second))) return std::nullopt;
    return std::abs(best->second);
  }

  std::optional<double> move_object(const Block& block) {
    const std::vector<Transform> original = animation_.object;
    struct Offset {
      Vec3 shift;
      double yaw = 0.0;
      double size = 0.0;
    };
    std::vector<Offset> offsets;
    for (int i = 0; i < settings_.object_tries; ++i) {
      Offset o;
      o.shift = Vec3(rng_.uniform(-1, 1), rng_.uniform(-1, 1), rng_.uniform(-1, 1)) * settings_.object_shift;
      o.yaw = rng_.uniform(-1, 1) * settings_.object_turn;
      o.size = o.shift.norm() + 0.3 * std::abs(o.yaw);
      offsets.push_back(o);
    }
    std::stable_sort(offsets.begin(), offsets.end(),
                     [](const Offset& a, const Offset& b) { return a.size < b.size; });
    auto move = [&](const Offset& o) -> Change {
      return [&, o](int f, double w) {
        Transform pose = original[f];
        pose.translation() += w * o.shift;
        pose.linear() = Eigen::AngleAxisd(w * o.yaw, Vec3::UnitZ()).toRotationMatrix() * pose.linear();
        animation_.object[f] = pose;
        resolve_all(f);
        return checker_.object_valid(timed_, f, pose);
      };
    };
    for (const Offset& o : offsets) {
      if (clears(block, move(o)) && apply(block, move(o))) return o.shift.norm();
    }
    return std::nullopt;
  }

  std::optional<double> warp_free_arm(int actor, BodyChain chain, const Block& block) {
    ActorAnimation& animated = animation_.actors[actor];
    const kinematics::SkeletonArm* free_arm =
        cast_.actor(actor).arm(chain == BodyChain::kLeftArm ? scenes::Hand::kLeft : scenes::Hand::kRight);
    if (free_arm == nullptr) return std::nullopt;
    const kinematics::SkeletonArm& arm = *free_arm;
    const std::vector<mocap::Pose> original = animated.clip.frames;
    const int mid = (block.first + block.last) / 2;
    std::vector<kinematics::ArmConfiguration> candidates;
    for (int i = 0; i < settings_.random_arm_tries; ++i)
      candidates.push_back(kinematics::random_arm_configuration(arm.chain, rng_));
    auto distance = [&](const kinematics::ArmConfiguration& c) {
      const mocap::Pose& p = original[mid];
      return core::rotation_angle_between(p.rotations[arm.shoulder], c.shoulder) +
             core::rotation_angle_between(p.rotations[arm.elbow],
                                          Quat(Eigen::AngleAxisd(c.elbow_angle, arm.chain.elbow_axis))) +
             core::rotation_angle_between(p.rotations[arm.wrist], c.wrist);
    };
    std::stable_sort(candidates.begin(), candidates.end(),
                     [&](const auto& a, const auto& b) { return distance(a) < distance(b); });
    auto warp = [&](const kinematics::ArmConfiguration& c, double amount) -> Change {
      return [&, c, amount](int f, double w) {
        mocap::Pose& pose = animated.clip.frames[f];
        const double t = amount * w;
        pose.rotations[arm.shoulder] = original[f].rotations[arm.shoulder].slerp(t, c.shoulder);
        pose.rotations[arm.elbow] = original[f].rotations[arm.elbow].slerp(
            t, Quat(Eigen::AngleAxisd(c.elbow_angle, arm.chain.elbow_axis)));
        pose.rotations[arm.wrist] = original[f].rotations[arm.wrist].slerp(t, c.wrist);
        return true;
      };
    };
    for (const auto& c : candidates) {
      auto amount = smallest(1.0, [&](double x) { return clears(block, warp(c, x)); });
      if (amount && apply(block, warp(c, *amount))) return *amount;
    }
    return std::nullopt;
  }

  Animation& animation_;
  const planning::TimedPath& timed_;
  const Cast& cast_;
  ResidualChecker& checker_;
  core::Rng& rng_;
  const TuningSettings& settings_;
  int blend_;
  int actor_ = 0;                            // whose block is being solved
  BodyChain chain_ = BodyChain::kSpineHead;  // and which of its chains
};

}  // namespace

TuningReport tune(Animation& animation, const planning::TimedPath& timed, const Cast& cast,
                  ResidualChecker& checker, core::Rng& rng, const TuningSettings& settings) {
  TuningReport report;
  report.colliding_frames_before = count_colliding_frames(animation, checker);
  // Also without collisions: a hand may be off its grasp.
  Tuner(animation, timed, cast, checker, rng, settings).run(report);
  report.colliding_frames_after = count_colliding_frames(animation, checker);
  return report;
}

}  // namespace eugene::pipeline
