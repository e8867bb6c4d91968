// A Slurm job array that renders a frame list in chunks: one array task per
// chunk, indices 0-based (task i renders chunk i, frames [i·N, i·N + N) of the
// list), so frame numbers such as 1001–1100 never meet Slurm's MaxArraySize
// (1001 by default). Each task runs limner render with --skip-existing, so a
// requeued or resubmitted task redoes only the frames that are missing.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace limner {

struct SlurmArrayJob {
  std::string name;                        // #SBATCH --job-name
  int64_t tasks = 1;                       // #SBATCH --array=0-(tasks−1)
  std::string partition;                   // empty: the cluster's default partition
  std::filesystem::path log_pattern;       // #SBATCH --output (%A: job id, %a: array index)
  std::filesystem::path working_directory; // #SBATCH --chdir
  std::vector<std::string> directives;     // further sbatch options, each as "--time=1:00:00"
  // The render command (program and arguments) without its --index, which
  // the script adds as "$SLURM_ARRAY_TASK_ID".
  std::vector<std::string> command;
};

// `text` as one word for a POSIX shell: unchanged when it holds only safe
// characters, else in single quotes with each ' written '\''.
std::string shell_quote(const std::string& text);

// The sbatch script of `job` (bash, #SBATCH directives, then the command).
std::string slurm_array_script(const SlurmArrayJob& job);

}  // namespace limner
