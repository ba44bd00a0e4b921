#include "locomotion/settling_step.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace eugene::locomotion {

namespace {

bool pinned(const FootLocker& locker, int frame, int foot) {
  const FootTarget& target = locker.target(frame, foot);
  return target.heel_pinned || target.toe_pinned;
}

}  // namespace

std::vector<SettlingStep> settling_steps(const std::vector<unsigned char>& standing,
                                         const std::vector<WorldPose>& blended, const FootLocker& locker,
                                         const mocap::JointRoles& roles, const Trajectory& trajectory) {
  const int frames = static_cast<int>(standing.size());
  const int swing = std::max(2, static_cast<int>(std::lround(kSettleStepDuration * trajectory.fps)));
  const std::array<int, 2> ankles{roles.left_leg.ankle, roles.right_leg.ankle};
  std::vector<SettlingStep> steps;
  for (int first = 0; first < frames;) {
    if (!standing[first]) {
      ++first;
      continue;
    }
    int last = first;
    while (last + 1 < frames && standing[last + 1]) ++last;
    // A walker that begins standing has its feet where the standing pose
    // puts them already; only a run entered from walking froze a step.
    if (first == 0) {
      first = last + 1;
      continue;
    }
    // Where the standing pose puts the feet: on the run's last frame at rest
    // (a start's run ends as the walker sets off). A run that never comes
    // to rest (a slow turn) keeps its feet.
    int rest = last;
    while (rest >= first && trajectory.samples[rest].v > 0.0) --rest;
    if (rest < first) {
      first = last + 1;
      continue;
    }
    std::array<SettlingStep, 2> candidates;
    for (int foot = 0; foot < 2; ++foot) {
      // A foot that locking cannot keep on the floor at rest (its pin out of
      // the standing leg's reach) steps whatever the distance.
      candidates[foot].foot = foot;
      candidates[foot].distance =
          pinned(locker, rest, foot)
              ? (locker.target(rest, foot).ankle - blended[rest].positions[ankles[foot]]).head<2>().norm()
              : std::numeric_limits<double>::infinity();
    }
    if (candidates[1].distance > candidates[0].distance) std::swap(candidates[0], candidates[1]);
    // The first step lands as the walker comes to rest where both feet have
    // been down long enough, rather than after: it may begin before the run,
    // on frames where both feet are planted.
    int stopped = first;
    while (stopped < rest && trajectory.samples[stopped].v > 0.0) ++stopped;
    int both_down = first;
    while (both_down > 0 && pinned(locker, both_down - 1, 0) && pinned(locker, both_down - 1, 1)) --both_down;
    int cursor = std::max(both_down, stopped - swing);
    if (!steps.empty()) cursor = std::max(cursor, steps.back().last + 1);
    for (SettlingStep& step : candidates) {
      // The foot lands with at least two standing frames left, so that its
      // new contact has pins, and the other foot carries the body meanwhile.
      if (step.distance <= kSettleDistance || cursor + swing + 1 > rest) break;
      bool carried = true;
      for (int f = cursor; f < cursor + swing; ++f) carried = carried && pinned(locker, f, 1 - step.foot);
      if (!carried) break;
      step.first = cursor;
      step.last = cursor + swing - 1;
      steps.push_back(step);
      cursor = step.last + 1;
    }
    first = last + 1;
  }
  return steps;
}

void lift_for_steps(const std::vector<SettlingStep>& steps, std::vector<FootPlant>& plants,
                    JointContacts& contacts) {
  for (const SettlingStep& step : steps) {
    ContactFlags& heel = step.foot == 0 ? contacts.left_heel : contacts.right_heel;
    ContactFlags& toe = step.foot == 0 ? contacts.left_toe : contacts.right_toe;
    for (int f = step.first; f <= step.last; ++f) {
      plants[f].heel[step.foot] = false;
      plants[f].toe[step.foot] = false;
      plants[f].stepping[step.foot] = true;
      if (!heel.empty()) heel[f] = 0;
      if (!toe.empty()) toe[f] = 0;
    }
  }
}

}  // namespace eugene::locomotion
