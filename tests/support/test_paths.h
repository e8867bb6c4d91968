// Where the tests find the limner binary and the repository's files. Defined in
// test_paths.cpp, the one file compiled with the build's paths, so the other
// test files compile the same in any checkout (and share a compiler cache).
#pragma once

#include <filesystem>
#include <string>

namespace limner::testing {

// The source tree (examples/, tests/data/ …).
const std::filesystem::path& source_dir();
// The limner binary the build made.
const std::string& limner_binary();

}  // namespace limner::testing
