// `sinew render -o OUT.mp4|OUT.gif`: frames piped to ffmpeg as raw RGB and encoded into the
// temporary file of a PendingFile, which is renamed onto the output only when the video is
// verified whole (docs/format.md, "The command line"): ffmpeg exited 0 and printed no error, and
// the file is complete (its container's structure, and ffprobe's count of its frames).
#pragma once

#include <cstdint>
#include <string>
#include <thread>
#include <vector>

#include <sys/types.h>

#include "sinew/io/file.hpp"

namespace sinew::cli {

class Encoder {
 public:
  enum class Kind { mp4, gif };
  // Starts ffmpeg; throws std::runtime_error when it cannot be started.
  Encoder(const std::string& out, Kind kind, int width, int height, double fps);
  // Without finish(): stops ffmpeg and removes the temporary.
  ~Encoder();
  Encoder(const Encoder&) = delete;
  Encoder& operator=(const Encoder&) = delete;

  // One frame, width x height RGB rows top first; throws std::runtime_error (with what ffmpeg
  // said) when ffmpeg stopped taking frames.
  void add(const std::vector<std::uint8_t>& rgb);
  // Ends the stream, waits for ffmpeg, verifies the file and renames it onto the output; throws
  // std::runtime_error naming the output and the reason when it is not whole.
  void finish();

 private:
  // Closes ffmpeg's input and waits for it; its exit status as waitpid gives it.
  int stop();
  [[noreturn]] void fail(const std::string& cause, int err = 0);

  PendingFile out_;
  Kind kind_;
  std::size_t frame_bytes_ = 0;
  long long frames_ = 0;   // frames sent
  pid_t pid_ = -1;         // ffmpeg, until reaped
  int input_ = -1;         // the write end of ffmpeg's stdin
  std::thread reader_;     // collects ffmpeg's stderr (and stdout) into messages_
  std::string messages_;
};

}  // namespace sinew::cli
