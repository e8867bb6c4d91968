// Internal checks and what a failure tells the user: a failed check names its
// source line and says it is a bug (exit 1); bad input keeps its location and
// exit 2; a library's exception that slipped through is never shown bare.
#include "core/check.h"
#include "core/error.h"
#include "core/failure_report.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <new>
#include <string>

namespace limner {
namespace {

int messages_built = 0;
std::string counted_message() {
  ++messages_built;
  return "the film and its probes differ";
}

TEST(Check, PassingChecksDoNotBuildTheirMessage) {
  messages_built = 0;
  LIMNER_CHECK(1 + 1 == 2, counted_message());
  EXPECT_EQ(messages_built, 0);
}

TEST(Check, AFailedCheckNamesItsLineAndCondition) {
  const int line = __LINE__ + 2;
  try {
    LIMNER_CHECK(2 + 2 == 5, counted_message());
    FAIL() << "the check did not throw";
  } catch (const InvariantViolation& violation) {
    EXPECT_EQ(violation.line(), line);
    EXPECT_EQ(violation.file(), "check_test.cpp");  // outside src/: the file name alone
    EXPECT_EQ(std::string(violation.what()),
              "check_test.cpp:" + std::to_string(line) + ": check failed: 2 + 2 == 5: the film and its probes differ");
  }
}

TEST(Check, AFailedCheckIsNotBadInput) {
  try {
    LIMNER_CHECK(false, "");
    FAIL() << "the check did not throw";
  } catch (const Error&) {
    FAIL() << "a failed check must not read as the user's error";
  } catch (const InvariantViolation& violation) {
    const FailureReport report = describe_failure(violation);
    EXPECT_EQ(report.exit_status, 1);
    EXPECT_NE(report.text.find("limner: internal error: "), std::string::npos) << report.text;
    EXPECT_NE(report.text.find("a bug in limner"), std::string::npos) << report.text;
  }
}

TEST(FailureReport, BadInputKeepsItsLocationAndExitsTwo) {
  const Error error(ErrorKind::BadInput, SourceLocation{"scene.json", 3, 14, "render.width"}, "must be at least 1");
  const FailureReport report = describe_failure(error);
  EXPECT_EQ(report.exit_status, 2);
  EXPECT_EQ(report.text, "scene.json:3:14: error: must be at least 1 (at render.width)");
}

TEST(FailureReport, ARenderFailureExitsOne) {
  const Error error(ErrorKind::RenderFailure, SourceLocation{"out.png", 0, 0, {}}, "the disk is full");
  EXPECT_EQ(describe_failure(error).exit_status, 1);
  EXPECT_EQ(describe_failure(error).text, "out.png: error: the disk is full");
}

TEST(FailureReport, ALibrarysExceptionIsExplainedAsABug) {
  try {
    const nlohmann::json number = 3;
    (void)number.get<std::string>();
    FAIL() << "nlohmann did not throw";
  } catch (const std::exception& error) {
    const FailureReport report = describe_failure(error);
    EXPECT_EQ(report.exit_status, 1);
    EXPECT_EQ(report.text.rfind("limner: internal error: a JSON value was used without being checked (", 0), 0u)
        << report.text;
    EXPECT_NE(report.text.find("a bug in limner"), std::string::npos);
  }
  const FailureReport memory = describe_failure(std::bad_alloc());
  EXPECT_EQ(memory.exit_status, 1);
  EXPECT_NE(memory.text.find("out of memory"), std::string::npos);
}

}  // namespace
}  // namespace limner
