#pragma once
// Whole-file reads and atomic writes: a write goes to a temporary file beside the target and
// is renamed over it, so a reader never sees half a file and a failure leaves nothing behind.
#include <string>
#include <string_view>

namespace evo {

// Writes `bytes` to `path` atomically. Throws InputError naming the path on failure.
void write_file_atomic(const std::string& path, std::string_view bytes);

// Reads a whole file. Throws InputError naming the path if it cannot be read or is larger
// than max_bytes (a creature or path file is never megabytes; garbage might be).
std::string read_file(const std::string& path, size_t max_bytes = 64u << 20);

}  // namespace evo
