#include "app/commands.h"

#include "core/failure_report.h"

#include <iostream>

namespace limner::app {

int report_failure(const std::exception& error) {
  const FailureReport report = describe_failure(error);
  std::cerr << report.text << "\n";
  return report.exit_status;
}

}  // namespace limner::app
