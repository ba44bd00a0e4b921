#include "core/geometry.h"

#include <algorithm>
#include <cmath>

namespace eugene::core {

double wrap_angle(double angle) {
  double wrapped = std::remainder(angle, 2.0 * kPi);
  if (wrapped <= -kPi) wrapped += 2.0 * kPi;
  return wrapped;
}

double rotation_angle_between(const Quat& a, const Quat& b) {
  const double dot = std::min(1.0, std::abs(a.dot(b)));
  return 2.0 * std::acos(dot);
}

}  // namespace eugene::core
