#include "core/failure_report.h"

#include "core/check.h"
#include "core/error.h"

#include <nlohmann/json.hpp>

#include <filesystem>
#include <new>

namespace limner {

namespace {

const char* const kBugNote =
    "this is a bug in limner, not in your input: please report it with the command line and the scene";

}  // namespace

FailureReport describe_failure(const std::exception& error) {
  if (const auto* located = dynamic_cast<const Error*>(&error))
    return {located->formatted(), located->kind() == ErrorKind::BadInput ? 2 : 1};
  if (dynamic_cast<const InvariantViolation*>(&error))
    return {std::string("limner: internal error: ") + error.what() + "\n" + kBugNote, 1};
  if (dynamic_cast<const nlohmann::json::exception*>(&error))
    return {std::string("limner: internal error: a JSON value was used without being checked (") + error.what() +
                ")\n" + kBugNote,
            1};
  if (dynamic_cast<const std::bad_alloc*>(&error))
    return {"limner: error: out of memory (a smaller image, fewer samples or a lower subdivision level needs less)", 1};
  if (dynamic_cast<const std::filesystem::filesystem_error*>(&error))
    return {std::string("limner: error: ") + error.what(), 1};
  return {std::string("limner: internal error: ") + error.what() + "\n" + kBugNote, 1};
}

}  // namespace limner
