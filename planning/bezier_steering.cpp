#include "planning/bezier_steering.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace eugene::planning {
namespace {

using core::Vec2;
using Control = std::array<Vec2, 4>;

constexpr int kPieces = 32;            // arc-length table resolution (parameter intervals)
constexpr int kCurvatureSamples = 64;  // curvature scan before refining peaks
constexpr int kGridSize = 8;           // control distances tried per end
constexpr double kGridLow = 0.03;      // smallest grid distance, in scale units
constexpr double kGridHigh = 2.0;      // largest grid distance, in scale units

// 5-point Gauss–Legendre nodes on [-1, 1] and weights.
constexpr std::array<double, 5> kGaussNodes = {-0.9061798459386640, -0.5384693101056831, 0.0,
                                               0.5384693101056831, 0.9061798459386640};
constexpr std::array<double, 5> kGaussWeights = {0.2369268850561891, 0.4786286704993665, 0.5688888888888889,
                                                 0.4786286704993665, 0.2369268850561891};

Vec2 position(const Control& p, double u) {
  const double a = 1 - u;
  return a * a * a * p[0] + 3 * a * a * u * p[1] + 3 * a * u * u * p[2] + u * u * u * p[3];
}

double cross(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }

// The derivative as a polynomial, B'(u) = a u² + b u + c, so that the
// searches below, which evaluate curvature thousands of times per steer, do
// a few multiplications per point. B''(u) = 2 a u + b, and the curvature's
// numerator B' × B'' reduces to -(a × b) u² + 2 (c × a) u + (c × b).
struct Derivative {
  Vec2 a, b, c;
  double n2 = 0, n1 = 0, n0 = 0;  // numerator coefficients

  explicit Derivative(const Control& p) {
    const Vec2 e0 = p[1] - p[0], e1 = p[2] - p[1], e2 = p[3] - p[2];
    a = 3 * (e0 - 2 * e1 + e2), b = 6 * (e1 - e0), c = 3 * e0;
    n2 = -cross(a, b), n1 = 2 * cross(c, a), n0 = cross(c, b);
  }
  Vec2 velocity(double u) const { return (a * u + b) * u + c; }
  // Infinite at a cusp, where a walking actor would have to stop and turn.
  double curvature(double u) const {
    const double speed2 = velocity(u).squaredNorm();
    if (speed2 == 0.0) return std::numeric_limits<double>::infinity();
    return ((n2 * u + n1) * u + n0) / (speed2 * std::sqrt(speed2));
  }
  double abs_curvature(double u) const { return std::abs(curvature(u)); }
};

// Golden-section search for the largest |κ| in [lo, hi].
double refine_peak(const Derivative& d, double lo, double hi) {
  constexpr double kRatio = 0.6180339887498949;
  double a = hi - kRatio * (hi - lo), b = lo + kRatio * (hi - lo);
  double fa = d.abs_curvature(a), fb = d.abs_curvature(b);
  // κ is smooth at a peak, so a 1e-7 bracket leaves an error of order 1e-14 κ''.
  while (hi - lo > 1e-7) {
    if (fa > fb) {
      hi = b, b = a, fb = fa;
      a = hi - kRatio * (hi - lo), fa = d.abs_curvature(a);
    } else {
      lo = a, a = b, fa = fb;
      b = lo + kRatio * (hi - lo), fb = d.abs_curvature(b);
    }
  }
  return std::max({fa, fb, d.abs_curvature(lo), d.abs_curvature(hi)});
}

// The largest |κ| [1/m], infinite when the tangent reverses (a cusp: on a
// straight cusp κ is 0 on both sides, so the tangents themselves are
// compared), by dense sampling refined around every sampled peak. The
// steering search uses the exact test below instead; this measures a curve.
double max_abs_curvature_of(const Derivative& d) {
  constexpr double kInfinity = std::numeric_limits<double>::infinity();
  std::array<double, kCurvatureSamples + 1> k{};
  Vec2 last_tangent = d.velocity(0.0);
  for (int i = 0; i <= kCurvatureSamples; ++i) {
    const double u = static_cast<double>(i) / kCurvatureSamples;
    const Vec2 tangent = d.velocity(u);
    if (!(tangent.dot(last_tangent) > 0)) return kInfinity;
    last_tangent = tangent;
    k[i] = d.abs_curvature(u);
  }
  double peak = *std::max_element(k.begin(), k.end());
  // Every sampled local maximum may hide a narrower, higher peak beside it.
  for (int i = 0; i <= kCurvatureSamples; ++i) {
    const bool rises_left = i == 0 || k[i] >= k[i - 1];
    const bool rises_right = i == kCurvatureSamples || k[i] >= k[i + 1];
    if (!rises_left || !rises_right) continue;
    const double lo = std::max(0, i - 1) / static_cast<double>(kCurvatureSamples);
    const double hi = std::min(kCurvatureSamples, i + 1) / static_cast<double>(kCurvatureSamples);
    peak = std::max(peak, refine_peak(d, lo, hi));
  }
  return peak;
}

// Length [m] over [lo, hi] of the parameter (5-point Gauss–Legendre).
double arc_length(const Derivative& d, double lo, double hi) {
  const double half = (hi - lo) / 2, mid = (hi + lo) / 2;
  double sum = 0.0;
  for (int i = 0; i < 5; ++i) sum += kGaussWeights[i] * d.velocity(mid + half * kGaussNodes[i]).norm();
  return sum * half;
}

// Length [m] and bending energy ∫κ² ds [1/m] over [lo, hi] of the parameter.
struct Integrals {
  double length = 0.0;
  double bending = 0.0;
};

Integrals integrate(const Derivative& d, double lo, double hi) {
  Integrals sum;
  const double half = (hi - lo) / 2, mid = (hi + lo) / 2;
  for (int i = 0; i < 5; ++i) {
    const double u = mid + half * kGaussNodes[i];
    const double speed2 = d.velocity(u).squaredNorm();
    if (speed2 == 0.0) continue;
    const double speed = std::sqrt(speed2);
    const double numerator = (d.n2 * u + d.n1) * u + d.n0;
    sum.length += kGaussWeights[i] * speed;
    sum.bending += kGaussWeights[i] * numerator * numerator / (speed2 * speed2 * speed);  // κ² · speed
  }
  sum.length *= half;
  sum.bending *= half;
  return sum;
}

// Whether the tangent turns back between samples: a cusp on a straight
// curve, where κ stays 0 on both sides and only the tangents tell. Other
// cusps already fail the curvature test, and a straight one flips the
// tangent, so a coarse scan finds it unless the curve turned back twice
// within 1/16 of its parameter.
bool reverses(const Derivative& d) {
  constexpr int kSamples = 16;
  Vec2 last = d.velocity(0.0);
  for (int i = 1; i <= kSamples; ++i) {
    const Vec2 tangent = d.velocity(static_cast<double>(i) / kSamples);
    if (!(tangent.dot(last) > 0)) return true;
    last = tangent;
  }
  return false;
}

// Polynomials on [0, 1] in Bernstein form: coefficient i of degree n
// weighs C(n, i) u^i (1 - u)^(n - i).
template <std::size_t N>
using Bernstein = std::array<double, N>;  // degree N - 1

constexpr double binomial(int n, int k) {
  double c = 1;
  for (int i = 1; i <= k; ++i) c = c * (n - k + i) / i;
  return c;
}

// Weight of coefficients i and j in coefficient i + j of a product of
// Bernstein polynomials of degrees M - 1 and N - 1.
template <std::size_t M, std::size_t N>
constexpr std::array<std::array<double, N>, M> product_weights() {
  constexpr int m = M - 1, n = N - 1;
  std::array<std::array<double, N>, M> w{};
  for (int i = 0; i <= m; ++i)
    for (int j = 0; j <= n; ++j) w[i][j] = binomial(m, i) * binomial(n, j) / binomial(m + n, i + j);
  return w;
}

// The product of two polynomials, each in Bernstein form of its degree;
// `times(i, j)` multiplies their coefficients i and j (scalars, or vectors
// by a dot or cross product).
template <std::size_t M, std::size_t N, class Times>
Bernstein<M + N - 1> bernstein_product(Times times) {
  static constexpr auto kWeights = product_weights<M, N>();
  Bernstein<M + N - 1> c{};
  for (std::size_t i = 0; i < M; ++i)
    for (std::size_t j = 0; j < N; ++j) c[i + j] += kWeights[i][j] * times(i, j);
  return c;
}

// Whether a polynomial is positive on all of [0, 1]: all coefficients
// positive proves it; an end coefficient (the value there) not positive
// disproves it; otherwise the halves are examined (de Casteljau). Still
// undecided at `depth` 0 (within rounding of zero, or a dip narrower than
// the interval) counts as not positive.
template <std::size_t N>
bool positive_on_unit_interval(const Bernstein<N>& c, int depth) {
  if (std::all_of(c.begin(), c.end(), [](double v) { return v > 0; })) return true;
  if (!(c.front() > 0) || !(c.back() > 0) || depth == 0) return false;
  Bernstein<N> left, right, work = c;
  for (std::size_t level = 0; level < N; ++level) {
    left[level] = work[0];
    right[N - 1 - level] = work[N - 1 - level];
    for (std::size_t i = 0; i + 1 < N - level; ++i) work[i] = 0.5 * (work[i] + work[i + 1]);
  }
  return positive_on_unit_interval(left, depth - 1) && positive_on_unit_interval(right, depth - 1);
}

// Whether |κ| < κ_max along the whole curve, exactly (up to rounding)
// rather than by sampling: with B' × B'' = N(u) and |B'|² = S(u),
// |κ| = |N| / S^(3/2) < κ_max wherever κ_max² S³ − N² > 0, a degree-12
// polynomial. A cusp (S = 0) makes it non-positive in exact arithmetic; at a
// straight cusp (N ≡ 0) its zero is of sixth order and rounding can pass it,
// which is why reverses() is checked as well.
bool curvature_polynomial_positive(const Control& p, double kappa_max) {
  const std::array<Vec2, 3> velocity = {3 * (p[1] - p[0]), 3 * (p[2] - p[1]), 3 * (p[3] - p[2])};
  const std::array<Vec2, 2> acceleration = {2 * (velocity[1] - velocity[0]), 2 * (velocity[2] - velocity[1])};
  const auto speed2 = bernstein_product<3, 3>([&](int i, int j) { return velocity[i].dot(velocity[j]); });
  const auto numerator =
      bernstein_product<3, 2>([&](int i, int j) { return cross(velocity[i], acceleration[j]); });
  const auto speed4 = bernstein_product<5, 5>([&](int i, int j) { return speed2[i] * speed2[j]; });
  const auto speed6 = bernstein_product<9, 5>([&](int i, int j) { return speed4[i] * speed2[j]; });
  const auto numerator2 = bernstein_product<4, 4>([&](int i, int j) { return numerator[i] * numerator[j]; });
  const auto numerator2_12 = bernstein_product<7, 7>([&](int i, int) { return numerator2[i]; });
  Bernstein<13> margin;
  for (int k = 0; k < 13; ++k) margin[k] = kappa_max * kappa_max * speed6[k] - numerator2_12[k];
  constexpr int kDepth = 20;  // intervals of 1e-6 in the parameter
  return positive_on_unit_interval(margin, kDepth);
}

// A curve's ends: positions [m, world] and unit headings, so that the search
// builds its control points without trigonometry.
struct Ends {
  Vec2 p0, h0, p3, h3;
  Ends(const Pose2& from, const Pose2& to)
      : p0(from.x, from.y),
        h0(std::cos(from.theta), std::sin(from.theta)),
        p3(to.x, to.y),
        h3(std::cos(to.theta), std::sin(to.theta)) {}
  Control control_points(double d0, double d1) const { return {p0, p0 + d0 * h0, p3 - d1 * h3, p3}; }
};

// The search's objective [m] when the curve keeps the curvature bound, else
// infinity — except that a candidate whose objective is no better than
// `to_beat` is returned unchecked, since the search drops it either way
// and the exact test is the costly part.
double cost(const Control& p, const BezierSettings& settings, double to_beat) {
  constexpr double kInfinity = std::numeric_limits<double>::infinity();
  const Derivative d(p);
  // The ends first: most candidates of the search that fail, fail there
  // (a short control arm bends the curve sharply at its end).
  const double kappa2 = settings.kappa_max * settings.kappa_max;
  for (const double u : {0.0, 1.0}) {
    const double speed2 = d.velocity(u).squaredNorm(), numerator = (d.n2 * u + d.n1) * u + d.n0;
    if (!(numerator * numerator < kappa2 * speed2 * speed2 * speed2)) return kInfinity;
  }
  // Four Gauss pieces rather than eight halve the cost of an objective that
  // is computed for every candidate; the curves picked differ slightly.
  constexpr int kCostPieces = 4;
  Integrals total;
  for (int i = 0; i < kCostPieces; ++i) {
    const Integrals piece =
        integrate(d, static_cast<double>(i) / kCostPieces, static_cast<double>(i + 1) / kCostPieces);
    total.length += piece.length;
    total.bending += piece.bending;
  }
  const double objective = total.length + settings.bending_weight * total.bending / kappa2;
  if (objective >= to_beat) return objective;
  if (!curvature_polynomial_positive(p, settings.kappa_max) || reverses(d)) return kInfinity;
  return objective;
}

bool finite(const Pose2& p) { return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.theta); }

}  // namespace

std::string BezierSettings::validate() const {
  if (!(kappa_max > 0) || !std::isfinite(kappa_max)) return "kappa_max must be positive and finite";
  if (!(bending_weight >= 0) || !std::isfinite(bending_weight)) {
    return "bending_weight must be non-negative and finite";
  }
  return {};
}

BezierCurve::BezierCurve(const std::array<Vec2, 4>& control, double heading_at_rest)
    : control_(control), heading_at_rest_(core::wrap_angle(heading_at_rest)) {
  cumulative_.resize(kPieces + 1, 0.0);
  const Derivative derivative(control_);
  for (int i = 0; i < kPieces; ++i) {
    const double lo = static_cast<double>(i) / kPieces, hi = static_cast<double>(i + 1) / kPieces;
    cumulative_[i + 1] = cumulative_[i] + arc_length(derivative, lo, hi);
  }
  length_ = cumulative_.back();
}

CurvePoint BezierCurve::at_parameter(double u) const {
  u = std::clamp(u, 0.0, 1.0);
  CurvePoint point;
  // The ends are the control points themselves, so they are exact.
  point.position = u == 0.0 ? control_[0] : u == 1.0 ? control_[3] : position(control_, u);
  const Derivative derivative(control_);
  const Vec2 d1 = derivative.velocity(u);
  if (d1.squaredNorm() == 0.0) {
    point.heading = heading_at_rest_;
    return point;
  }
  point.heading = std::atan2(d1.y(), d1.x());
  point.curvature = derivative.curvature(u);
  return point;
}

double BezierCurve::parameter_at_length(double s) const {
  if (!(s > 0)) return 0.0;
  if (s >= length_) return 1.0;
  const auto piece_end = std::upper_bound(cumulative_.begin(), cumulative_.end(), s);
  const int piece = static_cast<int>(piece_end - cumulative_.begin()) - 1;
  double lo = static_cast<double>(piece) / kPieces, hi = static_cast<double>(piece + 1) / kPieces;
  const double base = lo, target = s - cumulative_[piece];
  const Derivative derivative(control_);
  // Newton on the arc length within the piece, kept inside a shrinking bracket.
  double u = lo + (hi - lo) * target / (cumulative_[piece + 1] - cumulative_[piece]);
  for (int iteration = 0; iteration < 30; ++iteration) {
    const double f = arc_length(derivative, base, u) - target;
    if (std::abs(f) < 1e-13) break;
    (f > 0 ? hi : lo) = u;
    const double speed = derivative.velocity(u).norm();
    const double next = speed > 0 ? u - f / speed : lo;
    u = next > lo && next < hi ? next : (lo + hi) / 2;
  }
  return u;
}

CurvePoint BezierCurve::at_length(double s) const { return at_parameter(parameter_at_length(s)); }

std::vector<CurvePoint> BezierCurve::sample(double resolution) const {
  const int steps = std::max(1, static_cast<int>(std::ceil(length_ / resolution)));
  std::vector<CurvePoint> points;
  points.reserve(steps + 1);
  for (int i = 0; i < steps; ++i) points.push_back(at_length(length_ * i / steps));
  points.push_back(at_parameter(1.0));
  return points;
}

double BezierCurve::max_abs_curvature() const {
  if (length_ == 0.0) return 0.0;
  return max_abs_curvature_of(Derivative(control_));
}

bool BezierCurve::within_curvature_bound(double kappa_max) const {
  if (length_ == 0.0) return true;
  return curvature_polynomial_positive(control_, kappa_max) && !reverses(Derivative(control_));
}

std::optional<BezierCurve> steer_bezier(const Pose2& from, const Pose2& to, const BezierSettings& settings) {
  if (!finite(from) || !finite(to)) return std::nullopt;
  const double chord = std::hypot(to.x - from.x, to.y - from.y);
  if (chord == 0.0 && core::wrap_angle(to.theta - from.theta) == 0.0) {
    const Vec2 p(from.x, from.y);
    return BezierCurve({p, p, p, p}, from.theta);
  }

  // Distances scale with the chord, plus a turning radius so that turning
  // back on the spot (chord 0) still has room for a loop.
  const double scale = chord + 1 / settings.kappa_max;
  const double step = std::pow(kGridHigh / kGridLow, 1.0 / (kGridSize - 1));
  const Ends ends(from, to);
  double best_cost = std::numeric_limits<double>::infinity();
  double best_d0 = 0, best_d1 = 0;
  std::array<double, kGridSize> grid;
  for (int i = 0; i < kGridSize; ++i) grid[i] = scale * kGridLow * std::pow(step, i);
  for (int i = 0; i < kGridSize; ++i) {
    for (int j = 0; j < kGridSize; ++j) {
      const double d0 = grid[i], d1 = grid[j];
      const double c = cost(ends.control_points(d0, d1), settings, best_cost);
      if (c < best_cost) best_cost = c, best_d0 = d0, best_d1 = d1;
    }
  }
  if (!std::isfinite(best_cost)) return std::nullopt;

  // Pattern search in log space around the best grid point; the step count
  // bound only guards against creeping along a flat valley.
  double factor = step;
  for (int moves = 0; factor > 1.02 && moves < 200; ++moves) {
    bool improved = false;
    for (const auto& [f0, f1] :
         {std::pair{factor, 1.0}, {1 / factor, 1.0}, {1.0, factor}, {1.0, 1 / factor}}) {
      const double c = cost(ends.control_points(best_d0 * f0, best_d1 * f1), settings, best_cost);
      if (c < best_cost) {
        best_cost = c, best_d0 *= f0, best_d1 *= f1;
        improved = true;
      }
    }
    if (!improved) factor = std::sqrt(factor);
  }
  return BezierCurve(ends.control_points(best_d0, best_d1), from.theta);
}

}  // namespace eugene::planning
