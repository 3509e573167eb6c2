#include "signals.hpp"

#include <atomic>

#include <sys/wait.h>
#include <unistd.h>

#include "progress.hpp"
#include "sinew/io/file.hpp"

namespace sinew::cli {
namespace {

constexpr int kSignals[] = {SIGINT, SIGTERM, SIGHUP};
constexpr int kChildren = 4;
std::atomic<pid_t> g_children[kChildren];  // 0: a free entry

// Only async-signal-safe calls: kill, waitpid, unlink, write, sigaction, raise, sigprocmask.
void on_signal(int sig) {
  // The encoders first: once reaped, none can write to (or recreate) a temporary.
  for (std::atomic<pid_t>& c : g_children) {
    const pid_t pid = c.load();
    if (pid > 0) {
      ::kill(pid, SIGKILL);
      ::waitpid(pid, nullptr, 0);
    }
  }
  remove_pending_temporaries();
  erase_progress_bar_from_signal();
  // Die of the same signal, so that the parent sees it (a shell reports 128 + its number).
  struct sigaction dfl {};
  dfl.sa_handler = SIG_DFL;
  ::sigemptyset(&dfl.sa_mask);
  ::sigaction(sig, &dfl, nullptr);
  ::raise(sig);
  sigset_t mask;
  ::sigemptyset(&mask);
  ::sigaddset(&mask, sig);
  ::sigprocmask(SIG_UNBLOCK, &mask, nullptr);
}

}  // namespace

void install_signal_handlers() {
  struct sigaction sa {};
  sa.sa_handler = on_signal;
  ::sigemptyset(&sa.sa_mask);
  for (int s : kSignals) ::sigaddset(&sa.sa_mask, s);  // one handler runs at a time
  for (int s : kSignals) {
    struct sigaction old {};
    // A signal ignored when sinew started (nohup, a background job) stays ignored.
    if (::sigaction(s, nullptr, &old) == 0 && old.sa_handler == SIG_IGN) continue;
    ::sigaction(s, &sa, nullptr);
  }
}

bool list_child(pid_t pid) {
  for (std::atomic<pid_t>& c : g_children) {
    pid_t expected = 0;
    if (c.compare_exchange_strong(expected, pid)) return true;
  }
  return false;
}

void unlist_child(pid_t pid) {
  for (std::atomic<pid_t>& c : g_children) {
    pid_t expected = pid;
    c.compare_exchange_strong(expected, 0);
  }
}

SignalBlock::SignalBlock() {
  sigset_t block;
  ::sigemptyset(&block);
  for (int s : kSignals) ::sigaddset(&block, s);
  ::pthread_sigmask(SIG_BLOCK, &block, &saved_);
}

SignalBlock::~SignalBlock() { ::pthread_sigmask(SIG_SETMASK, &saved_, nullptr); }

}  // namespace sinew::cli
