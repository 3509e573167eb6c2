// What the tool does on SIGINT, SIGTERM and SIGHUP: stops its encoder processes, removes every
// pending output's temporary file, and dies of the signal (docs/format.md, "The command line").
#pragma once

#include <csignal>

#include <sys/types.h>

namespace sinew::cli {

// Installs the handlers; called once, first thing in main().
void install_signal_handlers();

// A child process (an encoder) that the handlers kill and reap before removing the temporaries
// it writes to. At most 4 at once; list_child returns false when the table is full.
bool list_child(pid_t pid);
void unlist_child(pid_t pid);

// Blocks the handled signals for its lifetime, so that a child is started and listed at once.
class SignalBlock {
 public:
  SignalBlock();
  ~SignalBlock();
  SignalBlock(const SignalBlock&) = delete;
  SignalBlock& operator=(const SignalBlock&) = delete;

 private:
  sigset_t saved_;
};

}  // namespace sinew::cli
