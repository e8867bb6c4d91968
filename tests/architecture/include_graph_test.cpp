// README's layout line is the module order, and the code keeps it: every
// #include "module/…" in src/ names the file's own module or one to its right
// in that line, every folder of src/ is in the line, and every module of the
// line exists. A module that reaches up fails here, naming the file and line.
#include "support/test_paths.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <string>

namespace limner {
namespace {

namespace fs = std::filesystem;

// The README line "`app, python → serve → … → core`": modules by rank, left is 0;
// "a, b" share a rank, as do "texture/pigment".
std::map<std::string, int> readme_module_ranks() {
  std::ifstream readme(testing::source_dir() / "README.md");
  std::string line;
  while (std::getline(readme, line)) {
    if (line.find(" → ") == std::string::npos || line.front() != '`' || line.back() != '`') continue;
    std::map<std::string, int> ranks;
    const std::string stages = line.substr(1, line.size() - 2), arrow = " → ";
    size_t start = 0;
    for (int rank = 0; start != std::string::npos; ++rank) {
      const size_t end = stages.find(arrow, start);
      std::string stage = stages.substr(start, end == std::string::npos ? std::string::npos : end - start);
      start = end == std::string::npos ? end : end + arrow.size();
      for (char& c : stage)
        if (c == ',' || c == '/') c = ' ';
      std::stringstream names(stage);
      for (std::string name; names >> name;) ranks[name] = rank;
    }
    return ranks;
  }
  return {};
}

TEST(IncludeGraph, EveryIncludeGoesRightInReadmesModuleLine) {
  const std::map<std::string, int> ranks = readme_module_ranks();
  ASSERT_GE(ranks.size(), 10u) << "README.md has no module line (`app → … → core`)";
  const fs::path src = testing::source_dir() / "src";
  std::set<std::string> folders;
  const std::regex include_line(R"(^\s*#\s*include\s+"([a-z_]+)/[^"]+")");
  int includes = 0;
  for (const fs::directory_entry& module : fs::directory_iterator(src)) {
    if (!module.is_directory()) continue;
    const std::string name = module.path().filename().string();
    folders.insert(name);
    ASSERT_TRUE(ranks.count(name)) << "src/" << name << " is not in README's module line";
    for (const fs::directory_entry& file : fs::recursive_directory_iterator(module.path())) {
      const std::string extension = file.path().extension().string();
      if (!file.is_regular_file() || (extension != ".h" && extension != ".cpp")) continue;
      std::ifstream in(file.path());
      std::string text;
      for (int number = 1; std::getline(in, text); ++number) {
        std::smatch match;
        if (!std::regex_search(text, match, include_line)) continue;
        const std::string target = match[1];
        if (target == name || !fs::is_directory(src / target)) continue;
        ++includes;
        ASSERT_TRUE(ranks.count(target)) << target << " is not in README's module line";
        EXPECT_GT(ranks.at(target), ranks.at(name))
            << fs::relative(file.path(), src).string() << ":" << number << ": " << name << " includes " << target
            << ", which is to its left in README's module line (data flows one way)";
      }
    }
  }
  EXPECT_GT(includes, 100);  // the walk saw the code
  for (const auto& [module, rank] : ranks) EXPECT_TRUE(folders.count(module)) << module << " is in README's line but not in src/";
}

}  // namespace
}  // namespace limner
