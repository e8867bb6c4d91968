#include "io/slurm_array_job.h"

#include <algorithm>
#include <cctype>

namespace limner {

std::string shell_quote(const std::string& text) {
  const bool safe = !text.empty() && std::all_of(text.begin(), text.end(), [](unsigned char c) {
    return std::isalnum(c) || c == '/' || c == '.' || c == '_' || c == '-' || c == '+' || c == ':' || c == ',' || c == '=' || c == '@' || c == '%';
  });
  if (safe) return text;
  std::string quoted = "'";
  for (char c : text) quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return quoted + "'";
}

namespace {

// sbatch reads #SBATCH lines itself, not through a shell: values go as they
// are, in double quotes (which sbatch strips) only when they hold a space.
std::string directive_value(const std::string& value) {
  return value.find_first_of(" \t") == std::string::npos ? value : "\"" + value + "\"";
}

}  // namespace

std::string slurm_array_script(const SlurmArrayJob& job) {
  std::string script = "#!/bin/bash\n";
  script += "# Written by limner submit slurm: array task i renders chunk i of the frame list.\n";
  script += "#SBATCH --job-name=" + directive_value(job.name) + "\n";
  script += "#SBATCH --array=0-" + std::to_string(std::max<int64_t>(job.tasks, 1) - 1) + "\n";
  if (!job.partition.empty()) script += "#SBATCH --partition=" + directive_value(job.partition) + "\n";
  if (!job.log_pattern.empty()) script += "#SBATCH --output=" + directive_value(job.log_pattern.string()) + "\n";
  if (!job.working_directory.empty()) script += "#SBATCH --chdir=" + directive_value(job.working_directory.string()) + "\n";
  for (const std::string& directive : job.directives) script += "#SBATCH " + directive + "\n";
  script += "# Exit codes: 0 done, 2 bad input (retrying cannot help), 1 a failure worth retrying.\n";
  script += "exec";
  for (const std::string& word : job.command) script += " " + shell_quote(word);
  script += " --index \"$SLURM_ARRAY_TASK_ID\"\n";
  return script;
}

}  // namespace limner
