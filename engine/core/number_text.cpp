#include "core/number_text.h"

#include <cstdio>
#include <cstdlib>

namespace evo {

std::string shortest_decimal(double x) {
  char text[32];
  for (int digits = 1; digits <= 17; ++digits) {
    std::snprintf(text, sizeof text, "%.*g", digits, x);
    if (std::strtod(text, nullptr) == x) break;
  }
  return text;
}

}  // namespace evo
