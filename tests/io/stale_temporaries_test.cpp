// Stale temporaries (io/stale_temporaries.h): which ones a resumed sequence removes.
#include "io/atomic_file.h"
#include "io/stale_temporaries.h"

#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <fstream>

namespace limner {
namespace {

namespace fs = std::filesystem;

pid_t finished_process() {
  const pid_t child = ::fork();
  if (child == 0) ::_exit(0);
  ::waitpid(child, nullptr, 0);
  return child;
}

TEST(StaleTemporaries, OnlyThoseOfTheDestinationsAndOfDeadProcessesGo) {
  const fs::path folder = fs::temp_directory_path() / ("limner-stale-" + std::to_string(::getpid()));
  fs::remove_all(folder);
  fs::create_directories(folder);
  const fs::path destination = folder / "shot.0001.exr";
  // The name AtomicOutputPath uses, with this process's pid swapped for a dead one's.
  const std::string ours = temporary_path_for(destination).filename().string();
  const std::string own_pid = std::to_string(::getpid());
  ASSERT_NE(ours.find(own_pid), std::string::npos) << ours;
  std::string dead = ours;
  dead.replace(dead.find(own_pid), own_pid.size(), std::to_string(finished_process()));
  std::string other = dead;
  other.replace(other.find("shot.0001"), 9, "shot.0002");  // a frame not asked about
  for (const std::string& name : {ours, dead, other, std::string("shot.0001.exr"), std::string(".shot.0001.limner-tmp-x-1.exr")})
    std::ofstream(folder / name) << "x";

  EXPECT_EQ(remove_stale_temporaries({destination}), 1u);
  EXPECT_FALSE(fs::exists(folder / dead));
  EXPECT_TRUE(fs::exists(folder / ours));  // this process still runs
  EXPECT_TRUE(fs::exists(folder / other));
  EXPECT_TRUE(fs::exists(folder / "shot.0001.exr"));
  EXPECT_TRUE(fs::exists(folder / ".shot.0001.limner-tmp-x-1.exr"));
  EXPECT_EQ(remove_stale_temporaries({destination}), 0u);
  fs::remove_all(folder);
}

}  // namespace
}  // namespace limner
