#include "locomotion/motion_library.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <sstream>

#include "locomotion/standing_pose.h"
#include "mocap/bvh.h"

namespace eugene::locomotion {
namespace {

using core::Vec2;

bool same_hierarchy(const mocap::Skeleton& a, const mocap::Skeleton& b) {
  if (a.size() != b.size()) return false;
  for (int j = 0; j < a.size(); ++j) {
    if (a.joints[j].name != b.joints[j].name || a.joints[j].parent != b.joints[j].parent) return false;
  }
  return true;
}

core::Quat yaw(double angle) { return core::Quat(Eigen::AngleAxisd(angle, core::Vec3::UnitZ())); }

// Low percentile of a joint's height over the clip: where it rests when
// planted (the same estimate gait analysis uses).
double rest_height(const std::vector<std::vector<core::Vec3>>& positions, int joint, double percentile) {
  std::vector<double> heights;
  heights.reserve(positions.size());
  for (const auto& frame : positions) heights.push_back(frame[joint].z());
  const auto nth = heights.begin() + static_cast<long>(percentile * static_cast<double>(heights.size() - 1));
  std::nth_element(heights.begin(), nth, heights.end());
  return *nth;
}

// The arc of constant speed and turn rate through a cycle's pelvis track.
struct MeanPath {
  core::Vec2 origin = core::Vec2::Zero();  // [m, world] where the arc is at t = 0
  double heading0 = 0.0;                   // [rad] at t = 0
  double v = 0.0;                          // [m/s] along the arc
  double omega = 0.0;                      // [rad/s]

  double heading(double t) const { return heading0 + omega * t; }
  core::Vec2 displacement(double t) const {
    if (std::abs(omega) < 1e-9) return v * t * core::Vec2(std::cos(heading0), std::sin(heading0));
    const double h = heading(t);
    return (v / omega) * core::Vec2(std::sin(h) - std::sin(heading0), std::cos(heading0) - std::cos(h));
  }
  core::Vec2 at(double t) const { return origin + displacement(t); }
};

MeanPath fit_mean_path(const mocap::GaitAnalysis& gait, const mocap::GaitCycle& cycle, double fps) {
  const core::Vec2 chord = gait.root_xy[cycle.end_frame] - gait.root_xy[cycle.start_frame];
  const double turn = cycle.omega * cycle.duration;
  const double arc_over_chord = std::abs(turn) > 1e-6 ? (0.5 * turn) / std::sin(0.5 * turn) : 1.0;
  MeanPath path;
  path.omega = cycle.omega;
  path.v = chord.norm() * arc_over_chord / cycle.duration;
  // The chord of an arc points along its heading at mid-time.
  path.heading0 = std::atan2(chord.y(), chord.x()) - 0.5 * turn;
  core::Vec2 sum = core::Vec2::Zero();
  for (int f = cycle.start_frame; f <= cycle.end_frame; ++f) {
    sum += gait.root_xy[f] - path.displacement((f - cycle.start_frame) / fps);
  }
  path.origin = sum / static_cast<double>(cycle.end_frame - cycle.start_frame + 1);
  return path;
}

// Per-frame ContactBit masks of a clip.
std::vector<unsigned char> joint_contacts(const mocap::GaitAnalysis& gait, const mocap::JointRoles& roles,
                                          const std::vector<std::vector<core::Vec3>>& positions,
                                          const MotionLibrarySettings& library_settings) {
  const mocap::GaitSettings& settings = library_settings.gait;
  std::vector<unsigned char> bits(positions.size(), 0);
  struct Foot {
    const mocap::LegRoles* leg;
    const std::vector<unsigned char>* contact;
    unsigned char heel, toe;
  };
  for (const Foot& foot : {Foot{&roles.left_leg, &gait.left_contact, kLeftHeel, kLeftToe},
                           Foot{&roles.right_leg, &gait.right_contact, kRightHeel, kRightToe}}) {
    const double ankle_rest = rest_height(positions, foot.leg->ankle, settings.rest_percentile);
    const bool has_toe = foot.leg->toe >= 0;
    const double toe_rest = has_toe ? rest_height(positions, foot.leg->toe, settings.rest_percentile) : 0.0;
    for (std::size_t f = 0; f < positions.size(); ++f) {
      if (!(*foot.contact)[f]) continue;
      const double heel_up = positions[f][foot.leg->ankle].z() - ankle_rest;
      const double toe_up = has_toe ? positions[f][foot.leg->toe].z() - toe_rest : 1e9;
      bool heel = heel_up < library_settings.planted_lift;
      const bool toe = toe_up < library_settings.planted_lift;
      // A planted foot rests on something: its lower point when neither is low.
      if (!heel && !toe) heel = heel_up <= toe_up;
      bits[f] |= (heel ? foot.heel : 0) | (toe ? foot.toe : 0);
    }
  }
  return bits;
}

struct ClipCycles {
  std::vector<LibraryCycle> cycles;
  std::string note;
  double ankle_rest = 0.0, toe_rest = 0.0;
};

// The steady cycles of one clip on the phase grid.
core::Result<ClipCycles> cut_cycles(const mocap::Clip& clip, const std::string& name, bool mirrored,
                                    const mocap::JointRoles& roles, const MotionLibrarySettings& settings) {
  auto gait = analyse_gait(clip, roles, settings.gait);
  if (!gait) return std::unexpected(gait.error());
  const int joints = clip.skeleton.size();
  std::vector<std::vector<core::Vec3>> positions(clip.frames.size());
  for (std::size_t f = 0; f < clip.frames.size(); ++f)
    joint_positions(clip.skeleton, clip.frames[f], positions[f]);
  const std::vector<unsigned char> bits = joint_contacts(*gait, roles, positions, settings);

  ClipCycles out;
  const mocap::GaitSettings& gs = settings.gait;
  out.ankle_rest = 0.5 * (rest_height(positions, roles.left_leg.ankle, gs.rest_percentile) +
                          rest_height(positions, roles.right_leg.ankle, gs.rest_percentile));
  if (roles.left_leg.toe >= 0 && roles.right_leg.toe >= 0) {
    out.toe_rest = 0.5 * (rest_height(positions, roles.left_leg.toe, gs.rest_percentile) +
                          rest_height(positions, roles.right_leg.toe, gs.rest_percentile));
  }
  int unsteady = 0, excluded = 0;
  std::string first_issue;
  const int n = settings.phase_samples;
  const int pelvis = roles.pelvis;
  std::vector<core::Transform> world;
  for (int c = 0; c < static_cast<int>(gait->cycles.size()); ++c) {
    const mocap::GaitCycle& cycle = gait->cycles[c];
    if (!cycle.steady) {
      if (unsteady++ == 0) first_issue = cycle.issue;
      continue;
    }
    const bool is_excluded =
        !mirrored && std::any_of(settings.exclude_cycles.begin(), settings.exclude_cycles.end(),
                                 [&](const CycleKey& key) { return key.clip == name && key.cycle == c; });
    if (is_excluded) {
      ++excluded;
      continue;
    }
    const double period = cycle.duration;
    const double t_right = cycle.right_strike_frame >= 0
                               ? (cycle.right_strike_frame - cycle.start_frame) / clip.fps
                               : cycle.right_strike_phase * period;
    const MeanPath path = fit_mean_path(*gait, cycle, clip.fps);

    LibraryCycle lc;
    lc.clip = name;
    lc.cycle_index = c;
    lc.mirrored = mirrored;
    lc.label = name + "#" + std::to_string(c) + (mirrored ? " (mirrored)" : "");
    lc.v = cycle.v;
    lc.omega = cycle.omega;
    lc.period = period;
    lc.stride = path.v * period;
    std::vector<core::Quat> rotations(static_cast<std::size_t>((n + 1) * joints));
    std::vector<core::Vec3> offsets(static_cast<std::size_t>(n + 1));
    double facing_sum = 0.0;  // pelvis facing minus path heading, summed over samples
    lc.contacts.resize(static_cast<std::size_t>(n));
    for (int k = 0; k <= n; ++k) {
      // Piecewise-linear warp: left strike at phase 0, right strike at 0.5.
      const double phase = static_cast<double>(k) / n;
      const double t =
          phase < 0.5 ? 2.0 * phase * t_right : t_right + 2.0 * (phase - 0.5) * (period - t_right);
      const mocap::Pose pose = sample(clip, cycle.start_frame / clip.fps + t);
      forward_kinematics(clip.skeleton, pose, world);
      const double heading = path.heading(t);
      const core::Vec3 from_path =
          world[pelvis].translation() - core::Vec3(path.at(t).x(), path.at(t).y(), 0.0);
      offsets[k] = yaw(-heading) * from_path;
      offsets[k].z() = world[pelvis].translation().z();
      std::copy(pose.rotations.begin(), pose.rotations.end(), rotations.begin() + k * joints);
      rotations[k * joints + pelvis] = yaw(-heading) * core::Quat(world[pelvis].rotation());
      const core::Vec3 across =
          world[roles.left_leg.hip].translation() - world[roles.right_leg.hip].translation();
      const core::Vec3 forward = across.cross(core::Vec3::UnitZ());
      if (k < n) facing_sum += core::wrap_angle(std::atan2(forward.y(), forward.x()) - heading);
      if (k < n) {
        const int frame = std::clamp(static_cast<int>(std::lround(cycle.start_frame + t * clip.fps)),
                                     cycle.start_frame, cycle.end_frame);
        lc.contacts[k] = bits[frame];
      }
    }
    // The body faces along the path on average: an actor's habitual few
    // degrees of crab walk (or a turn's lead) would read as heading error.
    const core::Quat face_path = yaw(-facing_sum / n);
    for (int k = 0; k <= n; ++k) rotations[k * joints + pelvis] = face_path * rotations[k * joints + pelvis];
    // Close the loop: spread the end-minus-start difference over the cycle.
    lc.rotations.resize(static_cast<std::size_t>(n * joints));
    lc.pelvis_offset.resize(static_cast<std::size_t>(n));
    for (int j = 0; j < joints; ++j) {
      core::Quat start = rotations[j];
      core::Quat end = rotations[n * joints + j];
      if (start.dot(end) < 0.0) end.coeffs() *= -1.0;
      const core::Quat gap = start * end.conjugate();
      core::Quat previous = start;
      for (int k = 0; k < n; ++k) {
        core::Quat q =
            core::Quat::Identity().slerp(static_cast<double>(k) / n, gap) * rotations[k * joints + j];
        q.normalize();
        if (q.dot(previous) < 0.0) q.coeffs() *= -1.0;
        lc.rotations[k * joints + j] = q;
        previous = q;
      }
    }
    const core::Vec3 offset_gap = offsets[n] - offsets[0];
    for (int k = 0; k < n; ++k) lc.pelvis_offset[k] = offsets[k] - (static_cast<double>(k) / n) * offset_gap;
    lc.translations.assign(static_cast<std::size_t>(joints), core::Vec3::Zero());
    for (int f = cycle.start_frame; f <= cycle.end_frame; ++f) {
      for (int j = 0; j < joints; ++j) lc.translations[j] += clip.frames[f].translations[j];
    }
    for (core::Vec3& t : lc.translations) t /= static_cast<double>(cycle.end_frame - cycle.start_frame + 1);
    out.cycles.push_back(std::move(lc));
  }
  std::ostringstream note;
  if (gait->cycles.empty()) note << "no gait cycles";
  if (unsteady > 0)
    note << unsteady << " of " << gait->cycles.size() << " cycles not steady (" << first_issue << ")";
  if (excluded > 0) note << (unsteady > 0 ? "; " : "") << excluded << " excluded by settings";
  out.note = note.str();
  if (mirrored && !out.note.empty()) out.note = "mirrored: " + out.note;
  return out;
}

// Sample index of the middle of the double support that starts at the left
// heel strike, the most neutral standing moment of a cycle.
int double_support_sample(const LibraryCycle& cycle) {
  const auto both = [&](int k) {
    const unsigned char b = cycle.contacts[k];
    return (b & (kLeftHeel | kLeftToe)) && (b & (kRightHeel | kRightToe));
  };
  const int n = static_cast<int>(cycle.contacts.size());
  int first = 0;
  while (first < n && !both(first)) ++first;
  if (first == n) return 0;
  int last = first;
  while (last + 1 < n && both(last + 1)) ++last;
  return (first + last) / 2;
}

}  // namespace

core::Result<MotionLibrary> MotionLibrary::load(const std::filesystem::path& directory,
                                                const MotionLibrarySettings& settings) {
  std::error_code ec;
  if (!std::filesystem::is_directory(directory, ec)) {
    return core::fail(core::ErrorCode::kMissingInput, "motion library: not a directory", directory.string());
  }
  std::vector<std::filesystem::path> files;
  for (const auto& entry : std::filesystem::directory_iterator(directory, ec)) {
    if (entry.path().extension() == ".bvh") files.push_back(entry.path());
  }
  std::sort(files.begin(), files.end());
  std::vector<mocap::Clip> clips;
  std::vector<ClipUse> unreadable;
  std::optional<core::Error> first_unreadable;
  for (const auto& file : files) {
    auto bvh = mocap::read_bvh(file);
    if (!bvh) {
      unreadable.push_back({file.stem().string(), 0, "unreadable: " + bvh.error().what()});
      if (!first_unreadable) first_unreadable = bvh.error();
      continue;
    }
    clips.push_back(std::move(bvh->clip));
  }
  auto library = build(clips, settings);
  if (!library) {
    core::Error error = library.error();
    if (files.empty()) error.message = "motion library: no .bvh files";
    error.file = directory.string();
    // A file that could not be read is the likeliest cause: its own file and
    // line lead, the library's verdict follows.
    if (first_unreadable) {
      error.message = first_unreadable->message + " (so the motion library " + directory.string() +
                      " fails: " + error.message + "; " + std::to_string(unreadable.size()) + " of " +
                      std::to_string(files.size()) + " files unreadable)";
      error.file = first_unreadable->file;
      error.line = first_unreadable->line;
    }
    return std::unexpected(error);
  }
  library->uses_.insert(library->uses_.end(), unreadable.begin(), unreadable.end());
  return library;
}

core::Result<MotionLibrary> MotionLibrary::build(const std::vector<mocap::Clip>& clips,
                                                 const MotionLibrarySettings& settings) {
  if (settings.phase_samples < 8) {
    return core::fail(core::ErrorCode::kBadInput, "motion library: phase_samples must be at least 8");
  }
  MotionLibrary library;
  library.phase_samples_ = settings.phase_samples;

  // Clips grouped by skeleton, each group's cycles cut with the joint roles
  // of its first clip; the library is the group with the most usable cycles
  // (the first such in file order), not whichever skeleton sorts first.
  struct SkeletonGroup {
    const mocap::Clip* reference = nullptr;
    std::optional<mocap::JointRoles> roles;
    std::string roles_problem;
    int cycles = 0;
  };
  struct ClipResult {
    ClipUse use;
    int group = -1;  // -1: not cut (excluded, unusable)
    std::vector<LibraryCycle> cycles;
    double ankle_rest = 0.0, toe_rest = 0.0;
    bool rest_measured = false;
  };
  std::vector<SkeletonGroup> groups;
  std::vector<ClipResult> results;
  for (const mocap::Clip& clip : clips) {
    ClipResult result{{clip.name, 0, {}}, -1, {}, 0.0, 0.0, false};
    const bool excluded = std::find(settings.exclude_clips.begin(), settings.exclude_clips.end(),
                                    clip.name) != settings.exclude_clips.end();
    if (excluded) {
      result.use.note = "excluded by settings";
    } else if (std::string reason = clip.validate(); !reason.empty()) {
      result.use.note = "unusable clip: " + reason;
    } else {
      auto group = std::find_if(groups.begin(), groups.end(), [&](const SkeletonGroup& g) {
        return same_hierarchy(g.reference->skeleton, clip.skeleton);
      });
      if (group == groups.end()) {
        SkeletonGroup made;
        made.reference = &clip;
        if (auto roles = find_roles(clip.skeleton, settings.roles)) {
          made.roles = *roles;
        } else {
          made.roles_problem = "joint roles missing: " + roles.error().message;
        }
        groups.push_back(std::move(made));
        group = groups.end() - 1;
      }
      result.group = static_cast<int>(group - groups.begin());
      if (!group->roles) {
        result.use.note = group->roles_problem;
      } else {
        std::vector<std::string> notes;
        for (bool mirrored : {false, true}) {
          if (mirrored && !settings.add_mirrored) continue;
          auto cut = mirrored ? cut_cycles(mirror(clip), clip.name, true, *group->roles, settings)
                              : cut_cycles(clip, clip.name, false, *group->roles, settings);
          if (!cut) {
            notes.push_back("gait analysis failed: " + cut.error().message);
            break;
          }
          if (!cut->note.empty()) notes.push_back(cut->note);
          if (!mirrored) {
            result.ankle_rest = cut->ankle_rest;
            result.toe_rest = cut->toe_rest;
            result.rest_measured = true;
          }
          result.use.cycles_used += static_cast<int>(cut->cycles.size());
          for (LibraryCycle& c : cut->cycles) result.cycles.push_back(std::move(c));
        }
        for (std::size_t i = 0; i < notes.size(); ++i) result.use.note += (i ? "; " : "") + notes[i];
        group->cycles += result.use.cycles_used;
      }
    }
    results.push_back(std::move(result));
  }
  int chosen = -1;
  for (int g = 0; g < static_cast<int>(groups.size()); ++g)
    if (groups[g].roles && (chosen < 0 || groups[g].cycles > groups[chosen].cycles)) chosen = g;
  if (chosen < 0 && !groups.empty()) chosen = 0;  // no roles anywhere: the notes say why
  const mocap::Clip* reference = chosen >= 0 ? groups[chosen].reference : nullptr;
  double ankle_rest = 0.0, toe_rest = 0.0;
  int rest_count = 0;
  if (reference && groups[chosen].roles) {
    library.skeleton_ = reference->skeleton;
    library.roles_ = *groups[chosen].roles;
  }
  for (ClipResult& result : results) {
    if (result.group >= 0 && result.group != chosen) {
      const SkeletonGroup& other = groups[result.group];
      result.use.note = "different skeleton from " + reference->name + " (whose skeleton " +
                        std::to_string(groups[chosen].cycles) + " cycles share; this one's " +
                        std::to_string(other.cycles) + ")";
      result.use.cycles_used = 0;
    } else if (result.group == chosen) {
      if (result.rest_measured) {
        ankle_rest += result.ankle_rest;
        toe_rest += result.toe_rest;
        ++rest_count;
      }
      for (LibraryCycle& c : result.cycles) library.cycles_.push_back(std::move(c));
    }
    library.uses_.push_back(std::move(result.use));
  }

  const auto refuse = [&](const std::string& why) {
    return core::fail(core::ErrorCode::kBadInput, "motion library: " + why + " — " + library.summary());
  };
  if (library.cycles_.size() < 3) {
    return refuse(std::to_string(library.cycles_.size()) + " usable gait cycles, at least 3 needed");
  }

  // Sign-align every cycle to the first at phase 0, keeping each one's own
  // sample-to-sample consistency, so blends rarely need to flip a sign.
  const int joints = library.skeleton_.size();
  const int n = library.phase_samples_;
  for (LibraryCycle& cycle : library.cycles_) {
    for (int j = 0; j < joints; ++j) {
      if (cycle.rotations[j].dot(library.cycles_.front().rotations[j]) >= 0.0) continue;
      for (int k = 0; k < n; ++k) cycle.rotations[k * joints + j].coeffs() *= -1.0;
    }
  }

  std::vector<VelocityPoint> points;
  for (int i = 0; i < static_cast<int>(library.cycles_.size()); ++i) {
    const LibraryCycle& c = library.cycles_[i];
    points.push_back({i, c.v, c.omega, c.label});
  }
  auto space = VelocitySpace::build(points, settings.velocity_space);
  if (!space) return refuse(space.error().message);
  library.space_ = std::move(*space);

  library.ancestry_ = PelvisAncestry::of(library.skeleton_, library.roles_.pelvis, reference->frames.front());
  library.ankle_rest_height_ = ankle_rest / rest_count;
  library.toe_rest_height_ = toe_rest / rest_count;

  // Standing pose: the upper body of a double-support sample of the slowest
  // cycle, both feet flat under the hips.
  const auto slowest =
      std::min_element(library.cycles_.begin(), library.cycles_.end(),
                       [](const LibraryCycle& a, const LibraryCycle& b) { return a.v < b.v; });
  const int k = double_support_sample(*slowest);
  StandingPoseInput input;
  input.rotations.assign(slowest->rotations.begin() + k * joints,
                         slowest->rotations.begin() + (k + 1) * joints);
  input.translations = slowest->translations;
  input.pelvis_height = slowest->pelvis_offset[k].z();
  input.ancestry = library.ancestry_;
  input.ankle_height = library.ankle_rest_height_;
  input.toe_height = library.toe_rest_height_;
  const StandingPose standing = make_standing_pose(library.skeleton_, library.roles_, input);
  library.standing_rotations_ = standing.rotations;
  library.standing_pelvis_ = core::Vec3(0.0, 0.0, standing.pelvis_height);
  library.standing_contacts_ = kLeftHeel | kRightHeel;
  if (library.roles_.left_leg.toe >= 0) library.standing_contacts_ |= kLeftToe;
  if (library.roles_.right_leg.toe >= 0) library.standing_contacts_ |= kRightToe;
  return library;
}

std::string MotionLibrary::summary() const {
  std::ostringstream out;
  out << cycles_.size() << " cycles from";
  for (std::size_t i = 0; i < uses_.size(); ++i) {
    const ClipUse& use = uses_[i];
    out << (i ? "; " : " ") << use.clip << ": ";
    if (use.cycles_used > 0)
      out << use.cycles_used << " cycles";
    else
      out << "not used";
    if (!use.note.empty()) out << " (" << use.note << ")";
  }
  return out.str();
}

}  // namespace eugene::locomotion
