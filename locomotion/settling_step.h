#pragma once
// Settling steps: a walker that stops freezes its step where it is (the
// phase holds once the standing blend dominates), so the feet stay a
// shortened stride apart while the pose blends to standing, and the legs of
// the standing pose reach them only on tiptoe. A person who stops brings the
// feet together instead. Over each run of standing frames entered from
// walking, a foot planted farther than kSettleDistance from where the
// standing pose puts it (the blend's ankle on the run's last frame at rest,
// the pelvis where the trajectory stops), or one locking cannot keep on the
// floor there, leaves the floor for one step while the other foot stays
// planted: the farther foot first, landing as the trajectory comes to rest
// where the frames before allow it (both feet down), then the other if it
// is off too and the run is long enough. Foot locking (foot_lock.h) makes
// the step: the swing goes from the old pin to the new contact's, whose pins
// come from the blend's standing feet, clear of the floor.

#include <vector>

#include "locomotion/foot_lock.h"
#include "locomotion/quality.h"
#include "locomotion/trajectory.h"
#include "mocap/roles.h"

namespace eugene::locomotion {

// [m] a standing foot this far from its standing place on the floor steps to it.
constexpr double kSettleDistance = 0.05;
// [s] the time a settling step is off the floor.
constexpr double kSettleStepDuration = 0.45;

struct SettlingStep {
  int foot = 0;             // 0 left, 1 right
  int first = 0, last = 0;  // frames off the floor, inclusive
  double distance = 0.0;    // [m] on the floor, from its pin to its standing place
};

// The steps of every standing run. `standing[f]` is 1 on frames standing
// still; `blended` the world poses before locking; `locker` planned on them
// with the contacts as they are (its targets give where each foot is
// pinned); `trajectory` the walk's, for its speeds and frame rate.
std::vector<SettlingStep> settling_steps(const std::vector<unsigned char>& standing,
                                         const std::vector<WorldPose>& blended, const FootLocker& locker,
                                         const mocap::JointRoles& roles, const Trajectory& trajectory);

// Un-plants each step's foot on its frames, so that locking plans a swing
// and a new contact, and takes those frames out of the foot's DESIGN §5
// contacts: the blend has the foot still on the floor there (it is
// standing), but the output lifts it clear and moves it, a step rather than
// a skid.
void lift_for_steps(const std::vector<SettlingStep>& steps, std::vector<FootPlant>& plants,
                    JointContacts& contacts);

}  // namespace eugene::locomotion
