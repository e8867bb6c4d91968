// Running another program (ffmpeg, sbatch) without a shell: its arguments are
// passed as they are, so paths with spaces or quotes need no escaping.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace limner {

// The program `name` as found on PATH (an executable regular file), or an
// empty path when PATH has none. A name with a '/' is taken as a path.
std::filesystem::path find_program(std::string_view name);

struct ProgramResult {
  int exit_code = -1;  // the program's exit status; 128 + N when killed by signal N; -1 when it could not start
  std::string output;  // what it wrote to stdout and stderr, together
};

// Runs `program` with `arguments` (argv[1…]), standard input closed, and waits for it.
ProgramResult run_program(const std::filesystem::path& program, const std::vector<std::string>& arguments);

}  // namespace limner
