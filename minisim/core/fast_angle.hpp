// A fast atan2 in degrees (error below 1e-12 deg) used by vision, with exact fallbacks near rounding boundaries.
#pragma once

#include <array>
#include <cmath>
#include <numbers>

namespace minisim {

/// atan2(y, x) in degrees, (-180, 180]; (0, 0) gives 0. Max error about 1e-12 deg.
double fast_atan2_deg(double y, double x);

/// Largest error fast_atan2_deg may have, with a wide margin (deg).
inline constexpr double kFastAtanErrorDeg = 1e-9;

}  // namespace minisim
