#pragma once
// Shared by the tests that run programs: a shell command's exit code and its output.
#include <sys/wait.h>
#include <cstdio>
#include <string>

namespace evo::test {

struct CommandResult {
  int code = -1;
  std::string out;  // stdout and stderr
};

// Runs `command` through the shell with stderr joined to stdout.
inline CommandResult run_command(const std::string& command) {
  CommandResult r;
  const std::string cmd = command + " 2>&1";
  std::FILE* p = ::popen(cmd.c_str(), "r");
  if (!p) return r;
  char buf[4096];
  size_t n;
  while ((n = std::fread(buf, 1, sizeof buf, p)) > 0) r.out.append(buf, n);
  const int status = ::pclose(p);
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

}  // namespace evo::test
