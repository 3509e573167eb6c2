#include "progress.hpp"

#include <atomic>
#include <cstdio>

#include <unistd.h>

namespace sinew::cli {
namespace {

constexpr char kErase[] = "\r\033[K";  // to the line's start, then clear to its end
std::atomic<bool> g_drawn{false};     // a bar is on the terminal, for the signal handler

}  // namespace

Progress::Progress(std::string what, long long total, bool enabled)
    : what_(std::move(what)), total_(total), shown_(enabled && total > 0 && ::isatty(2) != 0),
      start_(std::chrono::steady_clock::now()) {}

Progress::~Progress() { erase(); }

void Progress::update(long long done) {
  if (!shown_) return;
  const auto now = std::chrono::steady_clock::now();
  if (drawn_ && now - last_ < std::chrono::milliseconds(100)) return;
  last_ = now;
  const double share = total_ > 0 ? static_cast<double>(done) / static_cast<double>(total_) : 1.0;
  constexpr int kWidth = 30;
  const int filled = static_cast<int>(kWidth * std::min(1.0, std::max(0.0, share)));
  const double elapsed = std::chrono::duration<double>(now - start_).count();
  char left[32] = "";
  if (share > 0.0 && elapsed > 1.0) {
    const long long s = static_cast<long long>(elapsed * (1.0 - share) / share + 0.5);
    std::snprintf(left, sizeof left, ", %lld:%02lld left", s / 60, s % 60);
  }
  std::fprintf(stderr, "%s[%s%s] %3d%% %s %lld/%lld%s", kErase, std::string(filled, '#').c_str(),
               std::string(kWidth - filled, ' ').c_str(), static_cast<int>(100 * share), what_.c_str(), done,
               total_, left);
  std::fflush(stderr);
  drawn_ = true;
  g_drawn.store(true);
}

void Progress::erase() {
  if (!drawn_) return;
  std::fputs(kErase, stderr);
  std::fflush(stderr);
  drawn_ = false;
  g_drawn.store(false);
}

void erase_progress_bar_from_signal() {
  if (g_drawn.load()) {
    const ssize_t n = ::write(2, kErase, sizeof kErase - 1);
    (void)n;
  }
}

}  // namespace sinew::cli
