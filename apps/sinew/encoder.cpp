#include "encoder.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <stdexcept>

#include <fcntl.h>
#include <spawn.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include "signals.hpp"
#include "sinew/core/diagnostics.hpp"

extern char** environ;

namespace sinew::cli {
namespace {

struct Child {
  pid_t pid = -1;
  int input = -1;   // its stdin's write end, when asked for
  int output = -1;  // its stdout and stderr, one pipe's read end
  int error = 0;    // errno of a failed start (ENOENT: not on PATH)
};

// Starts argv[0] from PATH with its stdout and stderr into one pipe (and its stdin from another
// when with_input), listed for the signal handlers.
Child spawn(const std::vector<std::string>& args, bool with_input) {
  Child c;
  int in[2] = {-1, -1}, out[2] = {-1, -1};
  if ((with_input && ::pipe2(in, O_CLOEXEC) != 0) || ::pipe2(out, O_CLOEXEC) != 0) {
    c.error = errno;
    for (int fd : {in[0], in[1], out[0], out[1]}) {
      if (fd >= 0) ::close(fd);
    }
    return c;
  }
  std::vector<char*> argv;
  for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  if (with_input) posix_spawn_file_actions_adddup2(&actions, in[0], 0);
  posix_spawn_file_actions_adddup2(&actions, out[1], 1);
  posix_spawn_file_actions_adddup2(&actions, out[1], 2);
  // The child starts with no signal blocked and SIGPIPE at its default (sinew ignores it).
  posix_spawnattr_t attr;
  posix_spawnattr_init(&attr);
  sigset_t none, pipe;
  sigemptyset(&none);
  sigemptyset(&pipe);
  sigaddset(&pipe, SIGPIPE);
  posix_spawnattr_setsigmask(&attr, &none);
  posix_spawnattr_setsigdefault(&attr, &pipe);
  posix_spawnattr_setflags(&attr, POSIX_SPAWN_SETSIGMASK | POSIX_SPAWN_SETSIGDEF);
  {
    SignalBlock block;  // started and listed at once, or a signal could orphan it
    c.error = ::posix_spawnp(&c.pid, argv[0], &actions, &attr, argv.data(), environ);
    if (c.error == 0 && !list_child(c.pid)) c.error = EAGAIN;
    if (c.error != 0 && c.pid > 0) {
      ::kill(c.pid, SIGKILL);
      ::waitpid(c.pid, nullptr, 0);
    }
  }
  posix_spawn_file_actions_destroy(&actions);
  posix_spawnattr_destroy(&attr);
  if (with_input) ::close(in[0]);
  ::close(out[1]);
  if (c.error != 0) {
    if (with_input) ::close(in[1]);
    ::close(out[0]);
    c.pid = -1;
    return c;
  }
  c.input = with_input ? in[1] : -1;
  c.output = out[0];
  return c;
}

// Waits for a listed child and reaps it, unlisting it first: a reaped pid may be reused, and the
// signal handler must not kill another process by it.
int reap(pid_t pid) {
  siginfo_t info;
  while (::waitid(P_PID, pid, &info, WEXITED | WNOWAIT) != 0 && errno == EINTR) {
  }
  SignalBlock block;
  unlist_child(pid);
  int status = -1;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  return status;
}

// Reads fd to its end and closes it, keeping the last 16 KiB.
std::string read_all(int fd) {
  std::string text;
  char buf[4096];
  for (;;) {
    const ssize_t n = ::read(fd, buf, sizeof buf);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;
    text.append(buf, static_cast<std::size_t>(n));
    if (text.size() > (32u << 10)) text.erase(0, text.size() - (16u << 10));
  }
  ::close(fd);
  return text;
}

// A program's messages as one line: its last three non-blank lines, controls escaped.
std::string summary(const std::string& text) {
  std::vector<std::string> lines;
  std::size_t at = 0;
  while (at < text.size()) {
    std::size_t end = text.find_first_of("\r\n", at);
    if (end == std::string::npos) end = text.size();
    const std::string line = text.substr(at, end - at);
    if (line.find_first_not_of(" \t") != std::string::npos) lines.push_back(line);
    at = end + 1;
  }
  std::string out;
  for (std::size_t i = lines.size() > 3 ? lines.size() - 3 : 0; i < lines.size(); ++i) {
    out += (out.empty() ? "" : " | ") + escape_controls(lines[i]);
  }
  return out.size() > 400 ? out.substr(out.size() - 400) : out;
}

bool blank(const std::string& text) { return text.find_first_not_of(" \t\r\n") == std::string::npos; }

// Why an .mp4 is not whole ("" when it is): its top-level boxes must tile the file exactly and
// hold the movie header (moov, written last by ffmpeg) and the media data (mdat).
std::string mp4_defect(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  in.seekg(0, std::ios::end);
  const std::uint64_t size = static_cast<std::uint64_t>(in.tellg());
  bool moov = false, mdat = false;
  for (std::uint64_t at = 0; at < size;) {
    unsigned char h[16];
    in.seekg(static_cast<std::streamoff>(at));
    if (size - at < 8 || !in.read(reinterpret_cast<char*>(h), 8)) return "it ends inside a box header";
    std::uint64_t box = (std::uint64_t{h[0]} << 24) | (h[1] << 16) | (h[2] << 8) | h[3];
    const std::string type(reinterpret_cast<const char*>(h + 4), 4);
    if (box == 1) {  // a 64-bit size follows
      if (size - at < 16 || !in.read(reinterpret_cast<char*>(h + 8), 8)) return "it ends inside a box header";
      box = 0;
      for (int i = 8; i < 16; ++i) box = (box << 8) | h[i];
    } else if (box == 0) {
      box = size - at;  // to the end of the file
    }
    if (box < 8 || box > size - at) return "its '" + escape_controls(type) + "' box is cut off";
    moov = moov || type == "moov";
    mdat = mdat || type == "mdat";
    at += box;
  }
  if (!moov) return "it has no movie header (moov box): the encoder did not finish it";
  if (!mdat) return "it has no media data (mdat box)";
  return "";
}

// Why a .gif is not whole: it must start with a GIF signature and end with the trailer byte.
std::string gif_defect(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  char head[6] = {};
  in.read(head, 6);
  if (!in || (std::memcmp(head, "GIF89a", 6) != 0 && std::memcmp(head, "GIF87a", 6) != 0)) return "it is not a GIF";
  in.seekg(-1, std::ios::end);
  char last = 0;
  if (!in.get(last) || last != 0x3B) return "it does not end with the GIF trailer: the encoder did not finish it";
  return "";
}

}  // namespace

Encoder::Encoder(const std::string& out, Kind kind, int width, int height, double fps) : out_(out), kind_(kind) {
  frame_bytes_ = static_cast<std::size_t>(width) * height * 3;
  char size[32], rate[32];
  std::snprintf(size, sizeof size, "%dx%d", width, height);
  std::snprintf(rate, sizeof rate, "%.9g", fps);
  std::vector<std::string> args = {"ffmpeg", "-hide_banner", "-nostats", "-loglevel", "error", "-y", "-f", "rawvideo",
                                   "-pix_fmt", "rgb24", "-s", size, "-r", rate, "-i", "-"};
  if (kind == Kind::mp4) {
    args.insert(args.end(), {"-c:v", "libx264", "-pix_fmt", "yuv420p", "-crf", "20"});
  } else {
    args.insert(args.end(), {"-vf", "split[a][b];[a]palettegen[p];[b][p]paletteuse"});
  }
  args.push_back("file:" + out_.temp_path());  // "file:": a ':' in the name is no protocol
  const Child c = spawn(args, true);
  if (c.pid < 0) {
    throw std::runtime_error(out_.fail(std::string("cannot start ffmpeg: ") + std::strerror(c.error)).errors().front().message);
  }
  pid_ = c.pid;
  input_ = c.input;
  SignalBlock block;  // the reader starts (and stays) with the signals blocked: they go to the main thread
  reader_ = std::thread([this, fd = c.output] { messages_ = read_all(fd); });
}

Encoder::~Encoder() {
  if (pid_ > 0) ::kill(pid_, SIGKILL);  // given up: nothing it writes is kept
  stop();
}

int Encoder::stop() {
  if (input_ >= 0) ::close(input_);
  input_ = -1;
  int status = -1;
  if (pid_ > 0) status = reap(pid_);
  pid_ = -1;
  if (reader_.joinable()) reader_.join();
  return status;
}

void Encoder::fail(const std::string& cause, int err) {
  throw std::runtime_error(out_.fail(cause, err).errors().front().message);
}

void Encoder::add(const std::vector<std::uint8_t>& rgb) {
  SINEW_ASSERT(rgb.size() == frame_bytes_ && input_ >= 0);
  std::size_t at = 0;
  while (at < rgb.size()) {
    const ssize_t n = ::write(input_, rgb.data() + at, rgb.size() - at);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      stop();
      const std::string said = summary(messages_);
      fail("ffmpeg stopped taking frames" + (said.empty() ? std::string() : ": " + said),
           said.find("No space left") != std::string::npos ? ENOSPC : 0);
    }
    at += static_cast<std::size_t>(n);
  }
  ++frames_;
}

void Encoder::finish() {
  const int status = stop();
  const std::string said = summary(messages_);
  const int err = said.find("No space left") != std::string::npos ? ENOSPC : 0;
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    char how[64];
    if (WIFSIGNALED(status)) {
      std::snprintf(how, sizeof how, "ffmpeg was killed by signal %d", WTERMSIG(status));
    } else {
      std::snprintf(how, sizeof how, "ffmpeg failed (exit status %d)", WIFEXITED(status) ? WEXITSTATUS(status) : -1);
    }
    fail(how + (said.empty() ? std::string() : ": " + said), err);
  }
  // At -loglevel error ffmpeg prints nothing unless something failed, and some failures (the
  // trailer not written to a full disk) still exit 0.
  if (!blank(messages_)) fail("ffmpeg reported an error though it exited 0: " + said, err);
  struct stat st {};
  if (::stat(out_.temp_path().c_str(), &st) != 0 || st.st_size == 0) fail("ffmpeg wrote no file");
  const std::string defect = kind_ == Kind::mp4 ? mp4_defect(out_.temp_path()) : gif_defect(out_.temp_path());
  if (!defect.empty()) fail("the video ffmpeg wrote is incomplete: " + defect);
  // The frames in it, counted by ffprobe (it ships with ffmpeg; without it the checks above stand).
  const Child probe = spawn({"ffprobe", "-v", "error", "-select_streams", "v:0", "-count_packets", "-show_entries",
                             "stream=nb_read_packets", "-of", "csv=p=0", "file:" + out_.temp_path()},
                            false);
  if (probe.pid > 0) {
    const std::string text = read_all(probe.output);
    const int probed = reap(probe.pid);
    char* end = nullptr;
    const long long n = std::strtoll(text.c_str(), &end, 10);
    if (!WIFEXITED(probed) || WEXITSTATUS(probed) != 0 || end == text.c_str() || !blank(end)) {
      fail("ffprobe cannot read the video ffmpeg wrote: " + summary(text));
    }
    if (n != frames_) {
      fail("the video ffmpeg wrote holds " + std::to_string(n) + " frames of the " + std::to_string(frames_) + " sent");
    }
  }
  if (Status s = out_.commit(); !s) throw std::runtime_error(s.errors().front().message);
}

}  // namespace sinew::cli
