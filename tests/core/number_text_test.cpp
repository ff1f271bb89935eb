#include "core/number_text.h"

#include <cstdlib>
#include <limits>

#include <gtest/gtest.h>

namespace evo {
namespace {

TEST(NumberText, TheShortestDecimalHasTheFewestDigitsThatReadBackAsTheSameDouble) {
  EXPECT_EQ(shortest_decimal(0.25), "0.25");
  EXPECT_EQ(shortest_decimal(0.1), "0.1");  // not 0.10000000000000001
  EXPECT_EQ(shortest_decimal(0.3), "0.3");
  EXPECT_EQ(shortest_decimal(2.0), "2");
  EXPECT_EQ(shortest_decimal(1e300), "1e+300");
  EXPECT_EQ(shortest_decimal(-0.5), "-0.5");
  // Every double reads back exactly, however many digits it needs (at most 17).
  for (double x : {1.0 / 3.0, 0.1 + 0.2, std::numeric_limits<double>::min(), 123456.789e-7})
    EXPECT_EQ(std::strtod(shortest_decimal(x).c_str(), nullptr), x) << shortest_decimal(x);
}

}  // namespace
}  // namespace evo
