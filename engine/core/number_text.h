#pragma once
// Numbers as a user reads them back: in error messages and start lines, a value the user typed
// or a file holds is printed with the fewest digits that mean the same double (0.25, not
// 0.250000; 0.1, not 0.10000000000000001).
#include <string>

namespace evo {

// The fewest significant digits (%g, 1 to 17) that read back as exactly x: 0.25, 1e+300, 0.1.
std::string shortest_decimal(double x);

}  // namespace evo
