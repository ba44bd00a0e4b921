#include "planning/timing.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

namespace eugene::planning {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// One local path of the planned path, placed on σ.
struct Piece {
  const LocalPath* path = nullptr;
  int index = 0;              // in PlannedPath::pieces
  double sigma0 = 0.0;        // [m] σ at its start
  double extent = 0.0;        // [m] its length in σ
  std::vector<double> ratio;  // per actor, metres walked per metre of σ
};

struct Knot {
  int piece = 0;
  double s = 0.0;      // [0, 1] on the piece
  double sigma = 0.0;  // [m]
};

double curvature_at(const Piece& piece, int actor, double s) {
  const ActorCurve& curve = piece.path->curves()[actor];
  return curve.length() > 0.0 ? curve.curvature_at_length(s * curve.length()) : 0.0;
}

class Profile {
 public:
  Profile(const std::vector<Piece>& pieces, const scenes::Scene& scene, const TimingSettings& settings)
      : pieces_(pieces), scene_(scene), settings_(settings) {
    for (int p = 0; p < static_cast<int>(pieces.size()); ++p) {
      const int n = std::max(1, static_cast<int>(std::ceil(pieces[p].extent / settings.step)));
      for (int j = (p == 0 ? 0 : 1); j <= n; ++j) {
        const double s = static_cast<double>(j) / n;
        knots_.push_back({p, s, pieces[p].sigma0 + s * pieces[p].extent});
      }
    }
  }

  const std::vector<Knot>& knots() const { return knots_; }

  // [m/s of σ] the fastest admissible σ̇ at every knot, at rest at both ends.
  std::vector<double> speeds() const {
    const int n = static_cast<int>(knots_.size());
    std::vector<double> limit(n);
    for (int k = 0; k < n; ++k) limit[k] = knot_limit(k);
    limit.front() = limit.back() = 0.0;
    std::vector<double> acc(n - 1);
    for (int k = 0; k + 1 < n; ++k) acc[k] = segment_acceleration(k);
    for (int k = n - 2; k >= 0; --k) {
      const double ds = knots_[k + 1].sigma - knots_[k].sigma;
      limit[k] = std::min(limit[k], std::sqrt(limit[k + 1] * limit[k + 1] + 2 * acc[k] * ds));
    }
    std::vector<double> speed(n, 0.0);
    for (int k = 1; k < n; ++k) {
      const double ds = knots_[k].sigma - knots_[k - 1].sigma;
      speed[k] = std::min(limit[k], std::sqrt(speed[k - 1] * speed[k - 1] + 2 * acc[k - 1] * ds));
    }
    return speed;
  }

 private:
  // Velocity limits of actor `a` at curvature kappa on a piece with ratio r.
  double actor_speed_limit(int a, double r, double kappa) const {
    if (r <= 0.0) return kInf;
    const scenes::ActorLimits& lim = scene_.actors[a].limits;
    double v = lim.max_speed;
    if (kappa != 0.0) v = std::min(v, lim.max_turn_rate / std::abs(kappa));
    if (a < static_cast<int>(settings_.hulls.size()) && settings_.hulls[a]) {
      if (auto range = settings_.hulls[a]->speed_range_for_curvature(kappa)) v = std::min(v, range->hi);
    }
    return v / r;
  }

  double knot_limit(int k) const {
    const Knot& knot = knots_[k];
    const Piece& piece = pieces_[knot.piece];
    double limit = kInf;
    const int actors = static_cast<int>(piece.ratio.size());
    for (int a = 0; a < actors; ++a) {
      limit = std::min(limit, actor_speed_limit(a, piece.ratio[a], curvature_at(piece, a, knot.s)));
    }
    // A junction: the next piece's limits, and the jumps of ratio and
    // curvature spread over junction_blend.
    if (knot.s == 1.0 && knot.piece + 1 < static_cast<int>(pieces_.size())) {
      const Piece& next = pieces_[knot.piece + 1];
      for (int a = 0; a < actors; ++a) {
        const scenes::ActorLimits& lim = scene_.actors[a].limits;
        const double k_next = curvature_at(next, a, 0.0);
        limit = std::min(limit, actor_speed_limit(a, next.ratio[a], k_next));
        const double dr = std::abs(next.ratio[a] - piece.ratio[a]);
        if (dr > 0.0) limit = std::min(limit, lim.max_acceleration * settings_.junction_blend / dr);
        const double domega = std::abs(k_next * next.ratio[a] - curvature_at(piece, a, 1.0) * piece.ratio[a]);
        if (domega > 0.0)
          limit = std::min(limit, lim.max_turn_acceleration * settings_.junction_blend / domega);
      }
    }
    // Curvature changing along the piece: ω̇ = r Δκ σ̇² / Δσ.
    for (int side : {-1, 1}) {
      const int other = k + side;
      if (other < 0 || other >= static_cast<int>(knots_.size()) || knots_[other].piece != knot.piece)
        continue;
      const double ds = std::abs(knots_[other].sigma - knot.sigma);
      for (int a = 0; a < actors; ++a) {
        const double dk = std::abs(curvature_at(piece, a, knots_[other].s) - curvature_at(piece, a, knot.s));
        const double w = dk * piece.ratio[a];
        if (w > 0.0)
          limit = std::min(limit, std::sqrt(scene_.actors[a].limits.max_turn_acceleration * ds / w));
      }
    }
    return limit;
  }

  // [m/s^2 of σ] the largest |σ̈| on the segment k → k + 1.
  double segment_acceleration(int k) const {
    const Piece& piece = pieces_[knots_[k + 1].piece];
    double acc = kInf;
    for (int a = 0; a < static_cast<int>(piece.ratio.size()); ++a) {
      const double r = piece.ratio[a];
      if (r <= 0.0) continue;
      const scenes::ActorLimits& lim = scene_.actors[a].limits;
      acc = std::min(acc, lim.max_acceleration / r);
      const double kappa = std::max(std::abs(curvature_at(piece, a, knots_[k].s)),
                                    std::abs(curvature_at(piece, a, knots_[k + 1].s)));
      if (kappa > 0.0) acc = std::min(acc, lim.max_turn_acceleration / (kappa * r));
    }
    // An object-only motion (every actor standing) is held to the slowest actor's acceleration.
    if (acc == kInf) {
      for (const scenes::Actor& actor : scene_.actors) acc = std::min(acc, actor.limits.max_acceleration);
    }
    return acc == kInf ? 1.0 : acc;
  }

  const std::vector<Piece>& pieces_;
  const scenes::Scene& scene_;
  const TimingSettings& settings_;
  std::vector<Knot> knots_;
};

std::string validate_limits(const scenes::Actor& actor) {
  const scenes::ActorLimits& l = actor.limits;
  for (double value : {l.max_speed, l.max_acceleration, l.max_turn_rate, l.max_turn_acceleration}) {
    if (!(value > 0.0) || !std::isfinite(value)) return "actor " + actor.name + ": limits must be positive";
  }
  return {};
}

ActorMotionFigures measure(const locomotion::Trajectory& trajectory, const std::vector<int>& frame_piece,
                           const std::optional<locomotion::VelocityHull>& hull) {
  ActorMotionFigures figures;
  const auto& s = trajectory.samples;
  for (std::size_t f = 0; f < s.size(); ++f) {
    figures.max_speed = std::max(figures.max_speed, s[f].v);
    figures.max_turn_rate = std::max(figures.max_turn_rate, std::abs(s[f].omega));
    if (hull && !hull->contains(s[f].v, s[f].omega, 1e-6)) ++figures.outside_hull_frames;
    if (f == 0) continue;
    const double dv = std::abs(s[f].v - s[f - 1].v), domega = std::abs(s[f].omega - s[f - 1].omega);
    if (frame_piece[f] == frame_piece[f - 1]) {
      figures.max_acceleration = std::max(figures.max_acceleration, dv * trajectory.fps);
      figures.max_turn_acceleration = std::max(figures.max_turn_acceleration, domega * trajectory.fps);
    } else {
      figures.max_speed_jump = std::max(figures.max_speed_jump, dv);
      figures.max_turn_rate_jump = std::max(figures.max_turn_rate_jump, domega);
    }
  }
  return figures;
}

}  // namespace

std::string TimingSettings::validate() const {
  if (!(fps > 0.0) || !std::isfinite(fps)) return "fps must be positive";
  if (!(step > 0.0) || !std::isfinite(step)) return "step must be positive";
  if (!(junction_blend > 0.0) || !std::isfinite(junction_blend)) return "junction_blend must be positive";
  if (!(end_hold >= 0.0) || !(end_hold * fps <= kMaxTrajectoryFrames))
    return "end_hold must be >= 0 s and within the trajectory's frame cap";
  return {};
}

core::Result<TimedPath> time_path(const PlannedPath& path, const scenes::Scene& scene,
                                  const TimingSettings& settings) {
  if (auto reason = settings.validate(); !reason.empty())
    return core::fail(core::ErrorCode::kBadInput, "time parameterization: " + reason);
  if (path.waypoints.empty())
    return core::fail(core::ErrorCode::kBadInput, "time parameterization: empty path");
  for (const scenes::Actor& actor : scene.actors) {
    if (auto reason = validate_limits(actor); !reason.empty())
      return core::bad_input(scene.file.string(), actor.line, reason);
  }
  const int actors = static_cast<int>(scene.actors.size());

  std::vector<Piece> pieces;
  double sigma = 0.0;
  for (std::size_t index = 0; index < path.pieces.size(); ++index) {
    const LocalPath& local = path.pieces[index];
    // σ follows the farthest-walking actor, so a lone walker's speed is σ̇
    // itself and never jumps at a junction; an object-only motion uses its extent.
    double walked = 0.0;
    for (int a = 0; a < actors; ++a) walked = std::max(walked, local.curves()[a].length());
    const double extent = walked > 1e-12 ? walked : local.extent();
    if (extent <= 1e-12) continue;
    Piece piece{&local, static_cast<int>(index), sigma, extent, {}};
    for (int a = 0; a < actors; ++a) piece.ratio.push_back(local.curves()[a].length() / extent);
    sigma += extent;
    pieces.push_back(std::move(piece));
  }

  TimedPath timed;
  timed.fps = settings.fps;
  timed.actors.assign(actors, locomotion::Trajectory{settings.fps, {}});
  std::vector<int> frame_piece;
  auto push_frame = [&](const Configuration& q, const Piece* piece, double s, double sigma_rate) {
    timed.frames.push_back(q);
    frame_piece.push_back(piece ? static_cast<int>(piece - pieces.data()) : 0);
    timed.piece.push_back(piece ? piece->index : 0);
    for (int a = 0; a < actors; ++a) {
      locomotion::TrajectorySample sample;
      sample.position = core::Vec2(q.actors[a].x, q.actors[a].y);
      sample.heading = q.actors[a].theta;
      if (piece) {
        sample.v = piece->ratio[a] * sigma_rate;
        sample.omega = curvature_at(*piece, a, s) * sample.v;
      }
      timed.actors[a].samples.push_back(sample);
    }
  };

  const int held = static_cast<int>(std::lround(settings.end_hold * settings.fps));
  if (pieces.empty()) {  // start = goal: a still trajectory of two frames, and the hold
    push_frame(path.waypoints.front(), nullptr, 0.0, 0.0);
    for (int f = 0; f <= held; ++f) push_frame(path.waypoints.back(), nullptr, 0.0, 0.0);
  } else {
    const Profile profile(pieces, scene, settings);
    const std::vector<Knot>& knots = profile.knots();
    const std::vector<double> speed = profile.speeds();
    std::vector<double> time(knots.size(), 0.0);
    for (std::size_t k = 1; k < knots.size(); ++k) {
      time[k] = time[k - 1] + 2 * (knots[k].sigma - knots[k - 1].sigma) / (speed[k - 1] + speed[k]);
    }
    const double total = time.back();
    const double frame_count = std::max(2.0, std::ceil(total * settings.fps - 1e-9) + 1);
    if (!(frame_count + held <= kMaxTrajectoryFrames)) {
      const auto slowest = std::min_element(
          scene.actors.begin(), scene.actors.end(),
          [](const auto& a, const auto& b) { return a.limits.max_speed < b.limits.max_speed; });
      char detail[200];
      std::snprintf(
          detail, sizeof detail,
          "the motion would take %.0f s (%.0f s of it the end hold), %.0f frames at %g fps, over the "
          "cap of %d",
          total + settings.end_hold, settings.end_hold, frame_count + held, settings.fps,
          kMaxTrajectoryFrames);
      return core::bad_input(
          scene.file.string(), slowest->line,
          std::string(detail) + ": raise '" + slowest->name + "' limits or shorten the task");
    }
    const int frames = std::max(2, static_cast<int>(frame_count));
    // Time is stretched so the goal falls on the last frame; speeds only drop.
    const double stretch = ((frames - 1) / settings.fps) / total;
    std::size_t k = 0;
    for (int f = 0; f < frames; ++f) {
      const double t = std::min(total, f / settings.fps / stretch);
      while (k + 2 < knots.size() && time[k + 1] <= t) ++k;
      const double ds = knots[k + 1].sigma - knots[k].sigma;
      const double acc = (speed[k + 1] * speed[k + 1] - speed[k] * speed[k]) / (2 * ds);
      const double tau = t - time[k];
      const double at = std::clamp(knots[k].sigma + speed[k] * tau + 0.5 * acc * tau * tau, knots[k].sigma,
                                   knots[k + 1].sigma);
      const double rate = std::max(0.0, speed[k] + acc * tau) / stretch;
      const Piece& piece = pieces[knots[k + 1].piece];
      const double s = f == frames - 1 ? 1.0 : std::clamp((at - piece.sigma0) / piece.extent, 0.0, 1.0);
      push_frame(piece.path->at(s), &piece, s, f == frames - 1 ? 0.0 : rate);
    }
    const Piece& last = pieces.back();
    for (int f = 0; f < held; ++f) push_frame(last.path->at(1.0), &last, 1.0, 0.0);
  }
  for (int a = 0; a < actors; ++a) {
    const auto& hull = a < static_cast<int>(settings.hulls.size()) ? settings.hulls[a] : std::nullopt;
    timed.figures.push_back(measure(timed.actors[a], frame_piece, hull));
  }
  return timed;
}

}  // namespace eugene::planning
