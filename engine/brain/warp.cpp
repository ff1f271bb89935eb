#include "brain/warp.h"

#include <algorithm>
#include <cmath>

namespace evo {

namespace {
constexpr double kPi = 3.14159265358979323846;
}

double clamp_warp(double p) { return std::clamp(p, -kMaxWarp, kMaxWarp); }

double time_warp(double tau, double p) { return tau + clamp_warp(p) / kPi * std::sin(kPi * tau); }

double time_warp_rate(double tau, double p) { return 1.0 + clamp_warp(p) * std::cos(kPi * tau); }

}  // namespace evo
