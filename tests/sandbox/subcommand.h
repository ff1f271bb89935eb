#pragma once
// Shared by the command-line tests: runs `evoquarium SUBCOMMAND ARGS` as a user would, with
// stdout and stderr kept apart (the tests check that errors go to stderr, one line each).
#include <sys/wait.h>
#include <cstdlib>
#include <string>

#include "core/atomic_file.h"
#include "scratch_dir.h"

namespace evo::test {

struct Outcome {
  int code = -1;  // exit status, -1 if it did not exit
  std::string out, err;
};

inline Outcome run_subcommand(const ScratchDir& dir, const std::string& subcommand, const std::string& args) {
  const std::string out = dir.file(subcommand + ".out"), err = dir.file(subcommand + ".err");
  const int status = std::system(
      (std::string(EVQ_BINARY) + " " + subcommand + " " + args + " > '" + out + "' 2> '" + err + "'").c_str());
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, read_file(out), read_file(err)};
}

}  // namespace evo::test
