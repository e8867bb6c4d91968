// Internal invariants (pbrt-v4's CHECK): a failed check is a bug in limner,
// never the user's input, so it is not a located limner::Error. The app
// reports it as an internal error, naming the source line, and exits 1.
#pragma once

#include <stdexcept>
#include <string>

namespace limner {

class InvariantViolation : public std::logic_error {
 public:
  InvariantViolation(const char* file, int line, const char* condition, const std::string& message);

  const std::string& file() const { return file_; }
  int line() const { return line_; }

 private:
  std::string file_;
  int line_;
};

[[noreturn]] void fail_check(const char* file, int line, const char* condition, const std::string& message);

}  // namespace limner

// LIMNER_CHECK(condition, message): message is evaluated only when the check fails.
#define LIMNER_CHECK(condition, message)                                            \
  do {                                                                             \
    if (!(condition)) ::limner::fail_check(__FILE__, __LINE__, #condition, (message)); \
  } while (false)

// Checks paid for only in debug builds (hot loops).
#ifdef NDEBUG
#define LIMNER_DCHECK(condition, message) \
  do {                                   \
  } while (false)
#else
#define LIMNER_DCHECK(condition, message) LIMNER_CHECK(condition, message)
#endif
