#include "tools/gaitgen/mannequin.h"

#include <string>

namespace eugene::gaitgen {

using mocap::Channel;
using mocap::Joint;
using mocap::Vec3;

MannequinDims mannequin_dims(double stature) {
  const double h = stature;
  MannequinDims d;
  d.stature = h;
  // Drillis & Contini (1966): hip 0.530 H, knee 0.285 H, ankle 0.039 H, foot
  // length 0.152 H. The split of the foot into heel, ball and toes and the hip
  // joint spacing (0.05 H either side, inside the 0.191 H hip breadth) are
  // this model's choices.
  d.hip_height = 0.530 * h;
  d.ankle_height = 0.039 * h;
  d.thigh = (0.530 - 0.285) * h;
  d.shank = (0.285 - 0.039) * h;
  d.hip_half_width = 0.050 * h;
  d.heel_back = 0.025 * h;
  d.ball_forward = 0.083 * h;
  d.toe_length = 0.044 * h;
  d.toe_height = 0.012 * h;
  return d;
}

namespace {

void add(mocap::Skeleton& skeleton, std::string name, const std::string& parent, Vec3 offset,
         std::optional<Vec3> end_site = std::nullopt) {
  Joint joint;
  joint.name = std::move(name);
  joint.parent = parent.empty() ? -1 : skeleton.find(parent);
  joint.offset = offset;
  joint.channels = parent.empty() ? std::vector<Channel>{Channel::kXpos, Channel::kYpos, Channel::kZpos,
                                                         Channel::kZrot, Channel::kXrot, Channel::kYrot}
                                  : std::vector<Channel>{Channel::kZrot, Channel::kXrot, Channel::kYrot};
  joint.end_site = end_site;
  skeleton.joints.push_back(std::move(joint));
}

}  // namespace

mocap::Skeleton mannequin_skeleton(const MannequinDims& d) {
  const double h = d.stature;
  // Heights from Drillis & Contini: shoulder 0.818 H, chin 0.870 H; upper arm
  // 0.186 H, forearm 0.146 H, hand 0.108 H, shoulder breadth 0.259 H. The
  // spine and neck joints sit at the lumbar (0.63 H), mid-thoracic (0.72 H),
  // lower cervical (0.83 H) and atlanto-occipital (0.91 H) levels.
  const double pelvis_z = 0.560 * h;
  mocap::Skeleton s;
  add(s, "pelvis", "", Vec3(0, 0, pelvis_z));
  add(s, "spine_lower", "pelvis", Vec3(0, 0, 0.630 * h - pelvis_z));
  add(s, "spine_upper", "spine_lower", Vec3(0, 0, 0.090 * h));
  add(s, "neck", "spine_upper", Vec3(0, 0, 0.110 * h));
  add(s, "head", "neck", Vec3(0, 0, 0.080 * h), Vec3(0, 0, 0.090 * h));
  for (const char* side : {"_l", "_r"}) {
    const double y = side[1] == 'l' ? 1.0 : -1.0;
    const std::string sfx = side;
    add(s, "clavicle" + sfx, "spine_upper", Vec3(0, y * 0.015 * h, 0.090 * h));
    add(s, "shoulder" + sfx, "clavicle" + sfx, Vec3(0, y * (0.1295 - 0.015) * h, 0.008 * h));
    add(s, "elbow" + sfx, "shoulder" + sfx, Vec3(0, y * 0.186 * h, 0));
    add(s, "wrist" + sfx, "elbow" + sfx, Vec3(0, y * 0.146 * h, 0), Vec3(0, y * 0.108 * h, 0));
  }
  for (const char* side : {"_l", "_r"}) {
    const double y = side[1] == 'l' ? 1.0 : -1.0;
    const std::string sfx = side;
    add(s, "hip" + sfx, "pelvis", Vec3(0, y * d.hip_half_width, d.hip_height - pelvis_z));
    add(s, "knee" + sfx, "hip" + sfx, Vec3(0, 0, -d.thigh));
    add(s, "ankle" + sfx, "knee" + sfx, Vec3(0, 0, -d.shank));
    add(s, "toe" + sfx, "ankle" + sfx, Vec3(d.ball_forward, 0, d.toe_height - d.ankle_height),
        Vec3(d.toe_length, 0, 0));
  }
  return s;
}

}  // namespace eugene::gaitgen
