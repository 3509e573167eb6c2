#include "sinew/io/file.hpp"

#include <atomic>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>

#include <fcntl.h>
#include <unistd.h>

#include "line_index.hpp"

namespace sinew {
namespace {

namespace fs = std::filesystem;

constexpr std::size_t kMaxFileBytes = std::size_t{64} << 20;  // larger inputs are refused

// The folder a file at path goes in.
fs::path folder_of(const std::string& path) {
  const fs::path dir = fs::path(path).parent_path();
  return dir.empty() ? fs::path(".") : dir;
}

// What to do about a failed write, by its cause.
std::string fix_for(int err, const std::string& path) {
  const std::string dir = folder_of(path).string();
  switch (err) {
    case ENOENT:
    case ENOTDIR: {
      std::error_code ec;
      if (!fs::is_directory(dir, ec)) return "the folder '" + dir + "' does not exist: create it, or write somewhere else";
      return "the folder '" + dir + "' does not take new files: write somewhere else";  // e.g. /proc
    }
    case EACCES:
    case EPERM:
    case EROFS:
      return "the folder '" + dir + "' does not take new files: write somewhere else";
    case ENOSPC:
#ifdef EDQUOT
    case EDQUOT:
#endif
      return "free some space, or write somewhere else";
    case EISDIR:
      return "'" + path + "' is a folder: give a file name in it";
    default:
      return "check that the folder '" + dir + "' takes new files, or write somewhere else";
  }
}

// err 0: the cause says it all.
Diagnostic write_error(const std::string& path, const std::string& cause, int err) {
  return Diagnostic{"", {}, "cannot write '" + path + "': " + cause + (err != 0 ? "; " + fix_for(err, path) : "")};
}

// A hidden name beside path that keeps its extension (encoders choose their format by it),
// unique within the process.
std::string temp_name(const std::string& path) {
  static std::atomic<unsigned> counter{0};
  const fs::path p(path);
  const std::string tag = ".tmp" + std::to_string(::getpid()) + "-" + std::to_string(counter++);
  return (p.parent_path() / ("." + p.stem().string() + tag + p.extension().string())).string();
}

// The temporaries of live PendingFiles, for remove_pending_temporaries(): a fixed table that a
// signal handler can walk (no allocation, no locks; a slot's state is a lock-free atomic).
constexpr int kSlots = 16;
constexpr std::size_t kSlotPath = 4096;
struct Slot {
  std::atomic<int> state{0};  // 0 free, 1 being filled or emptied, 2 holds a path
  char path[kSlotPath];
};
Slot g_slots[kSlots];

// Lists an absolute form of path; -1 when the table is full or the path too long.
int list_temporary(const std::string& path) {
  std::error_code ec;
  const std::string abs = fs::absolute(path, ec).string();
  if (ec || abs.size() >= kSlotPath) return -1;
  for (int i = 0; i < kSlots; ++i) {
    int expected = 0;
    if (!g_slots[i].state.compare_exchange_strong(expected, 1, std::memory_order_acquire)) continue;
    std::memcpy(g_slots[i].path, abs.c_str(), abs.size() + 1);
    g_slots[i].state.store(2, std::memory_order_release);
    return i;
  }
  return -1;
}

void unlist_temporary(int& slot) {
  if (slot < 0) return;
  g_slots[slot].state.store(0, std::memory_order_release);
  slot = -1;
}

}  // namespace

void remove_pending_temporaries() noexcept {
  for (Slot& s : g_slots) {
    if (s.state.load(std::memory_order_acquire) == 2) ::unlink(s.path);
  }
}

Result<std::string> read_text_file(const std::string& path) {
  std::error_code ec;
  if (fs::is_directory(path, ec)) {
    return Diagnostic{"", {}, "'" + path + "' is a directory, not a file"};
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) return Diagnostic{"", {}, "cannot open '" + path + "': " + std::strerror(errno)};
  // Read in chunks up to the cap: devices and pipes have no size to ask for.
  std::string text;
  char chunk[1 << 16];
  while (in.read(chunk, sizeof chunk) || in.gcount() > 0) {
    text.append(chunk, static_cast<std::size_t>(in.gcount()));
    if (text.size() > kMaxFileBytes) {
      return Diagnostic{path, {1, 1}, "the file is larger than 64 MiB; sinew reads smaller files"};
    }
  }
  if (in.bad()) return Diagnostic{"", {}, "cannot read '" + path + "': " + std::strerror(errno)};
  if (text.empty()) return Diagnostic{path, {1, 1}, "the file is empty; expected a sinew text file (an XML document or a viewer script)"};
  if (const std::size_t nul = text.find('\0'); nul != std::string::npos) {
    return Diagnostic{path, detail::LineIndex(text).at(nul),
                      "the file contains NUL bytes; it is not a UTF-8 text file (binary, or UTF-16?)"};
  }
  return text;
}

PendingFile::PendingFile(std::string path)
    : path_(std::move(path)), temp_(temp_name(path_)), slot_(list_temporary(temp_)) {}

PendingFile::~PendingFile() {
  if (file_ != nullptr) std::fclose(file_);
  if (!done_) {
    std::error_code ec;
    fs::remove(temp_, ec);
  }
  unlist_temporary(slot_);
}

Result<std::FILE*> PendingFile::open() {
  SINEW_ASSERT(file_ == nullptr && !done_);
  file_ = std::fopen(temp_.c_str(), "wb");
  if (file_ == nullptr) {
    const int err = errno;
    return write_error(path_, std::strerror(err), err);
  }
  return file_;
}

Status PendingFile::fail(const std::string& cause, int err) {
  if (file_ != nullptr) std::fclose(file_);
  file_ = nullptr;
  std::error_code ec;
  fs::remove(temp_, ec);
  done_ = true;
  unlist_temporary(slot_);
  return write_error(path_, cause, err);
}

Status PendingFile::commit() {
  SINEW_ASSERT(!done_);
  if (file_ != nullptr) {
    // A write error sticks to the stream; flushing and closing surface the late ones (a full
    // disk). No fsync: the rename makes the output appear whole or not at all to every reader,
    // and a frame sequence would pay a disk sync a frame; surviving a power cut is the
    // filesystem's business.
    std::FILE* f = file_;
    file_ = nullptr;
    errno = 0;
    bool ok = !std::ferror(f) && std::fflush(f) == 0;
    int err = ok ? 0 : (errno != 0 ? errno : EIO);
    errno = 0;
    if (std::fclose(f) != 0 && ok) {
      ok = false;
      err = errno != 0 ? errno : EIO;
    }
    if (!ok) return fail(std::strerror(err), err);
  }
  std::error_code ec;
  fs::rename(temp_, path_, ec);
  if (ec) return fail(ec.message(), ec.value());
  done_ = true;
  // Unlisted after the rename: a signal between the two removes a name that is already gone.
  unlist_temporary(slot_);
  return {};
}

Status write_file(const std::string& path, std::string_view bytes) {
  PendingFile out(path);
  Result<std::FILE*> f = out.open();
  if (!f) return f.errors();
  errno = 0;
  if (std::fwrite(bytes.data(), 1, bytes.size(), f.value()) != bytes.size()) {
    const int err = errno != 0 ? errno : EIO;
    return out.fail(std::strerror(err), err);
  }
  return out.commit();
}

Status check_writable(const std::string& path) {
  std::error_code ec;
  const fs::file_status st = fs::status(path, ec);
  if (fs::is_directory(st)) return Diagnostic{"", {}, "'" + path + "' is a folder; name a file in it"};
  if (fs::exists(st) && !fs::is_regular_file(st)) {
    return Diagnostic{"", {}, "'" + path + "' is not a regular file; sinew replaces outputs whole, so give a file name"};
  }
  const fs::path dir = folder_of(path);
  if (!fs::is_directory(dir, ec)) {
    return Diagnostic{"", {}, "'" + path + "': the folder '" + dir.string() + "' does not exist"};
  }
  // Make the very temporary a write would make, and remove it again.
  const std::string probe = temp_name(path);
  const int fd = ::open(probe.c_str(), O_WRONLY | O_CREAT | O_EXCL, 0600);
  if (fd < 0) {
    const int err = errno;
    return Diagnostic{"", {}, "'" + path + "': cannot write in '" + dir.string() + "': " + std::strerror(err) + "; " +
                                  fix_for(err, path)};
  }
  ::close(fd);
  ::unlink(probe.c_str());
  return {};
}

}  // namespace sinew
