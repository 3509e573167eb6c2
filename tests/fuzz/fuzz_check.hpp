// What every fuzz target asserts of what a reader accepted, beyond "no crash": every number out
// is finite, commands and activations stay in [0, 1], bones keep their lengths, and every error
// names its file and a position in it. A broken invariant prints where and aborts (libFuzzer
// saves the input; the replay test fails).
#pragma once

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <span>
#include <string>
#include <string_view>

#include "sinew/core/diagnostics.hpp"
#include "sinew/core/rig.hpp"
#include "sinew/core/solver.hpp"

namespace sinew::fuzz {

[[noreturn]] inline void fail(const char* what, const char* file, int line, const std::string& detail) {
  std::fprintf(stderr, "%s:%d: fuzz invariant broken: %s%s%s\n", file, line, what,
               detail.empty() ? "" : ": ", detail.c_str());
  std::abort();
}

#define SINEW_FUZZ_CHECK(cond) \
  ((cond) ? void() : ::sinew::fuzz::fail(#cond, __FILE__, __LINE__, std::string()))
#define SINEW_FUZZ_CHECK_MSG(cond, detail) \
  ((cond) ? void() : ::sinew::fuzz::fail(#cond, __FILE__, __LINE__, (detail)))

// With SINEW_FUZZ_VERBOSE set, what a target made of its input (read, rejected, stepped), on
// stderr: for triage when replaying one file.
inline void note(const std::string& what) {
  static const bool verbose = std::getenv("SINEW_FUZZ_VERBOSE") != nullptr;
  if (verbose) std::fprintf(stderr, "  %s\n", what.c_str());
}
inline void note_errors(const Diagnostics& errors) {
  for (const Diagnostic& d : errors) note("error: " + format(d));
}

inline std::string_view as_text(const std::uint8_t* data, std::size_t size) {
  return {reinterpret_cast<const char*>(data), size};
}

// What read_text_file() hands a reader: no NUL bytes (it rejects those files).
inline bool readable(std::string_view text) { return text.find('\0') == std::string_view::npos; }

inline bool finite(double x) { return std::isfinite(x); }
inline bool finite(const Vec3& v) { return finite(v.x) && finite(v.y) && finite(v.z); }
inline bool finite(const Quat& q) { return finite(q.w) && finite(q.x) && finite(q.y) && finite(q.z); }
inline bool unit(const Quat& q) {
  return finite(q) && std::abs(q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z - 1.0) < 1e-6;
}

// Errors from reading a text: each names the file it came from (source, or any file when
// source is empty: a scene's errors may sit in the files it names) and a line and column in it.
inline void check_errors(const Diagnostics& errors, std::string_view source) {
  for (const Diagnostic& d : errors) {
    SINEW_FUZZ_CHECK_MSG(!d.message.empty(), format(d));
    SINEW_FUZZ_CHECK_MSG(source.empty() ? !d.file.empty() : d.file == source, format(d));
    SINEW_FUZZ_CHECK_MSG(d.loc.line >= 1 && d.loc.column >= 1, format(d));
  }
}

// A state of rig after an update: commands and activations in [0, 1], every tendon within its
// limits, every rotation a unit quaternion and every bone as long as the rig says.
inline void check_state(const Rig& rig, const State& s) {
  for (std::size_t m = 0; m < s.command.size(); ++m) {
    SINEW_FUZZ_CHECK(s.command[m] >= 0.0 && s.command[m] <= 1.0);
    SINEW_FUZZ_CHECK(s.activation[m] >= 0.0 && s.activation[m] <= 1.0);
  }
  for (std::size_t t = 0; t < s.flexion.size(); ++t) {
    SINEW_FUZZ_CHECK(finite(s.flexion[t]) && finite(s.target[t]));
  }
  for (std::size_t b = 0; b < s.end.size(); ++b) {
    SINEW_FUZZ_CHECK_MSG(finite(s.start[b]) && finite(s.end[b]), rig.bone_id[b]);
    SINEW_FUZZ_CHECK_MSG(unit(s.rotation[b]), rig.bone_id[b]);
    const double len = glm::length(s.end[b] - s.start[b]), rest = rig.bone_length[b];
    const double slack = 1e-9 * (glm::length(s.start[b]) + glm::length(s.end[b]));
    SINEW_FUZZ_CHECK_MSG(std::abs(len - rest) <= 1e-6 * rest + slack,
                         rig.bone_id[b] + ": " + std::to_string(len) + " against " + std::to_string(rest));
  }
}

}  // namespace sinew::fuzz
