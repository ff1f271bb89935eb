#pragma once
// What a rank's floating-point results depend on besides its input: the machine's number
// formats, the compiler, the program's own bytes, and the shared libraries the simulation's
// arithmetic runs in (ODE, the C maths library). Ranks compare identities before any work
// (dist/mpi_session.h): two builds of the same source with other flags or another compiler
// give other bits, and a run over them would not equal the run on one machine.
#include <string>
#include <utility>
#include <vector>

namespace evo::dist {

struct BuildIdentity {
  std::vector<std::pair<std::string, std::string>> fields;  // name, value; in the order compared
  std::string encode() const;                               // "name=value\n" per field
  static BuildIdentity decode(const std::string& text);
};

// This process's identity (hashes its executable and libraries: some milliseconds).
BuildIdentity this_build();

// "" when equal, else the first field that differs: "executable 9c1d... here, 3fa2... there".
std::string identity_difference(const BuildIdentity& here, const BuildIdentity& there);

// FNV-1a 64 of a file's bytes as 16 hex digits; "unreadable" if it cannot be read.
std::string file_hash(const std::string& path);

}  // namespace evo::dist
