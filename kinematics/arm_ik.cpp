#include "kinematics/arm_ik.h"

#include <algorithm>
#include <cmath>

namespace eugene::kinematics {

using core::kPi;
using core::Mat3;

namespace {

constexpr double kTwoPi = 2.0 * kPi;
// Inset of a chosen swivel angle from a feasible interval's end [rad].
constexpr double kBoundaryInset = 1e-9;
// Feasible arcs narrower than this [rad] are dropped.
constexpr double kMinArc = 1e-12;
// Below this squared sine between the shoulder→wrist axis and the swivel
// reference (~0.06°), the fallback reference defines φ = 0.
constexpr double kReferenceSin2 = 1e-6;

bool is_unit(const Vec3& v) { return v.allFinite() && std::abs(v.norm() - 1.0) < 1e-9; }

// a·cos φ + b·sin φ + c: every limit as a function of the swivel angle.
struct Sinusoid {
  double a = 0.0, b = 0.0, c = 0.0;
  double operator()(double cos_phi, double sin_phi) const { return a * cos_phi + b * sin_phi + c; }
};

// Coefficients of the elbow's effect on the shoulder–wrist distance:
// |upper + R(axis, θ)·fore|² = |upper|² + |fore|² + 2 (r cos(θ − θ0) + c).
struct ElbowCurve {
  double r = 0.0, theta0 = 0.0, c = 0.0;
};

ElbowCurve elbow_curve(const ArmChain& chain) {
  const Vec3& u = chain.upper_arm;
  const Vec3& f = chain.forearm;
  const Vec3& a = chain.elbow_axis;
  const double along = u.dot(a) * a.dot(f);
  const double cos_coef = u.dot(f) - along;
  const double sin_coef = u.dot(a.cross(f));
  return {std::sqrt(cos_coef * cos_coef + sin_coef * sin_coef), std::atan2(sin_coef, cos_coef), along};
}

// Everything about a target that does not depend on φ.
struct Setup {
  ArmIkStatus reach = ArmIkStatus::kTooFar;
  double theta = 0.0;
  Vec3 wrist = Vec3::Zero();  // [m, chain frame]
  Vec3 n, u, v;               // shoulder→wrist axis and the swivel circle's basis
  Quat q_m;                   // shoulder rotation at φ = 0
  Quat q_e;                   // elbow rotation
  Quat q_t;                   // target orientation
};

// The shoulder→wrist axis n and the circle basis (u at φ = 0, v = n × u).
void swivel_basis(const ArmChain& chain, const Vec3& n, Vec3& u, Vec3& v) {
  u = chain.swivel_reference - chain.swivel_reference.dot(n) * n;
  if (u.squaredNorm() < kReferenceSin2) u = chain.swivel_fallback - chain.swivel_fallback.dot(n) * n;
  u.normalize();
  v = n.cross(u);
}

Setup setup(const ArmChain& chain, const Transform& target) {
  Setup s;
  const Mat3 target_rot = target.linear();
  s.q_t = Quat(target_rot);
  s.wrist = target.translation() - target_rot * chain.hand;
  const Vec3 w = s.wrist - chain.shoulder;
  const double d2 = w.squaredNorm();

  const ElbowCurve curve = elbow_curve(chain);
  const double k = 0.5 * (d2 - chain.upper_arm.squaredNorm() - chain.forearm.squaredNorm()) - curve.c;
  const double f_lo = curve.r * std::cos(chain.elbow_min - curve.theta0);
  const double f_hi = curve.r * std::cos(chain.elbow_max - curve.theta0);
  const double tolerance = 1e-12 * (curve.r + d2);
  if (k > std::max(f_lo, f_hi) + tolerance) return s;  // kTooFar
  if (k < std::min(f_lo, f_hi) - tolerance || d2 < 1e-24) {
    s.reach = ArmIkStatus::kTooClose;
    return s;
  }
  // The range lies on one side of θ0 (validate()): pick that branch and the
  // representative of the root nearest the range.
  const double mid = 0.5 * (chain.elbow_min + chain.elbow_max);
  const double side = core::wrap_angle(mid - curve.theta0) >= 0.0 ? 1.0 : -1.0;
  double theta = curve.theta0 + side * std::acos(std::clamp(k / curve.r, -1.0, 1.0));
  theta += kTwoPi * std::round((mid - theta) / kTwoPi);
  s.theta = std::clamp(theta, chain.elbow_min, chain.elbow_max);
  s.reach = ArmIkStatus::kOk;
  s.q_e = Quat(Eigen::AngleAxisd(s.theta, chain.elbow_axis));

  s.n = w / std::sqrt(d2);
  swivel_basis(chain, s.n, s.u, s.v);

  // Rest-side frame [w0, e0, w0 × e0]: w0 the shoulder→wrist direction and e0
  // the elbow's offset from that axis, both in the shoulder frame.
  const Vec3 w0 = (chain.upper_arm + s.q_e * chain.forearm).normalized();
  Vec3 e0 = chain.upper_arm - chain.upper_arm.dot(w0) * w0;
  if (e0.squaredNorm() < 1e-18 * chain.upper_arm.squaredNorm()) {
    // Fully extended: the elbow is on the axis and φ only names the twist
    // about it; any perpendicular keeps the solution exact.
    e0 = w0.cross(chain.elbow_axis);
    if (e0.squaredNorm() < 1e-12) e0 = w0.unitOrthogonal();
  }
  e0 -= e0.dot(w0) * w0;  // second pass: orthogonal to rounding
  e0.normalize();
  Mat3 rest_frame, circle_frame;
  rest_frame << w0, e0, w0.cross(e0);
  circle_frame << s.n, s.u, s.v;
  s.q_m = Quat(Mat3(circle_frame * rest_frame.transpose()));
  return s;
}

Quat shoulder_at(const Setup& s, double swivel) { return Quat(Eigen::AngleAxisd(swivel, s.n)) * s.q_m; }

ArmIkSolution solution_at(const ArmChain& chain, const Setup& s, double swivel) {
  ArmIkSolution out;
  out.status = s.reach;
  out.swivel = core::wrap_angle(swivel);
  out.elbow_angle = s.theta;
  out.shoulder = shoulder_at(s, out.swivel);
  out.elbow = s.q_e;
  out.wrist = (out.shoulder * s.q_e).conjugate() * s.q_t;
  out.wrist.normalize();
  out.elbow_position = chain.shoulder + out.shoulder * chain.upper_arm;
  out.wrist_position = s.wrist;
  return out;
}

// ---- limits as sinusoids of φ ------------------------------------------------

// cone_axis · R(n, sign·φ) v ≥ cos(half angle).
Sinusoid cone_constraint(const Vec3& cone_axis, const Vec3& n, const Vec3& v, double sign,
                         double half_angle) {
  const double cn = cone_axis.dot(n) * n.dot(v);
  return {cone_axis.dot(v) - cn, sign * cone_axis.dot(n.cross(v)), cn - std::cos(half_angle)};
}

// A joint quaternion q(φ) = cos(φ/2)·q0 + sin(φ/2)·q1. Its twist τ about the
// axis satisfies tan(τ/2) = x/w; τ ≥ bound ⇔ w·(x cos(bound/2) − w sin(bound/2)) ≥ 0,
// a product of two half-angle sinusoids, i.e. a sinusoid of φ.
Sinusoid twist_constraint(const Quat& q0, const Quat& q1, const Vec3& axis, double bound, double sign) {
  const double wc = q0.w(), ws = q1.w();
  const double xc = q0.vec().dot(axis), xs = q1.vec().dot(axis);
  const double cb = std::cos(0.5 * bound), sb = std::sin(0.5 * bound);
  const double gc = sign * (xc * cb - wc * sb), gs = sign * (xs * cb - ws * sb);
  return {0.5 * (wc * gc - ws * gs), 0.5 * (wc * gs + ws * gc), 0.5 * (wc * gc + ws * gs)};
}

struct Constraints {
  std::array<Sinusoid, 6> g{};
  int count = 0;
  void add(const Sinusoid& s) { g[count++] = s; }
  bool hold(double swivel) const {
    const double c = std::cos(swivel), s = std::sin(swivel);
    for (int i = 0; i < count; ++i) {
      if (g[i](c, s) < 0.0) return false;
    }
    return true;
  }
};

void add_joint(Constraints& out, const SwingTwistLimit& limit, const Sinusoid& cone, const Quat& q0,
               const Quat& q1) {
  if (limit.cone_half_angle < kPi) out.add(cone);
  const Quat r0 = q0 * limit.reference, r1 = q1 * limit.reference;
  const Vec3 axis = limit.reference.conjugate() * limit.bone_axis;
  out.add(twist_constraint(r0, r1, axis, limit.twist_min, 1.0));
  out.add(twist_constraint(r0, r1, axis, limit.twist_max, -1.0));
}

Constraints constraints(const ArmChain& chain, const Setup& s) {
  Constraints out;
  const Quat n_quat(0.0, s.n.x(), s.n.y(), s.n.z());
  // Shoulder: q_s(φ) = q_n(φ)·q_m = cos(φ/2) q_m + sin(φ/2) (0, n)·q_m.
  const SwingTwistLimit& sl = chain.shoulder_limit;
  add_joint(out, sl, cone_constraint(sl.cone_axis, s.n, s.q_m * sl.bone_axis, 1.0, sl.cone_half_angle), s.q_m,
            n_quat * s.q_m);
  // Wrist: q_w(φ) = q_e⁻¹ q_m⁻¹ q_n(-φ) q_t, its bone seen in the elbow frame.
  const SwingTwistLimit& wl = chain.wrist_limit;
  const Quat em = s.q_e.conjugate() * s.q_m.conjugate();
  const Quat q1 = em * n_quat * s.q_t;
  add_joint(
      out, wl,
      cone_constraint(s.q_m * (s.q_e * wl.cone_axis), s.n, s.q_t * wl.bone_axis, -1.0, wl.cone_half_angle),
      em * s.q_t, Quat(-q1.w(), -q1.x(), -q1.y(), -q1.z()));
  return out;
}

// Each limit a·cos φ + b·sin φ + c = r·cos(φ − centre) + c holds on one arc
// |φ − centre| ≤ acos(−c/r) (or everywhere, or nowhere), so the feasible set
// is where all those arcs overlap: one sweep over their ends finds it.
SwivelRange swivel_range(const Constraints& cs, const Setup& s) {
  SwivelRange range;
  range.status = ArmIkStatus::kNoFeasibleSwivel;
  range.elbow_angle = s.theta;
  struct End {
    double angle;
    int delta;  // +1 an arc starts, -1 it ends
  };
  std::array<End, 12> ends{};
  int count = 0, arcs = 0, coverage = 0;  // coverage: arcs holding at φ = -π
  for (int i = 0; i < cs.count; ++i) {
    const Sinusoid& g = cs.g[i];
    const double r = std::sqrt(g.a * g.a + g.b * g.b);
    if (g.c >= r) continue;       // holds for every φ
    if (g.c <= -r) return range;  // holds at one φ at most
    const double centre = std::atan2(g.b, g.a), half = std::acos(-g.c / r);
    const double lo = core::wrap_angle(centre - half), hi = core::wrap_angle(centre + half);
    ends[count++] = {lo, 1};
    ends[count++] = {hi, -1};
    ++arcs;
    coverage += hi < lo;  // the arc crosses ±π
  }
  // Ends before starts at equal angles: touching arcs do not overlap.
  std::sort(ends.begin(), ends.begin() + count, [](const End& a, const End& b) {
    return a.angle < b.angle || (a.angle == b.angle && a.delta < b.delta);
  });
  auto push = [&range](double lo, double hi) {
    // Arcs of rounding width are coincident ends, e.g. both twist bounds'
    // products vanish together where the twist is ±π, an infeasible point.
    if (hi - lo > kMinArc) range.intervals[range.count++] = {lo, hi};
  };
  bool open = coverage == arcs;
  double lo = -kPi;
  for (int i = 0; i < count; ++i) {
    coverage += ends[i].delta;
    if (!open && coverage == arcs) {
      open = true;
      lo = ends[i].angle;
    } else if (open && coverage < arcs) {
      open = false;
      push(lo, ends[i].angle);
    }
  }
  if (open) push(lo, kPi);
  // Join the pieces on either side of ±π into one arc.
  if (range.count >= 2 && range.intervals[0].lo == -kPi && range.intervals[range.count - 1].hi == kPi) {
    range.intervals[range.count - 1].hi = range.intervals[0].hi + kTwoPi;
    std::copy(range.intervals.begin() + 1, range.intervals.begin() + range.count, range.intervals.begin());
    --range.count;
  }
  if (range.count > 0) range.status = ArmIkStatus::kOk;
  return range;
}

// The swivel angle of `range` closest to `preferred`, inset from interval ends.
double closest_swivel(const SwivelRange& range, double preferred) {
  double best = preferred, best_distance = kTwoPi;
  for (int i = 0; i < range.count; ++i) {
    const SwivelInterval& iv = range.intervals[i];
    if (iv.contains(preferred)) return preferred;
    const double inset = std::min(kBoundaryInset, 0.5 * (iv.hi - iv.lo));
    const double to_lo = std::abs(core::wrap_angle(iv.lo - preferred));
    const double to_hi = std::abs(core::wrap_angle(iv.hi - preferred));
    if (to_lo < best_distance) best_distance = to_lo, best = iv.lo + inset;
    if (to_hi < best_distance) best_distance = to_hi, best = iv.hi - inset;
  }
  return best;
}

}  // namespace

double twist_angle(const Quat& q, const Vec3& axis) {
  const double sign = q.w() < 0.0 ? -1.0 : 1.0;
  return 2.0 * std::atan2(sign * q.vec().dot(axis), sign * q.w());
}

double swing_angle(const Quat& q, const SwingTwistLimit& limit) {
  const Vec3 bone = q * limit.bone_axis;
  return std::atan2(bone.cross(limit.cone_axis).norm(), bone.dot(limit.cone_axis));
}

bool within_limit(const Quat& q, const SwingTwistLimit& limit, double tolerance) {
  if (swing_angle(q, limit) > limit.cone_half_angle + tolerance) return false;
  const double twist = twist_angle(q * limit.reference, limit.reference.conjugate() * limit.bone_axis);
  return twist >= limit.twist_min - tolerance && twist <= limit.twist_max + tolerance;
}

bool SwivelInterval::contains(double swivel) const {
  const double offset = swivel - lo;
  return offset - kTwoPi * std::floor(offset / kTwoPi) <= hi - lo;
}

const char* to_string(ArmIkStatus status) {
  switch (status) {
    case ArmIkStatus::kOk:
      return "ok";
    case ArmIkStatus::kTooFar:
      return "target too far";
    case ArmIkStatus::kTooClose:
      return "target too close";
    case ArmIkStatus::kNoFeasibleSwivel:
      return "no swivel angle within the joint limits";
  }
  return "?";
}

std::string ArmChain::validate() const {
  for (const Vec3* v : {&shoulder, &upper_arm, &forearm, &hand}) {
    if (!v->allFinite()) return "arm chain has a non-finite offset";
  }
  if (upper_arm.norm() < 1e-6 || forearm.norm() < 1e-6) return "arm chain has a zero-length bone";
  for (const Vec3* v : {&elbow_axis, &swivel_reference, &swivel_fallback, &shoulder_limit.bone_axis,
                        &shoulder_limit.cone_axis, &wrist_limit.bone_axis, &wrist_limit.cone_axis}) {
    if (!is_unit(*v)) return "arm chain axes must be unit vectors";
  }
  if (swivel_reference.cross(swivel_fallback).norm() < 0.1) {
    return "swivel reference and fallback must not be parallel";
  }
  if (!(elbow_min <= elbow_max) || elbow_max - elbow_min > kPi + 1e-12) {
    return "elbow range must be ordered and at most a half turn";
  }
  const ElbowCurve curve = elbow_curve(*this);
  if (curve.r < 1e-9 * upper_arm.norm() * forearm.norm()) return "elbow axis does not bend the arm";
  // The distance must be monotonic: no extremum θ0 + kπ strictly inside the range.
  for (double extremum : {curve.theta0, curve.theta0 + kPi}) {
    const double mid = 0.5 * (elbow_min + elbow_max);
    const double nearest = extremum + kTwoPi * std::round((mid - extremum) / kTwoPi);
    if (nearest > elbow_min + 1e-9 && nearest < elbow_max - 1e-9) {
      return "elbow range passes through full extension or full fold";
    }
  }
  for (const SwingTwistLimit* l : {&shoulder_limit, &wrist_limit}) {
    if (!(l->cone_half_angle > 0.0 && l->cone_half_angle <= kPi)) return "cone half angle must be in (0, pi]";
    if (!(std::abs(l->reference.norm() - 1.0) < 1e-9)) return "twist reference must be a unit quaternion";
    if (!(l->twist_min <= l->twist_max && l->twist_min > -kPi && l->twist_max < kPi)) {
      return "twist range must be ordered and inside (-pi, pi)";
    }
  }
  return {};
}

SwivelRange feasible_swivel(const ArmChain& chain, const Transform& target) {
  const Setup s = setup(chain, target);
  if (s.reach != ArmIkStatus::kOk) {
    SwivelRange range;
    range.status = s.reach;
    return range;
  }
  return swivel_range(constraints(chain, s), s);
}

ArmIkSolution solve_arm_ik(const ArmChain& chain, const Transform& target, double preferred_swivel) {
  const Setup s = setup(chain, target);
  if (s.reach != ArmIkStatus::kOk) {
    ArmIkSolution out;
    out.status = s.reach;
    return out;
  }
  const Constraints cs = constraints(chain, s);
  double swivel = core::wrap_angle(preferred_swivel);
  // The preferred angle is usually feasible (continuity); only then skip the roots.
  if (!cs.hold(swivel)) {
    const SwivelRange range = swivel_range(cs, s);
    if (range.count == 0) {
      ArmIkSolution out = solution_at(chain, s, swivel);
      out.status = ArmIkStatus::kNoFeasibleSwivel;
      return out;
    }
    swivel = closest_swivel(range, swivel);
  }
  ArmIkSolution out = solution_at(chain, s, swivel);
  out.within_limits = true;
  return out;
}

ArmIkSolution solve_arm_ik_at_swivel(const ArmChain& chain, const Transform& target, double swivel) {
  const Setup s = setup(chain, target);
  if (s.reach != ArmIkStatus::kOk) {
    ArmIkSolution out;
    out.status = s.reach;
    out.swivel = core::wrap_angle(swivel);
    return out;
  }
  ArmIkSolution out = solution_at(chain, s, swivel);
  out.within_limits = constraints(chain, s).hold(out.swivel);
  return out;
}

Transform arm_forward_kinematics(const ArmChain& chain, const Quat& shoulder, double elbow_angle,
                                 const Quat& wrist, Vec3* elbow_position, Vec3* wrist_position) {
  const Quat upper = shoulder;
  const Quat fore = upper * Quat(Eigen::AngleAxisd(elbow_angle, chain.elbow_axis));
  const Quat hand = fore * wrist;
  const Vec3 elbow = chain.shoulder + upper * chain.upper_arm;
  const Vec3 wrist_centre = elbow + fore * chain.forearm;
  if (elbow_position) *elbow_position = elbow;
  if (wrist_position) *wrist_position = wrist_centre;
  Transform out = Transform::Identity();
  out.linear() = hand.toRotationMatrix();
  out.translation() = wrist_centre + hand * chain.hand;
  return out;
}

double elbow_straight_angle(const ArmChain& chain) { return elbow_curve(chain).theta0; }

bool within_limits(const ArmChain& chain, const Quat& shoulder, double elbow_angle, const Quat& wrist,
                   double tolerance) {
  return elbow_angle >= chain.elbow_min - tolerance && elbow_angle <= chain.elbow_max + tolerance &&
         within_limit(shoulder, chain.shoulder_limit, tolerance) &&
         within_limit(wrist, chain.wrist_limit, tolerance);
}

namespace {

Quat random_within(const SwingTwistLimit& limit, core::Rng& rng) {
  const double cos_swing = rng.uniform(std::cos(limit.cone_half_angle), 1.0);
  const double sin_swing = std::sqrt(std::max(0.0, 1.0 - cos_swing * cos_swing));
  const double azimuth = rng.uniform(-kPi, kPi);
  const Vec3 p = limit.cone_axis.unitOrthogonal(), q = limit.cone_axis.cross(p);
  const Vec3 bone = cos_swing * limit.cone_axis + sin_swing * (std::cos(azimuth) * p + std::sin(azimuth) * q);
  const double twist = rng.uniform(limit.twist_min, limit.twist_max);
  // q · reference = swing · twist about the reference frame's bone axis.
  const Vec3 axis = limit.reference.conjugate() * limit.bone_axis;
  return Quat::FromTwoVectors(axis, bone) * Quat(Eigen::AngleAxisd(twist, axis)) *
         limit.reference.conjugate();
}

}  // namespace

ArmConfiguration random_arm_configuration(const ArmChain& chain, core::Rng& rng) {
  ArmConfiguration out;
  out.shoulder = random_within(chain.shoulder_limit, rng);
  out.elbow_angle = rng.uniform(chain.elbow_min, chain.elbow_max);
  out.wrist = random_within(chain.wrist_limit, rng);
  return out;
}

double swivel_of(const ArmChain& chain, const Vec3& elbow_position, const Vec3& wrist_position) {
  const Vec3 n = (wrist_position - chain.shoulder).normalized();
  Vec3 u, v;
  swivel_basis(chain, n, u, v);
  const Vec3 e = elbow_position - chain.shoulder;
  return std::atan2(e.dot(v), e.dot(u));
}

}  // namespace eugene::kinematics
