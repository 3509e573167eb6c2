// Files as sinew reads and writes them: a text file is read whole, and an output replaces its
// file whole or not at all (written beside it under a temporary name, then renamed over it).
#pragma once

#include <cstdio>
#include <string>
#include <string_view>

#include "sinew/core/diagnostics.hpp"

namespace sinew {

// The whole content of a text file; a missing, unreadable, empty, binary or huge (> 64 MiB) file
// is an error naming it.
Result<std::string> read_text_file(const std::string& path);

// Writes bytes to path atomically (through a PendingFile): a failure leaves any old file as it was
// and no temporary behind, and its error names path, the cause and what to do.
Status write_file(const std::string& path, std::string_view bytes);

// Whether a file can be written at path before any work is done: its folder exists and takes new
// files (a temporary one is made and removed), and path is not a folder or a device.
Status check_writable(const std::string& path);

// An output written in steps (an image row by row, a video by an encoder): its bytes go to a
// temporary file beside path, hidden and with path's extension, which commit() renames over path.
// Destroyed before a successful commit, it removes the temporary. Until then its temporary is
// listed for remove_pending_temporaries() (the first 16 pending at once, paths < 4096 bytes).
class PendingFile {
 public:
  explicit PendingFile(std::string path);
  ~PendingFile();
  PendingFile(const PendingFile&) = delete;
  PendingFile& operator=(const PendingFile&) = delete;

  const std::string& path() const { return path_; }
  // Where the bytes go until commit(), for a writer of its own (an encoder process).
  const std::string& temp_path() const { return temp_; }
  // The temporary opened for binary writing, owned by this; an error when it cannot be made.
  Result<std::FILE*> open();
  // Flushes and closes what open() opened, checks that every write went through, and
  // renames the temporary over path. On any failure the temporary is removed.
  Status commit();
  // Gives up: removes the temporary, and returns the error for path with this cause and, when
  // err (the errno behind it) is not 0, what to do about it.
  Status fail(const std::string& cause, int err = 0);

 private:
  std::string path_, temp_;
  std::FILE* file_ = nullptr;
  bool done_ = false;
  int slot_ = -1;  // its entry in the list of pending temporaries, or -1
};

// Removes the temporary of every PendingFile not yet committed or given up. Async-signal-safe
// (unlink over a fixed table), for a handler of SIGINT or SIGTERM: a killed writer leaves none.
void remove_pending_temporaries() noexcept;

}  // namespace sinew
