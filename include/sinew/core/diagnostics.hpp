// The two error channels: bad data comes back as Diagnostics in a Result; a broken invariant is a
// bug and goes to an assert handler that the application may replace.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace sinew {

// A place in a source file; line and column start at 1, 0 means unknown.
struct SourceLoc {
  int line = 0;
  int column = 0;
};

// One problem with the input: where it is and what to do about it.
struct Diagnostic {
  std::string file;     // source name as given by the caller ("" when not from a file)
  SourceLoc loc;        // position in that file
  std::string message;  // says what is wrong and how to fix it
};

using Diagnostics = std::vector<Diagnostic>;

// "FILE:LINE:COL: error: MESSAGE", dropping the parts that are unknown.
std::string format(const Diagnostic& d);

// A value or the diagnostics explaining why there is none.
template <class T>
class [[nodiscard]] Result {
 public:
  Result(T value) : value_(std::move(value)) {}  // NOLINT: implicit by design
  Result(Diagnostics errors) : errors_(std::move(errors)) {}  // NOLINT
  Result(Diagnostic error) : errors_{std::move(error)} {}     // NOLINT

  bool ok() const { return value_.has_value(); }
  explicit operator bool() const { return ok(); }
  // The value; asking for it after an error is a bug.
  T& value() & { return checked(); }
  const T& value() const& { return const_cast<Result*>(this)->checked(); }
  T&& value() && { return std::move(checked()); }
  T* operator->() { return &checked(); }
  const T* operator->() const { return &const_cast<Result*>(this)->checked(); }
  const Diagnostics& errors() const { return errors_; }

 private:
  T& checked();
  std::optional<T> value_;
  Diagnostics errors_;
};

// Success, or the diagnostics of a failed call.
class [[nodiscard]] Status {
 public:
  Status() = default;
  Status(Diagnostic error) : errors_{std::move(error)} {}  // NOLINT
  Status(Diagnostics errors) : errors_(std::move(errors)) {}  // NOLINT: empty means success
  bool ok() const { return errors_.empty(); }
  explicit operator bool() const { return ok(); }
  const Diagnostics& errors() const { return errors_; }

 private:
  Diagnostics errors_;
};

// The candidates nearest to name by edit distance, for "did you mean" hints: up to max_count of
// those tied for the smallest distance, and none unless that distance is plausible. When budget
// is given it bounds the work (in edit-distance cells) and is used up; past it nothing is found.
std::vector<std::string> nearest_names(const std::string& name,
                                       const std::vector<std::string>& candidates,
                                       std::size_t max_count = 3, std::size_t* budget = nullptr);

// " (did you mean 'a' or 'b'?)" or "" when nothing is close.
std::string did_you_mean(const std::string& name, const std::vector<std::string>& candidates);

// did_you_mean with a bounded total cost, for checks that may meet many unknown names in a big
// file: once its budget is spent, hints are left out and the errors stay.
class Suggester {
 public:
  std::string did_you_mean(const std::string& name, const std::vector<std::string>& candidates);

 private:
  std::size_t budget_ = 50'000'000;  // edit-distance cells: well under a second
};

// A number for a message: enough digits that two different values never print alike.
std::string format_number(double x);

// s with control characters (C0, DEL and C1) shown as \xNN, so that text from a file prints as
// one harmless line.
std::string escape_controls(std::string_view s);

// Called when an invariant of the library breaks (a bug, not bad data). The default handler
// writes the message to stderr and aborts; applications may install their own. The handler must
// not return normally if the caller is to be protected from the broken state.
using AssertHandler = void (*)(const char* condition, const char* file, int line);
void set_assert_handler(AssertHandler handler);
[[noreturn]] void assert_failed(const char* condition, const char* file, int line);

}  // namespace sinew

#define SINEW_ASSERT(cond) \
  ((cond) ? static_cast<void>(0) : ::sinew::assert_failed(#cond, __FILE__, __LINE__))

template <class T>
T& sinew::Result<T>::checked() {
  SINEW_ASSERT(value_.has_value());
  return *value_;
}
