#pragma once
// Errors that reach the user: one line, naming the file and the field.
#include <stdexcept>
#include <string>

namespace evo {

// Thrown for bad input (files, values, arguments). what() is the whole one-line message,
// e.g. "fish.creature.json: genome.nodes[2].radius: 0.9 is outside [0.1, 0.4]".
class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// "file: field: problem" with empty parts left out.
inline std::string input_message(const std::string& file, const std::string& field, const std::string& problem) {
  std::string m;
  if (!file.empty()) m += file + ": ";
  if (!field.empty()) m += field + ": ";
  return m + problem;
}

}  // namespace evo
