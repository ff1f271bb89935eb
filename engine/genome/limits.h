#pragma once
// Ranges of every genome value: Table 1 of Shim & Kim where it gives one, otherwise the
// decision written next to the value. Operators and file loading keep every value inside.
namespace evo::limits {

inline constexpr double kPi = 3.14159265358979323846;

inline constexpr int kMinLinks = 3;        // Table 1
inline constexpr int kMaxLinks = 10;       // Table 1
inline constexpr double kMinLength = 0.2;  // Table 1, m
inline constexpr double kMaxLength = 1.0;  // Table 1, m
inline constexpr double kMinRadius = 0.1;  // Table 1, m
inline constexpr double kMaxRadius = 0.4;  // Table 1, m
// θ, φ, δ start at 0; the upper bound is lost in print. 2π covers every orientation.
inline constexpr double kMaxAngle = 2.0 * kPi;
inline constexpr double kMinPeriod = 0.3;  // paper §4, s
inline constexpr double kMaxPeriod = 1.2;  // paper §4, s
// Joint range per DOF (not in the paper): beyond π/2 limbs fold into their parent; below
// 0.1 rad a joint does nothing useful.
inline constexpr double kMinJointRange = 0.1;
inline constexpr double kMaxJointRange = kPi / 2.0;
// Edge scale factors (not in the paper): enough for tapering tails and growing fins.
inline constexpr double kMinScale = 0.5;
inline constexpr double kMaxScale = 1.5;
// Recursion limit per node (not in the paper): 1 (no repetition) to 4 copies in a chain.
inline constexpr int kMinRecursion = 1;
inline constexpr int kMaxRecursion = 4;
// Graph size (not in the paper): a genome this size can already express every 10-link body.
inline constexpr int kMaxNodes = 10;
inline constexpr int kMaxEdges = 20;

}  // namespace evo::limits
