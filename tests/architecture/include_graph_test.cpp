// README's layout line is the module order, and the code keeps it: every
// #include "module/…" in src/ names the file's own module or one to its right
// in that line, every folder of src/ is in the line, and every module of the
// line exists. A module that reaches up fails here, naming the file and line.
// CMakeLists.txt's module libraries declare the same graph.
#include "support/test_paths.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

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

// One #include of another module: where it is and what it names.
struct ModuleInclude {
  std::string target;
  std::string where;  // file:line, relative to src/
};

// Every #include "module/…" of each folder of src/ that names another module's folder.
std::map<std::string, std::vector<ModuleInclude>> module_includes() {
  const fs::path src = testing::source_dir() / "src";
  const std::regex include_line(R"(^\s*#\s*include\s+"([a-z_]+)/[^"]+")");
  std::map<std::string, std::vector<ModuleInclude>> includes;
  for (const fs::directory_entry& module : fs::directory_iterator(src)) {
    if (!module.is_directory()) continue;
    const std::string name = module.path().filename().string();
    includes[name];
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
        includes[name].push_back({target, fs::relative(file.path(), src).string() + ":" + std::to_string(number)});
      }
    }
  }
  return includes;
}

// CMakeLists.txt's `limner_module(NAME MODULES a b … [PACKAGES …])` lines:
// each module library and the modules it declares it links.
std::map<std::string, std::set<std::string>> declared_module_dependencies() {
  std::ifstream in(testing::source_dir() / "CMakeLists.txt");
  std::stringstream whole;
  whole << in.rdbuf();
  const std::string text = whole.str();
  const std::regex call(R"(limner_module\(([a-z_]+)([^)]*)\))");
  std::map<std::string, std::set<std::string>> declared;
  for (std::sregex_iterator it(text.begin(), text.end(), call), end; it != end; ++it) {
    std::stringstream words((*it)[2].str());
    std::set<std::string>& modules = declared[(*it)[1].str()];
    bool in_modules = false;
    for (std::string word; words >> word;) {
      if (word == "MODULES" || word == "PACKAGES" || word == "SOURCES") in_modules = word == "MODULES";
      else if (in_modules) modules.insert(word);
    }
  }
  return declared;
}

TEST(IncludeGraph, EveryIncludeGoesRightInReadmesModuleLine) {
  const std::map<std::string, int> ranks = readme_module_ranks();
  ASSERT_GE(ranks.size(), 10u) << "README.md has no module line (`app → … → core`)";
  int count = 0;
  for (const auto& [name, includes] : module_includes()) {
    ASSERT_TRUE(ranks.count(name)) << "src/" << name << " is not in README's module line";
    for (const ModuleInclude& include : includes) {
      ++count;
      ASSERT_TRUE(ranks.count(include.target)) << include.target << " is not in README's module line";
      EXPECT_GT(ranks.at(include.target), ranks.at(name))
          << include.where << ": " << name << " includes " << include.target
          << ", which is to its left in README's module line (data flows one way)";
    }
  }
  EXPECT_GT(count, 100);  // the walk saw the code
  const std::map<std::string, std::vector<ModuleInclude>> folders = module_includes();
  for (const auto& [module, rank] : ranks) EXPECT_TRUE(folders.count(module)) << module << " is in README's line but not in src/";
}

// Each module library in CMakeLists.txt declares exactly the modules its code
// includes: one it uses but does not declare would link only by luck (and its
// link check fails), one it declares but does not use is a dependency that
// is not real. The command line and the Python module link everything.
TEST(IncludeGraph, EachModuleLibraryDeclaresTheModulesItIncludes) {
  const std::map<std::string, std::set<std::string>> declared = declared_module_dependencies();
  ASSERT_GE(declared.size(), 10u) << "CMakeLists.txt has no limner_module(...) lines";
  for (const auto& [name, includes] : module_includes()) {
    if (name == "app" || name == "python") continue;
    ASSERT_TRUE(declared.count(name)) << "src/" << name << " has no limner_module(" << name << " ...) in CMakeLists.txt";
    std::set<std::string> used;
    for (const ModuleInclude& include : includes) {
      used.insert(include.target);
      EXPECT_TRUE(declared.at(name).count(include.target))
          << include.where << ": " << name << " includes " << include.target
          << ", but limner_module(" << name << " MODULES ...) in CMakeLists.txt does not declare it";
    }
    for (const std::string& module : declared.at(name))
      EXPECT_TRUE(used.count(module)) << "limner_module(" << name << ") declares " << module << ", which src/" << name
                                      << " never includes";
  }
}

}  // namespace
}  // namespace limner
