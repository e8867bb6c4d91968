#include "app/commands.h"

#include "core/error.h"

#include <iostream>

namespace limner::app {

int report_failure(const std::exception& error) {
  if (const auto* located = dynamic_cast<const limner::Error*>(&error)) {
    std::cerr << located->formatted() << "\n";
    return located->kind() == ErrorKind::BadInput ? 2 : 1;
  }
  std::cerr << "limner: error: " << error.what() << "\n";
  return 1;
}

}  // namespace limner::app
