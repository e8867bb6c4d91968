// What the user is told when a command fails, and its exit status: bad input
// (a located limner::Error) exits 2; a failure while rendering exits 1; an
// internal check, or a library's exception that limner did not turn into a
// located error, is a bug in limner and is said to be one (exit 1), so no
// bare "type_error.302" reaches a user unexplained.
#pragma once

#include <exception>
#include <string>

namespace limner {

struct FailureReport {
  std::string text;  // one or more lines, without the final newline
  int exit_status = 1;
};

FailureReport describe_failure(const std::exception& error);

}  // namespace limner
