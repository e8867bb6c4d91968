#include "fuzz_support.h"

#include "core/error.h"

#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <system_error>

namespace limner::fuzz {

namespace fs = std::filesystem;

void finding(const std::string& what) {
  std::fprintf(stderr, "limner fuzz finding: %s\n", what.c_str());
  std::fflush(stderr);
  std::abort();
}

void expect_only_input_errors(const std::function<void()>& body) {
  try {
    body();
  } catch (const Error& error) {
    if (error.kind() != ErrorKind::BadInput) finding("a non-input error escaped: " + error.formatted());
    if (error.where().file.empty()) finding("an input error without a location: " + error.formatted());
  } catch (const std::exception& error) {
    finding(std::string("an exception other than limner::Error escaped: ") + error.what());
  } catch (...) {
    finding("a non-std::exception escaped");
  }
}

namespace {

struct ScratchFolder {
  fs::path path;
  ScratchFolder() {
    path = fs::temp_directory_path() / ("limner-fuzz-" + std::to_string(::getpid()));
    fs::create_directories(path);
  }
  ~ScratchFolder() {
    std::error_code ignored;
    fs::remove_all(path, ignored);
  }
};

}  // namespace

const fs::path& scratch_folder() {
  static const ScratchFolder folder;
  return folder.path;
}

fs::path write_scratch_file(const std::string& name, std::string_view bytes) {
  const fs::path file = scratch_folder() / name;
  std::ofstream out(file, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), std::streamsize(bytes.size()));
  if (!out.flush()) finding("cannot write the scratch file " + file.string());
  return file;
}

}  // namespace limner::fuzz
