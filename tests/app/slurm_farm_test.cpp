// A real render farm: a one-node Slurm cluster (munged, slurmctld, slurmd from
// Debian's munge and slurm-wlm packages, which scripts/install-deps.sh
// installs) is started in a temporary folder, `limner submit slurm` sends a
// 12-frame job in chunks of 4, and every frame must come back whole. The
// daemons are stopped at the end whatever happens. Skipped, saying why, only
// where the Slurm or munge programs are not installed.
#include "support/command_runner.h"

#include <gtest/gtest.h>

#include "support/image_files.h"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <pwd.h>
#include <signal.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

namespace {

namespace fs = std::filesystem;

using limner::testing::CommandResult;
using limner::testing::run_shell;

// Daemons live in /usr/sbin, which a non-root PATH may lack.
fs::path find_tool(const std::string& name) {
  for (const char* folder : {"/usr/sbin", "/usr/bin", "/sbin", "/bin", "/usr/local/sbin", "/usr/local/bin"}) {
    const fs::path candidate = fs::path(folder) / name;
    if (::access(candidate.c_str(), X_OK) == 0) return candidate;
  }
  return {};
}

int free_port() {
  const int s = ::socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in address{};
  address.sin_family = AF_INET;
  address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  address.sin_port = 0;
  socklen_t length = sizeof address;
  int port = 0;
  if (::bind(s, reinterpret_cast<sockaddr*>(&address), sizeof address) == 0 &&
      ::getsockname(s, reinterpret_cast<sockaddr*>(&address), &length) == 0)
    port = ntohs(address.sin_port);
  ::close(s);
  return port;
}

std::string read_text(const fs::path& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// munged, slurmctld and slurmd for one node, all state in `folder`.
class LocalSlurm {
 public:
  explicit LocalSlurm(fs::path folder) : folder_(std::move(folder)) {}
  ~LocalSlurm() { stop(); }

  // Empty on success, else what went wrong (with the daemons' logs).
  std::string start() {
    fs::create_directories(folder_ / "state");
    fs::create_directories(folder_ / "spool");
    fs::create_directories(folder_ / "munge");
    ::chmod(folder_.c_str(), 0700);
    ::chmod((folder_ / "munge").c_str(), 0700);
    {
      std::random_device random;
      std::ofstream key(folder_ / "munge/munge.key", std::ios::binary);
      for (int i = 0; i < 1024; ++i) key.put(char(random() & 0xff));
    }
    ::chmod((folder_ / "munge/munge.key").c_str(), 0600);
    const std::string socket = (folder_ / "munge/munge.socket").string();
    const CommandResult munged = run_shell(find_tool("munged").string() + " --force --key-file=" + (folder_ / "munge/munge.key").string() +
                                           " --socket=" + socket + " --pid-file=" + pid_file("munged").string() +
                                           " --log-file=" + (folder_ / "munge/munged.log").string() +
                                           " --seed-file=" + (folder_ / "munge/munged.seed").string());
    if (munged.exit_code != 0) return "munged did not start: " + munged.output;

    char host[256] = {};
    ::gethostname(host, sizeof host - 1);
    std::string short_host(host);
    short_host = short_host.substr(0, short_host.find('.'));
    const passwd* user = ::getpwuid(::geteuid());
    const std::string user_name = user ? user->pw_name : "root";
    const unsigned cpus = std::max(1u, std::thread::hardware_concurrency());
    std::ofstream conf(conf_path());
    conf << "ClusterName=limnertest\n"
         << "SlurmctldHost=" << short_host << "(127.0.0.1)\n"
         << "SlurmUser=" << user_name << "\nSlurmdUser=" << user_name << "\n"
         << "AuthType=auth/munge\nCredType=cred/munge\nAuthInfo=socket=" << socket << "\n"
         << "SlurmctldPort=" << free_port() << "\nSlurmdPort=" << free_port() << "\n"
         << "StateSaveLocation=" << (folder_ / "state").string() << "\nSlurmdSpoolDir=" << (folder_ / "spool").string() << "\n"
         << "SlurmctldPidFile=" << pid_file("slurmctld").string() << "\nSlurmdPidFile=" << pid_file("slurmd").string() << "\n"
         << "SlurmctldLogFile=" << (folder_ / "slurmctld.log").string() << "\nSlurmdLogFile=" << (folder_ / "slurmd.log").string() << "\n"
         << "ProctrackType=proctrack/linuxproc\nTaskPlugin=task/none\nSchedulerType=sched/builtin\n"
         << "SelectType=select/cons_tres\nSelectTypeParameters=CR_Core\n"
         << "AccountingStorageType=accounting_storage/none\nJobCompType=jobcomp/none\nJobAcctGatherType=jobacct_gather/none\n"
         << "MpiDefault=none\nReturnToService=2\nMinJobAge=600\n"
         << "NodeName=limnernode NodeHostname=" << short_host << " NodeAddr=127.0.0.1 CPUs=" << cpus
         << " RealMemory=1000 State=UNKNOWN\n"
         << "PartitionName=limner Nodes=ALL Default=YES MaxTime=INFINITE State=UP\n";
    conf.close();
    ::setenv("SLURM_CONF", conf_path().c_str(), 1);
    const CommandResult controller = run_shell(find_tool("slurmctld").string() + " -f " + conf_path().string());
    if (controller.exit_code != 0) return "slurmctld did not start: " + controller.output + logs();
    const CommandResult node = run_shell(find_tool("slurmd").string() + " -f " + conf_path().string() + " -N limnernode");
    if (node.exit_code != 0) return "slurmd did not start: " + node.output + logs();
    // Wait until the node reports idle.
    for (int attempt = 0; attempt < 60; ++attempt) {
      const CommandResult state = run_shell(find_tool("sinfo").string() + " -h -o %t");
      if (state.exit_code == 0 && state.output.find("idle") != std::string::npos) return "";
      std::this_thread::sleep_for(std::chrono::milliseconds(500));
    }
    return "the Slurm node never became idle" + logs();
  }

  void stop() {
    for (const char* daemon : {"slurmd", "slurmctld", "munged"}) {
      const std::string text = read_text(pid_file(daemon));
      const pid_t pid = pid_t(std::atoi(text.c_str()));
      if (pid <= 1) continue;
      ::kill(pid, SIGTERM);
      for (int wait = 0; wait < 50 && ::kill(pid, 0) == 0; ++wait) std::this_thread::sleep_for(std::chrono::milliseconds(100));
      if (::kill(pid, 0) == 0) ::kill(pid, SIGKILL);
      fs::remove(pid_file(daemon));
    }
  }

  fs::path conf_path() const { return folder_ / "slurm.conf"; }
  std::string logs() const {
    return "\n--- slurmctld.log\n" + read_text(folder_ / "slurmctld.log") + "\n--- slurmd.log\n" + read_text(folder_ / "slurmd.log");
  }

 private:
  fs::path pid_file(const std::string& daemon) const {
    return daemon == "munged" ? folder_ / "munge/munged.pid" : folder_ / (daemon + ".pid");
  }
  fs::path folder_;
};

TEST(SlurmFarm, TwelveFramesInChunksOfFourComeBackWhole) {
  for (const char* tool : {"munged", "slurmctld", "slurmd", "sbatch", "squeue", "sinfo", "scontrol"})
    if (find_tool(tool).empty())
      GTEST_SKIP() << tool << " is not installed (Debian packages slurm-wlm and munge; scripts/install-deps.sh installs them)";

  const fs::path folder = fs::temp_directory_path() / ("limner-slurm-" + std::to_string(::getpid()));
  fs::remove_all(folder);
  fs::create_directories(folder / "out");
  {
    LocalSlurm slurm(folder / "cluster");
    const std::string failure = slurm.start();
    ASSERT_TRUE(failure.empty()) << failure;

    const fs::path scene = folder / "spin.json";
    std::ofstream(scene) << R"({
      "objects": [{"mesh": "builtin:cube", "transform": {"rotate": [0, 0, 0]}}],
      "animation": {"frames": [1, 12], "tracks": [
        {"path": "objects.0.transform.rotate", "keys": [[1, [0, 0, 0]], [13, [0, 90, 0]]]}]}})";
    const CommandResult submitted =
        run_shell(limner::testing::limner_binary() + " submit slurm " + scene.string() + " --frames 1-12 --chunk 4 --size 32x24 --spp 1 -o " +
                  (folder / "out/spin.####.png").string());
    ASSERT_EQ(submitted.exit_code, 0) << submitted.output << slurm.logs();
    const std::string job = submitted.output.substr(0, submitted.output.find('\n'));
    ASSERT_FALSE(job.empty());
    ASSERT_TRUE(std::all_of(job.begin(), job.end(), ::isdigit)) << submitted.output;

    // Wait (at most 100 s) until the array has left the queue.
    bool finished = false;
    for (int attempt = 0; attempt < 200 && !finished; ++attempt) {
      const CommandResult queue = run_shell(find_tool("squeue").string() + " -h -j " + job);
      finished = queue.exit_code == 0 && queue.output.find_first_not_of(" \n") == std::string::npos;
      if (!finished) std::this_thread::sleep_for(std::chrono::milliseconds(500));
    }
    ASSERT_TRUE(finished) << "job " << job << " still queued after 100 s" << slurm.logs();

    // Three array tasks (0, 1, 2), each completed.
    const CommandResult record = run_shell(find_tool("scontrol").string() + " show job " + job);
    size_t completed = 0;
    for (size_t at = record.output.find("JobState=COMPLETED"); at != std::string::npos;
         at = record.output.find("JobState=COMPLETED", at + 1))
      ++completed;
    EXPECT_EQ(completed, 3u) << record.output;
    for (const char* index : {"ArrayTaskId=0", "ArrayTaskId=1", "ArrayTaskId=2"})
      EXPECT_NE(record.output.find(index), std::string::npos) << record.output;

    for (int frame = 1; frame <= 12; ++frame) {
      char name[32];
      std::snprintf(name, sizeof name, "spin.%04d.png", frame);
      const fs::path path = folder / "out" / name;
      const limner::testing::FileImage image = limner::testing::read_png_file(path);
      ASSERT_TRUE(image.ok) << path << " missing or unreadable (" << image.error << "); logs:\n"
                            << read_text(folder / ("out/limner-slurm/limner-spin-" + job + "_0.log"));
      EXPECT_EQ(image.width, 32) << path;
      EXPECT_EQ(image.height, 24) << path;
    }
    // The script and one log per task sit next to the frames.
    EXPECT_TRUE(fs::exists(folder / "out/limner-slurm/limner-spin.sbatch"));
    for (int task = 0; task < 3; ++task)
      EXPECT_TRUE(fs::exists(folder / "out/limner-slurm" / ("limner-spin-" + job + "_" + std::to_string(task) + ".log"))) << task;
  }
  ::unsetenv("SLURM_CONF");
  fs::remove_all(folder);
}

}  // namespace
