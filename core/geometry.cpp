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
  // atan2 of the relative rotation keeps full precision for tiny angles,
  // where acos of a dot product near 1 cannot resolve below ~1e-8 rad.
  const Quat relative = a.conjugate() * b;
  return 2.0 * std::atan2(relative.vec().norm(), std::abs(relative.w()));
}

double smoothstep(double x) {
  x = std::clamp(x, 0.0, 1.0);
  return x * x * (3.0 - 2.0 * x);
}

}  // namespace eugene::core
