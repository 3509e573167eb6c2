// Runs the sinew binary under test with arguments, for the CLI tests that read its stdout.
#pragma once

#include <sys/wait.h>

#include <cstdio>
#include <string>

namespace sinew::test {

struct CliRun {
  int status = -1;  // exit status, or -1 when it did not exit normally
  std::string out;  // all of the stream read: stdout for run_sinew, stderr for run_sinew_stderr
};

// Runs sinew with args through the shell; redirect says which stream the pipe reads.
inline CliRun run_sinew_with(const std::string& args, const char* redirect) {
  CliRun r;
  const std::string cmd = std::string(SINEW_BIN) + " " + args + redirect;
  FILE* p = ::popen(cmd.c_str(), "r");
  if (p == nullptr) return r;
  char buf[65536];
  std::size_t n;
  while ((n = std::fread(buf, 1, sizeof buf, p)) > 0) r.out.append(buf, n);
  const int w = ::pclose(p);
  r.status = WIFEXITED(w) ? WEXITSTATUS(w) : -1;
  return r;
}

// Stderr dropped, stdout read.
inline CliRun run_sinew(const std::string& args) { return run_sinew_with(args, " 2>/dev/null"); }

// Stdout dropped, stderr read.
inline CliRun run_sinew_stderr(const std::string& args) { return run_sinew_with(args, " 2>&1 >/dev/null"); }

}  // namespace sinew::test
