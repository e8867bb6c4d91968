#include "support/test_paths.h"

namespace limner::testing {

const std::filesystem::path& source_dir() {
  static const std::filesystem::path path = LIMNER_SOURCE_DIR;
  return path;
}

const std::string& limner_binary() {
  static const std::string path = LIMNER_BINARY;
  return path;
}

}  // namespace limner::testing
