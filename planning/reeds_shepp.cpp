#include "planning/reeds_shepp.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/geometry.h"

namespace eugene::planning {
namespace {

using core::kPi;
using core::wrap_angle;

constexpr double kHalfPi = kPi / 2;
// Arguments of sqrt/asin/acos this close outside their domain are rounding of
// a boundary case, not a missing solution.
constexpr double kDomainSlack = 1e-10;
// How close [radii, rad] a word must bring the normalised start to the goal.
constexpr double kReachTolerance = 1e-11;

// A word in the normalised problem: start at the origin heading +X, unit
// turning radius, so arc lengths are turning angles [rad].
struct Word {
  std::array<ReedsSheppSegment, 5> segments{};
  int count = 0;

  void add(SteerType type, double length) { segments[count++] = {type, length}; }
  double total() const {
    double sum = 0.0;
    for (int i = 0; i < count; ++i) sum += std::abs(segments[i].length);
    return sum;
  }
};

// The goal of a normalised problem: position [radii] and heading [rad], with
// the heading's sine and cosine, which every base formula needs.
struct Goal {
  double x, y, phi, sin_phi, cos_phi;
};

struct Polar {
  double radius, angle;
};
Polar polar(double x, double y) { return {std::hypot(x, y), std::atan2(y, x)}; }

// Each base formula below places the circle centres of its word: consecutive
// arcs of opposite turn direction have centres two radii apart, and the last
// centre is fixed by the goal. They return false when the word cannot reach
// the goal; the lengths they give may have any sign, and every such path
// reaches the goal (the equations hold for signed lengths), so accepting them
// all only widens the search; rounding near degenerate goals is caught by
// reaches() below.

// L S L: the straight joins two left circles along their common tangent.
bool left_straight_left(const Goal& g, Word& w) {
  const Polar p = polar(g.x - g.sin_phi, g.y - 1 + g.cos_phi);
  w.add(SteerType::kLeft, p.angle);
  w.add(SteerType::kStraight, p.radius);
  w.add(SteerType::kLeft, wrap_angle(g.phi - p.angle));
  return true;
}

// L S R: an inner tangent, which needs the circle centres at least 2 apart.
bool left_straight_right(const Goal& g, Word& w) {
  const Polar p = polar(g.x + g.sin_phi, g.y - 1 - g.cos_phi);
  const double sq = p.radius * p.radius - 4;
  if (sq < -kDomainSlack) return false;
  const double u = std::sqrt(std::max(sq, 0.0));
  const double t = wrap_angle(p.angle + std::atan2(2.0, u));
  w.add(SteerType::kLeft, t);
  w.add(SteerType::kStraight, u);
  w.add(SteerType::kRight, wrap_angle(t - g.phi));
  return true;
}

// L R L with the middle arc in reverse (C|C|C, and C|CC / CC|C by the sign of
// the last arc): centres form a triangle with two sides of 2.
bool left_right_left(const Goal& g, Word& w) {
  const Polar p = polar(g.x - g.sin_phi, g.y - 1 + g.cos_phi);
  if (p.radius > 4 + kDomainSlack) return false;
  const double u = -2 * std::asin(std::min(p.radius / 4, 1.0));
  const double t = wrap_angle(p.angle + u / 2 + kPi);
  w.add(SteerType::kLeft, t);
  w.add(SteerType::kRight, u);
  w.add(SteerType::kLeft, wrap_angle(g.phi - t + u));
  return true;
}

// L R(u) L(-u) R (CCu|CuC): the outer centres are 2|2 cos u - 1| apart.
bool left_right_cusp_left_right(const Goal& g, Word& w) {
  const Polar p = polar(g.x + g.sin_phi, g.y - 1 - g.cos_phi);
  if (p.radius > 2 + kDomainSlack) return false;
  const double u = std::acos(std::min((2 + p.radius) / 4, 1.0));
  const double t = wrap_angle(p.angle + u + kHalfPi);
  w.add(SteerType::kLeft, t);
  w.add(SteerType::kRight, u);
  w.add(SteerType::kLeft, -u);
  w.add(SteerType::kRight, wrap_angle(t - 2 * u - g.phi));
  return true;
}

// L R(-u) L(-u) R (C|CuCu|C): the outer centres are 2 sqrt(5 - 4 cos u) apart.
bool left_cusp_right_left_cusp_right(const Goal& g, Word& w) {
  const Polar p = polar(g.x + g.sin_phi, g.y - 1 - g.cos_phi);
  const double c = (20 - p.radius * p.radius) / 16;
  if (c > 1 + kDomainSlack || c < -1 - kDomainSlack) return false;
  const double u = std::acos(std::clamp(c, -1.0, 1.0));
  const double t = wrap_angle(p.angle + kHalfPi + std::atan2(std::sin(u), 2 - std::cos(u)));
  w.add(SteerType::kLeft, t);
  w.add(SteerType::kRight, -u);
  w.add(SteerType::kLeft, -u);
  w.add(SteerType::kRight, wrap_angle(t - g.phi));
  return true;
}

// L R(-pi/2) S L (C|C(pi/2)SC): centre offset e^{it} (-2 + i(s - 2)).
bool left_cusp_quarter_straight_left(const Goal& g, Word& w) {
  const Polar p = polar(g.x - g.sin_phi, g.y - 1 + g.cos_phi);
  const double sq = p.radius * p.radius - 4;
  if (sq < -kDomainSlack) return false;
  const double s = 2 - std::sqrt(std::max(sq, 0.0));
  const double t = wrap_angle(p.angle - std::atan2(s - 2, -2.0));
  w.add(SteerType::kLeft, t);
  w.add(SteerType::kRight, -kHalfPi);
  w.add(SteerType::kStraight, s);
  w.add(SteerType::kLeft, wrap_angle(g.phi - t - kHalfPi));
  return true;
}

// L R(-pi/2) S R (C|C(pi/2)SC): centre offset e^{it} i(s - 2).
bool left_cusp_quarter_straight_right(const Goal& g, Word& w) {
  const Polar p = polar(g.x + g.sin_phi, g.y - 1 - g.cos_phi);
  if (p.radius < 2 - kDomainSlack) return false;
  const double t = wrap_angle(p.angle + kHalfPi);
  w.add(SteerType::kLeft, t);
  w.add(SteerType::kRight, -kHalfPi);
  w.add(SteerType::kStraight, 2 - p.radius);
  w.add(SteerType::kRight, wrap_angle(t + kHalfPi - g.phi));
  return true;
}

// L R(-pi/2) S L(-pi/2) R (C|C(pi/2)SC(pi/2)|C): centre offset e^{it} (-2 + i(s - 4)).
bool left_cusp_quarter_straight_quarter_cusp_right(const Goal& g, Word& w) {
  const Polar p = polar(g.x + g.sin_phi, g.y - 1 - g.cos_phi);
  const double sq = p.radius * p.radius - 4;
  if (sq < -kDomainSlack) return false;
  const double s = 4 - std::sqrt(std::max(sq, 0.0));
  const double t = wrap_angle(p.angle - std::atan2(s - 4, -2.0));
  w.add(SteerType::kLeft, t);
  w.add(SteerType::kRight, -kHalfPi);
  w.add(SteerType::kStraight, s);
  w.add(SteerType::kLeft, -kHalfPi);
  w.add(SteerType::kRight, wrap_angle(t - g.phi));
  return true;
}

using BaseFormula = bool (*)(const Goal&, Word&);
constexpr std::array<BaseFormula, 8> kBaseFormulas = {
    left_straight_left,
    left_straight_right,
    left_right_left,
    left_right_cusp_left_right,
    left_cusp_right_left_cusp_right,
    left_cusp_quarter_straight_left,
    left_cusp_quarter_straight_right,
    left_cusp_quarter_straight_quarter_cusp_right,
};

// The symmetries map a path reaching goal q to one reaching the transformed
// goal; each is an involution and they commute. Time flip (drive the path in
// the other gear) negates the lengths; reflection about the X axis swaps left
// and right; backwards (drive the segments in reverse order) reverses them.
struct Symmetry {
  bool time_flip, reflect, backwards;
};

Goal transform(const Goal& goal, const Symmetry& sym) {
  double x = goal.x, y = goal.y, phi = goal.phi;
  if (sym.time_flip) x = -x, phi = -phi;
  if (sym.reflect) y = -y, phi = -phi;
  const bool heading_negated = sym.time_flip != sym.reflect;
  const double sin_phi = heading_negated ? -goal.sin_phi : goal.sin_phi;
  if (sym.backwards) {
    const double bx = x * goal.cos_phi + y * sin_phi, by = x * sin_phi - y * goal.cos_phi;
    x = bx, y = by;
  }
  return {x, y, phi, sin_phi, goal.cos_phi};
}

void transform(Word& w, const Symmetry& sym) {
  for (int i = 0; i < w.count; ++i) {
    ReedsSheppSegment& seg = w.segments[i];
    if (sym.time_flip) seg.length = -seg.length;
    if (sym.reflect && seg.type != SteerType::kStraight) {
      seg.type = seg.type == SteerType::kLeft ? SteerType::kRight : SteerType::kLeft;
    }
  }
  if (sym.backwards) std::reverse(w.segments.begin(), w.segments.begin() + w.count);
}

// Near degenerate goals a formula can return a word that misses the goal by
// more than rounding (a sideways offset of 1e-10 radii needs arcs of 1e-5, and
// a formula may return arcs of 1e-9 instead), so the winner is integrated.
bool reaches(const Word& w, const Goal& goal) {
  Pose2 end;
  for (int i = 0; i < w.count; ++i) end = drive(end, w.segments[i], 1.0);
  return std::abs(end.x - goal.x) <= kReachTolerance && std::abs(end.y - goal.y) <= kReachTolerance &&
         std::abs(wrap_angle(end.theta - goal.phi)) <= kReachTolerance;
}

bool finite(const Pose2& p) { return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.theta); }

}  // namespace

Pose2 drive(const Pose2& from, const ReedsSheppSegment& segment, double turning_radius) {
  const double r = turning_radius;
  Pose2 to = from;
  switch (segment.type) {
    case SteerType::kStraight:
      to.x += segment.length * std::cos(from.theta);
      to.y += segment.length * std::sin(from.theta);
      break;
    case SteerType::kLeft:
      to.theta = from.theta + segment.length / r;
      to.x += r * (std::sin(to.theta) - std::sin(from.theta));
      to.y -= r * (std::cos(to.theta) - std::cos(from.theta));
      break;
    case SteerType::kRight:
      to.theta = from.theta - segment.length / r;
      to.x -= r * (std::sin(to.theta) - std::sin(from.theta));
      to.y += r * (std::cos(to.theta) - std::cos(from.theta));
      break;
  }
  to.theta = wrap_angle(to.theta);
  return to;
}

double ReedsSheppPath::length() const {
  double sum = 0.0;
  for (int i = 0; i < segment_count; ++i) sum += std::abs(segments[i].length);
  return sum;
}

Pose2 ReedsSheppPath::at(double s) const {
  Pose2 pose = start;
  double left = std::max(s, 0.0);
  for (int i = 0; i < segment_count; ++i) {
    const ReedsSheppSegment& seg = segments[i];
    const double run = std::abs(seg.length);
    if (left < run) return drive(pose, {seg.type, std::copysign(left, seg.length)}, turning_radius);
    pose = drive(pose, seg, turning_radius);
    left -= run;
  }
  return pose;
}

Pose2 ReedsSheppPath::end() const { return at(std::numeric_limits<double>::infinity()); }

std::vector<Pose2> ReedsSheppPath::sample(double resolution) const {
  const double total = length();
  const int steps = std::max(1, static_cast<int>(std::ceil(total / resolution)));
  std::vector<Pose2> poses;
  poses.reserve(steps + 1);
  for (int i = 0; i < steps; ++i) poses.push_back(at(total * i / steps));
  poses.push_back(end());
  return poses;
}

std::string ReedsSheppPath::word() const {
  std::string text;
  for (int i = 0; i < segment_count; ++i) {
    const SteerType type = segments[i].type;
    text += type == SteerType::kLeft ? 'L' : type == SteerType::kRight ? 'R' : 'S';
    text += segments[i].length < 0 ? '-' : '+';
  }
  return text;
}

core::Result<ReedsSheppPath> reeds_shepp_shortest(const Pose2& from, const Pose2& to, double turning_radius) {
  if (!(turning_radius > 0) || !std::isfinite(turning_radius)) {
    return core::fail(core::ErrorCode::kBadInput, "Reeds-Shepp turning radius must be positive and finite");
  }
  if (!finite(from) || !finite(to)) {
    return core::fail(core::ErrorCode::kBadInput, "Reeds-Shepp configuration is not finite");
  }
  // The goal in the start's frame, in turning radii.
  const double dx = to.x - from.x, dy = to.y - from.y;
  const double c = std::cos(from.theta), s = std::sin(from.theta);
  const double phi = wrap_angle(to.theta - from.theta);
  const Goal goal{(c * dx + s * dy) / turning_radius, (-s * dx + c * dy) / turning_radius, phi, std::sin(phi),
                  std::cos(phi)};

  Word best;
  double best_total = std::numeric_limits<double>::infinity();
  for (int bits = 0; bits < 8; ++bits) {
    const Symmetry sym{(bits & 1) != 0, (bits & 2) != 0, (bits & 4) != 0};
    const Goal g = transform(goal, sym);
    for (BaseFormula formula : kBaseFormulas) {
      Word w;
      if (!formula(g, w)) continue;
      const double total = w.total();
      if (total >= best_total) continue;
      transform(w, sym);
      if (!reaches(w, goal)) continue;
      best = w;
      best_total = total;
    }
  }

  ReedsSheppPath path;
  path.start = from;
  path.turning_radius = turning_radius;
  path.segment_count = best.count;
  for (int i = 0; i < best.count; ++i) {
    path.segments[i] = {best.segments[i].type, best.segments[i].length * turning_radius};
  }
  return path;
}

}  // namespace eugene::planning
