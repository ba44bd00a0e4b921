#include "locomotion/path_spec.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <sstream>
#include <vector>

#include "core/files.h"

namespace eugene::locomotion {
namespace {

using core::Vec2;

constexpr double kStep = 0.001;  // [m] resolution of the densely sampled path
constexpr std::size_t kMaxSpecBytes = 1u << 20;
constexpr double kMaxPathLength = 10'000.0;  // [m] bounds the dense samples

// The path geometry sampled every kStep metres.
struct DensePath {
  std::vector<core::Vec2> position;
  std::vector<double> heading;
  std::vector<double> curvature;  // [1/m]
  std::vector<double> speed;      // [m/s] cruise speed in force at each sample

  double length() const {
    return position.size() < 2 ? 0.0 : kStep * static_cast<double>(position.size() - 1);
  }
};

struct Parser {
  const std::string& name;
  int line = 0;
  double speed = 1.0;
  double accel = 0.8;
  double corner = 1.0;
  bool from_rest = false;
  bool to_rest = false;
  double hold_start = 0.0;
  double hold_end = 0.0;
  bool started_moving = false;
  DensePath path{};

  std::unexpected<core::Error> error(const std::string& reason) const {
    return core::bad_input(name, line, reason);
  }

  void push(const core::Vec2& p, double heading, double curvature) {
    path.position.push_back(p);
    path.heading.push_back(heading);
    path.curvature.push_back(curvature);
    path.speed.push_back(speed);
  }

  // Extends the path by `length` metres with curvature kappa(s) along the piece.
  template <class Kappa>
  core::Result<void> extend(double length, Kappa kappa) {
    if (path.length() + length > kMaxPathLength) return error("path longer than 10 km");
    if (hold_end > 0.0) return error("a hold may only come before all motion or after it");
    // The sample joining two segments takes the lower of their speeds.
    path.speed.back() = started_moving ? std::min(path.speed.back(), speed) : speed;
    started_moving = true;
    const int steps = std::max(1, static_cast<int>(std::lround(length / kStep)));
    const double ds = length / steps;
    core::Vec2 p = path.position.back();
    double theta = path.heading.back();
    path.curvature.back() = kappa(0.0);
    for (int i = 1; i <= steps; ++i) {
      // Midpoint rule on the heading keeps arcs on their circle to O(ds^3).
      const double s0 = (i - 1) * ds;
      const double theta_mid = theta + 0.5 * ds * kappa(s0 + 0.25 * ds);
      theta += ds * kappa(s0 + 0.5 * ds);
      p += ds * core::Vec2(std::cos(theta_mid), std::sin(theta_mid));
      push(p, theta, kappa(s0 + ds));
    }
    return {};
  }
};

core::Result<double> number(const Parser& parser, const std::string& token) {
  double value = 0.0;
  const auto [end, ec] = std::from_chars(token.data(), token.data() + token.size(), value);
  if (ec != std::errc() || end != token.data() + token.size()) {
    return parser.error("'" + token + "' is not a number");
  }
  if (!std::isfinite(value)) return parser.error("'" + token + "' is not finite");
  return value;
}

// The S-curve's curvature is A sin(2 pi s / L): zero at both ends, so it joins
// straight pieces without a pop. A is chosen so the lateral shift is `offset`.
double scurve_amplitude(double length, double offset) {
  const auto shift = [length](double amplitude) {
    const int n = 2000;
    double y = 0.0;
    for (int i = 0; i < n; ++i) {
      const double s = (i + 0.5) * length / n;
      const double theta = amplitude * length / (2 * core::kPi) * (1 - std::cos(2 * core::kPi * s / length));
      y += std::sin(theta) * length / n;
    }
    return y;
  };
  double lo = 0.0, hi = 1.0;
  const double target = std::abs(offset);
  while (shift(hi) < target && hi < 1e3) hi *= 2;
  for (int i = 0; i < 80; ++i) {
    const double mid = 0.5 * (lo + hi);
    (shift(mid) < target ? lo : hi) = mid;
  }
  return offset < 0 ? -0.5 * (lo + hi) : 0.5 * (lo + hi);
}

core::Result<void> turn_toward(Parser& parser, const core::Vec2& target) {
  const core::Vec2 start = parser.path.position.back();
  const double theta0 = parser.path.heading.back();
  const core::Vec2 forward(std::cos(theta0), std::sin(theta0));
  const core::Vec2 to_target = target - start;
  if (to_target.norm() < 1e-9) return parser.error("waypoint is where the path already is");
  const double side = forward.x() * to_target.y() - forward.y() * to_target.x();
  const double aim = std::atan2(side, forward.dot(to_target));
  if (std::abs(aim) < 1e-9) return {};
  const double sign = aim > 0 ? 1.0 : -1.0;
  const double r = parser.corner;
  // After turning by phi on the corner circle, the tangent must point at the target.
  const auto miss = [&](double phi) {
    const core::Vec2 local(r * std::sin(phi), sign * r * (1 - std::cos(phi)));
    const core::Vec2 p = start + Eigen::Rotation2Dd(theta0) * local;
    const double heading = theta0 + sign * phi;
    const core::Vec2 dir(std::cos(heading), std::sin(heading));
    const core::Vec2 rest = target - p;
    return std::pair{dir.x() * rest.y() - dir.y() * rest.x(), dir.dot(rest)};
  };
  double lo = 0.0, hi = -1.0;
  const int scan = 3600;
  for (int i = 1; i <= scan; ++i) {
    const double phi = 2 * core::kPi * i / scan;
    const auto [cross, along] = miss(phi);
    if (sign * cross <= 0 && along > 0) {
      hi = phi;
      lo = 2 * core::kPi * (i - 1) / scan;
      break;
    }
  }
  if (hi < 0) return parser.error("waypoint lies inside the corner circle: lower 'corner' or move the point");
  for (int i = 0; i < 60; ++i) {
    const double mid = 0.5 * (lo + hi);
    (sign * miss(mid).first > 0 ? lo : hi) = mid;
  }
  const double kappa = sign / r;
  return parser.extend(r * 0.5 * (lo + hi), [kappa](double) { return kappa; });
}

core::Result<void> parse_command(Parser& parser, const std::vector<std::string>& words) {
  const std::string& command = words[0];
  const auto args = [&](std::size_t count) -> core::Result<std::vector<double>> {
    if (words.size() != count + 1) {
      return parser.error(command + " takes " + std::to_string(count) + " number(s), got " +
                          std::to_string(words.size() - 1));
    }
    std::vector<double> values;
    for (std::size_t i = 1; i < words.size(); ++i) {
      auto value = number(parser, words[i]);
      if (!value) return std::unexpected(value.error());
      values.push_back(*value);
    }
    return values;
  };
  const auto positive = [&](double value, const char* what) -> core::Result<void> {
    if (value > 0) return {};
    return parser.error(command + ": " + what + " must be positive");
  };

  if (command == "from_rest" || command == "to_rest") {
    if (auto a = args(0); !a) return std::unexpected(a.error());
    (command == "from_rest" ? parser.from_rest : parser.to_rest) = true;
    return {};
  }
  if (command == "start") {
    auto a = args(3);
    if (!a) return std::unexpected(a.error());
    if (parser.started_moving) return parser.error("start must come before the segments");
    parser.path = DensePath{};
    parser.push(core::Vec2((*a)[0], (*a)[1]), core::deg_to_rad((*a)[2]), 0.0);
    return {};
  }
  auto a = args(command == "arc" || command == "scurve" || command == "waypoint" ? 2 : 1);
  if (!a) return std::unexpected(a.error());
  const std::vector<double>& v = *a;
  if (command == "speed") {
    if (auto ok = positive(v[0], "speed"); !ok) return ok;
    if (v[0] > 3.0) return parser.error("speed: over 3 m/s is not a walk");
    parser.speed = v[0];
    return {};
  }
  if (command == "accel") {
    if (auto ok = positive(v[0], "acceleration"); !ok) return ok;
    parser.accel = v[0];
    return {};
  }
  if (command == "corner") {
    if (auto ok = positive(v[0], "radius"); !ok) return ok;
    parser.corner = v[0];
    return {};
  }
  if (command == "hold") {
    if (v[0] < 0) return parser.error("hold: duration must not be negative");
    (parser.started_moving ? parser.hold_end : parser.hold_start) += v[0];
    return {};
  }
  if (command == "straight") {
    if (auto ok = positive(v[0], "length"); !ok) return ok;
    return parser.extend(v[0], [](double) { return 0.0; });
  }
  if (command == "arc") {
    if (auto ok = positive(v[0], "radius"); !ok) return ok;
    if (v[1] == 0) return parser.error("arc: angle must not be zero");
    const double kappa = (v[1] > 0 ? 1.0 : -1.0) / v[0];
    return parser.extend(v[0] * std::abs(core::deg_to_rad(v[1])), [kappa](double) { return kappa; });
  }
  if (command == "scurve") {
    if (auto ok = positive(v[0], "length"); !ok) return ok;
    const double amplitude = scurve_amplitude(v[0], v[1]);
    const double length = v[0];
    return parser.extend(
        length, [amplitude, length](double s) { return amplitude * std::sin(2 * core::kPi * s / length); });
  }
  if (command == "waypoint") {
    const core::Vec2 target(v[0], v[1]);
    if (auto turned = turn_toward(parser, target); !turned) return turned;
    const double remaining = (target - parser.path.position.back()).norm();
    if (remaining < kStep) return {};
    return parser.extend(remaining, [](double) { return 0.0; });
  }
  return parser.error("unknown command '" + command +
                      "' (start, speed, accel, from_rest, to_rest, straight, arc, scurve, waypoint, "
                      "corner, hold)");
}

// Times the dense path: speed rises and falls at the acceleration limit,
// looks ahead to every lower cruise speed (and the stop), and is integrated
// in sub-steps of the frame time.
Trajectory time_path(const Parser& parser, double fps) {
  const DensePath& path = parser.path;
  const double length = path.length();
  const std::size_t last = path.position.size() - 1;
  const double a = parser.accel;
  // allowed[i]: the highest speed at sample i from which every later limit can be met.
  std::vector<double> allowed(path.speed);
  if (parser.to_rest) allowed[last] = 0.0;
  for (std::size_t i = last; i-- > 0;) {
    allowed[i] = std::min(allowed[i], std::sqrt(allowed[i + 1] * allowed[i + 1] + 2 * a * kStep));
  }
  const auto at = [&](double s) {
    return std::min(last, static_cast<std::size_t>(std::max(0.0, s / kStep)));
  };

  Trajectory trajectory;
  trajectory.fps = fps;
  const auto record = [&](double s, double v) {
    const std::size_t i = at(s);
    const std::size_t j = std::min(last, i + 1);
    const double t = std::clamp(s / kStep - static_cast<double>(i), 0.0, 1.0);
    TrajectorySample sample;
    sample.position = (1 - t) * path.position[i] + t * path.position[j];
    sample.heading = core::wrap_angle((1 - t) * path.heading[i] + t * path.heading[j]);
    sample.v = v;
    sample.omega = v * ((1 - t) * path.curvature[i] + t * path.curvature[j]);
    trajectory.samples.push_back(sample);
  };
  const int hold_start_frames = static_cast<int>(std::lround(parser.hold_start * fps));
  for (int f = 0; f < hold_start_frames; ++f) record(0.0, 0.0);

  constexpr int kSubsteps = 50;
  const double dt = 1.0 / (fps * kSubsteps);
  double s = 0.0;
  double v = parser.from_rest ? 0.0 : allowed[0];
  record(s, v);
  while (s < length) {
    for (int k = 0; k < kSubsteps && s < length; ++k) {
      const double limit = allowed[at(s)];
      v = std::clamp(limit, v - a * dt, v + a * dt);
      // Never stall before the end: a stop profile reaches zero only there.
      v = std::max(v, parser.to_rest ? std::min(a * dt, limit + a * dt) : 1e-3);
      s = std::min(length, s + v * dt);
    }
    record(s, s >= length && parser.to_rest ? 0.0 : v);
  }
  const int hold_end_frames = static_cast<int>(std::lround(parser.hold_end * fps));
  for (int f = 0; f < hold_end_frames; ++f) record(length, 0.0);
  return trajectory;
}

}  // namespace

core::Result<Trajectory> parse_path_spec(std::string_view text, const std::string& display_name, double fps) {
  if (!(fps > 0) || fps > 1000) return core::bad_input(display_name, 0, "frame rate must be in (0, 1000]");
  Parser parser{.name = display_name};
  parser.push(core::Vec2::Zero(), 0.0, 0.0);
  std::size_t begin = 0;
  while (begin <= text.size()) {
    std::size_t end = text.find_first_of("\r\n", begin);
    if (end == std::string_view::npos) end = text.size();
    ++parser.line;
    std::string_view row = text.substr(begin, end - begin);
    if (const auto hash = row.find('#'); hash != std::string_view::npos) row = row.substr(0, hash);
    std::istringstream words_in{std::string(row)};
    std::vector<std::string> words;
    for (std::string word; words_in >> word;) words.push_back(word);
    if (!words.empty()) {
      if (auto ok = parse_command(parser, words); !ok) return std::unexpected(ok.error());
    }
    if (end < text.size() && text[end] == '\r' && end + 1 < text.size() && text[end + 1] == '\n') ++end;
    begin = end + 1;
  }
  if (parser.path.length() <= 0.0) return core::bad_input(display_name, 0, "the path has no segments");
  if (parser.hold_start > 0) parser.from_rest = true;
  if (parser.hold_end > 0) parser.to_rest = true;
  return time_path(parser, fps);
}

core::Result<Trajectory> read_path_spec(const std::filesystem::path& path, double fps) {
  auto text = core::read_file(path, kMaxSpecBytes);
  if (!text) return std::unexpected(text.error());
  return parse_path_spec(*text, path.string(), fps);
}

}  // namespace eugene::locomotion
