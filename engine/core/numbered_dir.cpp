#include "core/numbered_dir.h"

#include <cstdio>
#include <filesystem>
#include <system_error>

#include "core/error.h"

namespace evo {

std::string make_numbered_dir(const std::string& parent, const std::string& stem) {
  namespace fs = std::filesystem;
  std::error_code ec;
  fs::create_directories(parent, ec);
  if (ec) throw InputError(input_message(parent, "", "cannot create directory: " + ec.message()));
  for (int n = 1; n < 100000; ++n) {
    char name[32];
    std::snprintf(name, sizeof name, "-%03d", n);
    const fs::path dir = fs::path(parent) / (stem + name);
    if (fs::create_directory(dir, ec)) return dir.string();
    if (ec) throw InputError(input_message(dir.string(), "", "cannot create directory: " + ec.message()));
  }
  throw InputError(input_message(parent, "", "no free " + stem + "-NNN folder left"));
}

}  // namespace evo
