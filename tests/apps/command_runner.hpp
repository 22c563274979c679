#pragma once
// Runs the freefloat binary as a user does: its output and exit status.
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <string>

namespace freefloat::test {

struct CommandResult {
  int status = -1;
  std::string out;  // stdout and stderr together
};

/// `environment` is prefixed to the command as the shell takes it ("NAME=VALUE ").
inline CommandResult runFreefloat(const std::string& args, const std::string& environment = "") {
  const std::string cmd = environment + std::string(FREEFLOAT_BINARY) + " " + args + " 2>&1";
  CommandResult r;
  // The CLI is run as a user would, through the shell (for the 2>&1).
  FILE* pipe = popen(cmd.c_str(), "r");  // NOLINT(bugprone-command-processor)
  if (pipe == nullptr) return r;
  std::array<char, 4096> buf{};
  std::size_t n = 0;
  while ((n = fread(buf.data(), 1, buf.size(), pipe)) > 0) r.out.append(buf.data(), n);
  const int raw = pclose(pipe);
  r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  return r;
}

}  // namespace freefloat::test
