// A progress bar for long runs (simulating, rendering, exporting), drawn on stderr when it is a
// terminal: redrawn at most 10 times a second and erased when the run ends, so that nothing of it
// stays in the terminal or reaches a file or a pipe.
#pragma once

#include <chrono>
#include <string>

namespace sinew::cli {

class Progress {
 public:
  // what names the units counted ("step", "frame"); total is the count at the end. Shown only
  // when enabled (not --quiet) and stderr is a terminal.
  Progress(std::string what, long long total, bool enabled);
  ~Progress();  // erases the bar
  Progress(const Progress&) = delete;
  Progress& operator=(const Progress&) = delete;

  // done of total reached; draws when 0.1 s have passed since the last drawing (or at the first).
  void update(long long done);
  // Erases the bar (before printing a result, say); a later update() draws it again.
  void erase();

 private:
  std::string what_;
  long long total_ = 0;
  bool shown_ = false;  // enabled and on a terminal
  bool drawn_ = false;  // a bar is on the terminal now
  std::chrono::steady_clock::time_point start_, last_;
};

// Erases a bar that is on the terminal, from a signal handler (async-signal-safe: one write()).
void erase_progress_bar_from_signal();

}  // namespace sinew::cli
