// Unit conversions, in one place. The code computes in SI (m, rad); files,
// tables, messages and plots speak mm and deg. Each conversion keeps the
// order of operations the code always used, so results stay bit for bit.
#pragma once

#include "controller/spatial.h"

namespace vfsim {

// deg -> rad and back, as `x * kPi / 180` and `x * 180 / kPi`.
constexpr double DegToRad(double deg) { return deg * kPi / 180; }
constexpr double RadToDeg(double rad) { return rad * 180 / kPi; }
// The factors themselves, where a value is scaled by one (the scenario
// loader's deg -> rad is `v * kRadPerDeg`, which can differ from DegToRad(v)
// in the last bit: each keeps the results it always gave).
inline constexpr double kRadPerDeg = kPi / 180;
inline constexpr double kDegPerRad = 180 / kPi;

}  // namespace vfsim
