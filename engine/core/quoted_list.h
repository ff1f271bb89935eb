#pragma once
// The names of a table's entries for a one-line error: "a", "b" or "c" (each quoted; "or"
// before the last). One spelling for every "X is not ..." message (waters, joints, brain
// layouts, training recipes).
#include <iterator>
#include <string>

namespace evo {

template <typename List, typename Name>
std::string quoted_list(const List& items, Name name) {
  std::string out;
  const size_t n = std::size(items);
  for (size_t i = 0; i < n; ++i)
    out += (i == 0 ? "" : i + 1 == n ? " or " : ", ") + std::string("\"") + name(items[i]) + "\"";
  return out;
}

}  // namespace evo
