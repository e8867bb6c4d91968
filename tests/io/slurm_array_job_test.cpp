// The sbatch script of a chunked render: a 0-based array of ⌈frames/chunk⌉
// tasks, each running the command with its index, words quoted for the shell.
#include "io/slurm_array_job.h"

#include <gtest/gtest.h>

namespace limner {
namespace {

TEST(SlurmArrayJob, ScriptHasTheArrayAndTheCommand) {
  SlurmArrayJob job;
  job.name = "limner-shot";
  job.tasks = 25;
  job.partition = "render";
  job.log_pattern = "/farm/logs/limner-shot-%A_%a.log";
  job.working_directory = "/farm/work";
  job.directives = {"--time=2:00:00"};
  job.command = {"/opt/limner", "render", "/farm/shot.json", "--frames", "1001-1100", "--chunk", "4", "-o",
                 "/farm/out/shot.####.exr", "--skip-existing", "--set", "render.paper=#fffaf0"};
  const std::string script = slurm_array_script(job);
  EXPECT_EQ(script.rfind("#!/bin/bash\n", 0), 0u) << script;
  EXPECT_NE(script.find("#SBATCH --array=0-24\n"), std::string::npos) << script;
  EXPECT_NE(script.find("#SBATCH --job-name=limner-shot\n"), std::string::npos) << script;
  EXPECT_NE(script.find("#SBATCH --partition=render\n"), std::string::npos) << script;
  EXPECT_NE(script.find("#SBATCH --output=/farm/logs/limner-shot-%A_%a.log\n"), std::string::npos) << script;
  EXPECT_NE(script.find("#SBATCH --chdir=/farm/work\n"), std::string::npos) << script;
  EXPECT_NE(script.find("#SBATCH --time=2:00:00\n"), std::string::npos) << script;
  EXPECT_NE(script.find("exec /opt/limner render /farm/shot.json --frames 1001-1100 --chunk 4 -o "
                        "'/farm/out/shot.####.exr' --skip-existing --set 'render.paper=#fffaf0' --index "
                        "\"$SLURM_ARRAY_TASK_ID\"\n"),
            std::string::npos)
      << script;
  job.partition.clear();
  EXPECT_EQ(slurm_array_script(job).find("--partition"), std::string::npos);
}

TEST(SlurmArrayJob, ShellQuoting) {
  EXPECT_EQ(shell_quote("plain/path-1.json"), "plain/path-1.json");
  EXPECT_EQ(shell_quote("with space"), "'with space'");
  EXPECT_EQ(shell_quote("it's"), "'it'\\''s'");
  EXPECT_EQ(shell_quote("$HOME"), "'$HOME'");
  EXPECT_EQ(shell_quote(""), "''");
}

}  // namespace
}  // namespace limner
