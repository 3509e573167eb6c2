// What `sinew` leaves on disk when a write goes wrong or the run is stopped: a video is kept only
// when the encoder succeeded and the file holds every frame (a stand-in ffmpeg fails each way a
// real one can); SIGINT and SIGTERM leave no temporary and no output, and kill sinew with that
// signal; a progress bar shows only on a terminal, and is erased.
#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "test_util.hpp"

namespace {

namespace fs = std::filesystem;
using sinew::test::TempDir;

const std::string kModels = SINEW_MODELS_DIR;
const std::string kWave = kModels + "/human.xml --animation " + kModels + "/clips/wave.xml";

struct Outcome {
  int status = -1;  // exit status, or 128 + the signal that killed it
  std::string out, err;
};

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// Runs `env ENV sinew ARGS` through the shell, stdout and stderr captured apart.
Outcome run(const std::string& env, const std::string& args, const TempDir& dir) {
  const fs::path out = dir.path.parent_path() / (dir.path.filename().string() + ".out");
  const fs::path err = dir.path.parent_path() / (dir.path.filename().string() + ".err");
  const std::string cmd = "env " + env + " " + SINEW_BIN + " " + args + " >" + out.string() + " 2>" + err.string();
  const int w = std::system(cmd.c_str());
  Outcome r;
  r.status = WIFEXITED(w) ? WEXITSTATUS(w) : -1;
  r.out = slurp(out);
  r.err = slurp(err);
  fs::remove(out);
  fs::remove(err);
  return r;
}

// A folder name of this process's own: test runs of several build trees may share /tmp.
std::string unique(const std::string& name) { return name + "_" + std::to_string(::getpid()); }

bool has(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

std::vector<std::string> names_in(const fs::path& dir) {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

// ---------------------------------------------------------------------------------------------
// Videos: the encoder's status, its messages and the file itself decide.

std::string fake_path() { return std::string("PATH=") + SINEW_FAKE_FFMPEG_DIR + ":" + std::getenv("PATH"); }

bool have_ffmpeg() { return std::system("command -v ffmpeg >/dev/null 2>&1 && command -v ffprobe >/dev/null 2>&1") == 0; }

// Renders 31 frames of 160x90 through the stand-in ffmpeg in mode, over an old output.
Outcome render_with_fake(const std::string& mode, const TempDir& dir, const std::string& name) {
  std::ofstream(dir.path / name) << "the old video";
  const std::string env = fake_path() + " FAKE_FFMPEG=" + mode + " FAKE_FRAME_BYTES=" + std::to_string(160 * 90 * 3) +
                          " FAKE_REAL_FFMPEG=$(command -v ffmpeg)";
  return run(env, "render " + kWave + " --start 0 --end 1 --fps 30 --size 160x90 -o " + (dir.path / name).string(), dir);
}

// The failed render left the old output as it was, and nothing else.
void expect_old_output_only(const TempDir& dir, const std::string& name) {
  EXPECT_EQ(names_in(dir.path), std::vector<std::string>{name});
  EXPECT_EQ(slurp(dir.path / name), "the old video");
}

// A render to dir/name through the stand-in in mode fails (exit 1), its message holding text,
// and leaves the old file alone.
void expect_refused(const std::string& mode, const TempDir& dir, const std::string& name, const std::string& text) {
  const Outcome r = render_with_fake(mode, dir, name);
  EXPECT_EQ(r.status, 1) << mode;
  EXPECT_TRUE(has(r.err, text)) << r.err;
  expect_old_output_only(dir, name);
}

TEST(Video, AnEncoderErrorWithExitStatusZeroFailsTheRender) {
  // ffmpeg on a full disk: "Error writing trailer ... No space left on device", exit status 0.
  TempDir dir(unique("sinew_video_trailer"));
  const Outcome r = render_with_fake("trailer", dir, "v.mp4");
  EXPECT_EQ(r.status, 1);
  EXPECT_TRUE(has(r.err, "sinew: error: cannot write '" + (dir.path / "v.mp4").string() +
                             "': ffmpeg reported an error though it exited 0: Error writing trailer of"))
      << r.err;
  EXPECT_TRUE(has(r.err, "No space left on device; free some space, or write somewhere else")) << r.err;
  expect_old_output_only(dir, "v.mp4");
}

TEST(Video, ATruncatedFileIsRefusedEvenWhenTheEncoderSaysNothing) {
  TempDir dir(unique("sinew_video_silent"));
  expect_refused("silent", dir, "v.mp4", "': the video ffmpeg wrote is incomplete: its 'mdat' box is cut off");
  TempDir gifs(unique("sinew_video_silent_gif"));
  expect_refused("silent", gifs, "v.gif", "incomplete: it does not end with the GIF trailer");
}

TEST(Video, NoFileAFailedExitOrMissingFramesFailTheRender) {
  TempDir dir(unique("sinew_video_modes"));
  expect_refused("nofile", dir, "v.mp4", "': ffmpeg wrote no file");
  expect_refused("fail", dir, "v.mp4", "': ffmpeg failed (exit status 1): Conversion failed!");
  if (!have_ffmpeg()) GTEST_SKIP() << "no ffmpeg: the frame count is not checked here";
  // A whole, valid video of 2 frames where 31 were sent: only the count tells.
  expect_refused("short", dir, "v.mp4", "': the video ffmpeg wrote holds 2 frames of the 31 sent");
}

TEST(Video, AWholeVideoReplacesTheOldOne) {
  if (!have_ffmpeg()) GTEST_SKIP() << "no ffmpeg";
  TempDir dir(unique("sinew_video_whole"));
  for (const std::string name : {"v.mp4", "v.gif"}) {
    std::ofstream(dir.path / name) << "the old video";
    const Outcome r = run("", "render " + kWave + " --start 0 --end 1 --fps 30 --size 160x90 -o " + (dir.path / name).string(), dir);
    EXPECT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(r.err, "");  // ffmpeg's messages are sinew's to report, and there were none
    const std::string count = "ffprobe -v error -select_streams v:0 -count_packets -show_entries "
                              "stream=nb_read_packets -of csv=p=0 " + (dir.path / name).string();
    FILE* p = ::popen(count.c_str(), "r");
    char buf[64] = {};
    ASSERT_NE(p, nullptr);
    ASSERT_NE(std::fgets(buf, sizeof buf, p), nullptr);
    ::pclose(p);
    EXPECT_EQ(std::atoi(buf), 31) << name;
  }
  EXPECT_EQ(names_in(dir.path), (std::vector<std::string>{"v.gif", "v.mp4"}));
}

// ---------------------------------------------------------------------------------------------
// Signals: sinew started as a child with the signals at their defaults, as a shell starts it.

struct Child {
  pid_t pid = -1;
  int err_fd = -1;  // its stderr, a file under the test's temporary directory
};

Child start(const std::string& args, const TempDir& dir) {
  const std::string err = (dir.path.parent_path() / (dir.path.filename().string() + ".err")).string();
  Child c;
  c.pid = ::fork();
  if (c.pid == 0) {
    ::setpgid(0, 0);  // its own group, so that a group signal reaches it and its encoder alone
    for (int s : {SIGINT, SIGTERM, SIGPIPE}) ::signal(s, SIG_DFL);
    const int fd = ::open(err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    ::dup2(fd, 2);
    const int null = ::open("/dev/null", O_WRONLY);
    ::dup2(null, 1);
    const std::string cmd = std::string("exec ") + SINEW_BIN + " " + args;
    ::execl("/bin/sh", "sh", "-c", cmd.c_str(), static_cast<char*>(nullptr));
    ::_exit(127);
  }
  return c;
}

// Waits until dir holds a hidden temporary (the output being written), or with any_file any file
// at all, or the child ended.
bool wait_for_temporary(const Child& c, const fs::path& dir, bool any_file = false) {
  for (int i = 0; i < 600; ++i) {
    for (const std::string& n : names_in(dir)) {
      if (any_file || (n[0] == '.' && has(n, ".tmp"))) return true;
    }
    if (::waitpid(c.pid, nullptr, WNOHANG) == c.pid) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  return false;
}

int wait_status(const Child& c) {
  int w = 0;
  ::waitpid(c.pid, &w, 0);
  return WIFSIGNALED(w) ? 128 + WTERMSIG(w) : WIFEXITED(w) ? WEXITSTATUS(w) : -1;
}

// Interrupts a long render into dir once its temporary exists; expects dir empty after.
void interrupt_render(const std::string& output, int sig, bool whole_group, const TempDir& dir) {
  const Child c = start("render " + kWave + " --start 0 --end 200 --fps 30 --size 320x180 -o " +
                            (dir.path / output).string(), dir);
  const bool begun = wait_for_temporary(c, dir.path);
  ::kill(whole_group || !begun ? -c.pid : c.pid, begun ? sig : SIGKILL);
  const int status = wait_status(c);
  ASSERT_TRUE(begun) << "the render ended before its output was begun";
  EXPECT_EQ(status, 128 + sig);  // died of the signal, as a shell reports it
  // Nothing is left, and nothing turns up later (the encoder was stopped before the removal).
  EXPECT_EQ(names_in(dir.path), std::vector<std::string>{});
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  ::kill(-c.pid, SIGKILL);  // an encoder that outlived sinew (a failure above) goes too
  EXPECT_EQ(names_in(dir.path), std::vector<std::string>{});
  for (const std::string& n : names_in(dir.path)) fs::remove(dir.path / n);
}

TEST(Signals, InterruptingAVideoRenderLeavesNothing) {
  if (!have_ffmpeg()) GTEST_SKIP() << "no ffmpeg";
  TempDir dir(unique("sinew_signal_mp4"));
  interrupt_render("x.mp4", SIGINT, false, dir);
  interrupt_render("x.mp4", SIGTERM, false, dir);
  // Ctrl-C at a terminal signals the encoder too, which then tries to finish the file itself.
  interrupt_render("x.gif", SIGINT, true, dir);
  interrupt_render("x.mp4", SIGHUP, true, dir);
}

TEST(Signals, InterruptingAFrameSequenceLeavesWholeFramesOnly) {
  TempDir dir(unique("sinew_signal_frames"));
  const Child c = start("render " + kWave + " --start 0 --end 200 --fps 30 --size 320x180 -o " +
                            (dir.path / "f%05d.png").string(), dir);
  ASSERT_TRUE(wait_for_temporary(c, dir.path, true));
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  ::kill(c.pid, SIGTERM);
  EXPECT_EQ(wait_status(c), 128 + SIGTERM);
  // The frames finished before the signal stay, each a whole PNG (its last chunk IEND); no temporary.
  for (const std::string& n : names_in(dir.path)) {
    EXPECT_NE(n[0], '.') << n;
    const std::string png = slurp(dir.path / n);
    ASSERT_GE(png.size(), 12u) << n;
    EXPECT_EQ(png.substr(png.size() - 8, 4), "IEND") << n;
  }
}

TEST(Signals, InterruptingASimulationPrintsNothingAndDiesOfTheSignal) {
  TempDir dir(unique("sinew_signal_simulate"));
  const std::string out = (dir.path / "state.json").string();
  const Child c = start("simulate " + kModels + "/scenes/stairs.xml --solver xpbd --time 3600 --max-work 1e12 > " + out, dir);
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  ::kill(c.pid, SIGINT);
  EXPECT_EQ(wait_status(c), 128 + SIGINT);
  EXPECT_EQ(slurp(out), "");
}

// ---------------------------------------------------------------------------------------------
// The progress bar: on a terminal only.

TEST(Progress, NoBarReachesAFileOrAPipe) {
  TempDir dir(unique("sinew_progress_none"));
  const Outcome sim = run("", "simulate " + kModels + "/scenes/stairs.xml --solver xpbd --time 20 --hash", dir);
  EXPECT_EQ(sim.status, 0);
  EXPECT_EQ(sim.err, "");
  const Outcome exp = run("", "export " + kModels + "/scenes/cliff.xml --end 2 -o " + (dir.path / "c.bvh").string(), dir);
  EXPECT_EQ(exp.status, 0);
  EXPECT_EQ(exp.err, "");
  const Outcome frames = run("", "render " + kWave + " --start 0 --end 0.5 --size 64x36 -o " + (dir.path / "f%02d.png").string(), dir);
  EXPECT_EQ(frames.status, 0);
  EXPECT_EQ(frames.err, "");
}

// Runs sinew under a pseudo-terminal (util-linux script): what the terminal shows.
std::string on_terminal(const std::string& args) {
  const std::string cmd = std::string("script -qec '") + SINEW_BIN + " " + args + "' /dev/null";
  FILE* p = ::popen(cmd.c_str(), "r");
  std::string text;
  char buf[4096];
  std::size_t n;
  while (p != nullptr && (n = std::fread(buf, 1, sizeof buf, p)) > 0) text.append(buf, n);
  if (p != nullptr) ::pclose(p);
  return text;
}

TEST(Progress, OnATerminalABarIsDrawnThenErased) {
  if (std::system("command -v script >/dev/null 2>&1") != 0) GTEST_SKIP() << "no script(1) for a terminal";
  const std::string scene = kModels + "/scenes/stairs.xml --solver xpbd --time 20 --hash";
  const std::string shown = on_terminal("simulate " + scene);
  const std::size_t bar = shown.find("\r\033[K[");
  ASSERT_NE(bar, std::string::npos) << shown;
  EXPECT_TRUE(has(shown, "% step ")) << shown;
  EXPECT_TRUE(has(shown, "/4800")) << shown;  // 20 s at 240 steps a second
  // Erased before the result: the hash follows the last erase, on a clean line.
  const std::size_t last_erase = shown.rfind("\r\033[K");
  const std::string after = shown.substr(last_erase + 4);
  EXPECT_EQ(after.find('['), std::string::npos) << after;
  EXPECT_EQ(after.size(), 16u + 2u) << after;  // the hash and the terminal's \r\n
  // --quiet: the hash alone.
  EXPECT_EQ(on_terminal("simulate " + scene + " --quiet").size(), 18u);
}

}  // namespace
