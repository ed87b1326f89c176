// Degrees ↔ radians: configs and robot files give angles in degrees, wsd computes in radians.
#pragma once

#include <cmath>

namespace wsd {

constexpr double Radians(double degrees) { return degrees * M_PI / 180.0; }
constexpr double Degrees(double radians) { return radians * 180.0 / M_PI; }

}  // namespace wsd
