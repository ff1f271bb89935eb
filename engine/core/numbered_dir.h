#pragma once
// A new folder for a run that must not overwrite an earlier one: "<parent>/<stem>-001",
// "-002", ... The sandbox saves each evolution it starts this way.
#include <string>

namespace evo {

// Creates (with `parent` if needed) the first "<parent>/<stem>-NNN" that does not exist yet
// and returns its path. Creating is the test, so two programs never get the same folder.
// Throws InputError naming the folder if it cannot be made.
std::string make_numbered_dir(const std::string& parent, const std::string& stem);

}  // namespace evo
