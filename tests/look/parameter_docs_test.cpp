// Every declared parameter (look/parameter_tables.h) is in the docs'
// reference tables, and every key those tables list is declared: the docs
// are checked against the declarations both ways, by parsing the Markdown.
#include "support/test_paths.h"
#include "look/parameter_tables.h"

#include <gtest/gtest.h>

#include <fstream>
#include <map>
#include <set>
#include <sstream>

namespace limner {
namespace {

std::vector<std::string> lines_of(const std::string& file) {
  std::ifstream in(testing::source_dir() / file);
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

std::string trim(const std::string& text) {
  const size_t first = text.find_first_not_of(' ');
  if (first == std::string::npos) return {};
  return text.substr(first, text.find_last_not_of(' ') - first + 1);
}

// The keys of the first table after the heading or caption line `caption`
// ("## `render`", "Texture:", "`uv`:"): every `name` in each row's first cell.
std::set<std::string> documented_keys(const std::string& file, const std::string& caption) {
  const std::vector<std::string> lines = lines_of(file);
  size_t at = 0;
  for (; at < lines.size(); ++at) {
    std::string line = lines[at];
    while (!line.empty() && line[0] == '#') line.erase(0, 1);
    line = trim(line);
    if (line.rfind(caption, 0) == 0 &&
        (line.size() == caption.size() || line[caption.size()] == ':' || line[caption.size()] == ' '))
      break;
  }
  EXPECT_LT(at, lines.size()) << file << ": no heading or caption '" << caption << "'";
  std::set<std::string> keys;
  while (at < lines.size() && lines[at].rfind("|", 0) != 0) ++at;
  for (size_t row = at + 2; row < lines.size() && lines[row].rfind("|", 0) == 0; ++row) {
    const std::string cell = lines[row].substr(1, lines[row].find('|', 1) - 1);
    for (size_t open = cell.find('`'); open != std::string::npos; open = cell.find('`', open + 1)) {
      const size_t close = cell.find('`', open + 1);
      if (close == std::string::npos) break;
      keys.insert(cell.substr(open + 1, close - open - 1));
      open = close;
    }
  }
  EXPECT_FALSE(keys.empty()) << file << ": no table after '" << caption << "'";
  return keys;
}

bool is_container(const ParameterSpec& spec) {
  return spec.type == "object" || spec.type == "section" || spec.type == "array" || spec.type == "styles" ||
         spec.type == "paints";
}

// The declaration a documented dotted key names, from the table at `scope`.
const ParameterSpec* resolve(std::string scope, const std::string& dotted) {
  std::string rest = dotted;
  while (true) {
    const ParameterTable* table = find_parameter_table(scope);
    if (!table) return nullptr;
    const size_t dot = rest.find('.');
    const std::string key = rest.substr(0, dot);
    const ParameterSpec* spec = table->find(key);
    if (!spec || dot == std::string::npos) return spec;
    scope = parameter_pattern(scope, key + (spec->type == "array" ? "[]" : ""));
    rest = rest.substr(dot + 1);
  }
}

TEST(ParameterDocs, EveryDeclaredKeyIsDocumentedAndEveryDocumentedKeyIsDeclared) {
  std::map<std::pair<std::string, std::string>, std::string> sections;  // (file, caption) → the root table's scope
  size_t checked = 0;
  for (const ParameterTable& table : all_parameter_tables()) {
    const ParameterDocs& docs = table.docs();
    if (docs.file.empty()) continue;  // documented by its object's own row (a gain and bias, a line type)
    const std::set<std::string> keys = documented_keys(docs.file, docs.heading);
    if (docs.prefix.empty()) sections.emplace(std::make_pair(docs.file, docs.heading), table.scope());
    for (const ParameterSpec& spec : table.specs()) {
      // A container whose keys have a table is documented by that table; one
      // whose contents are described in prose (a transform, the tracks) by its own row.
      if (is_container(spec) &&
          find_parameter_table(parameter_pattern(table.scope(), spec.key + (spec.type == "array" ? "[]" : ""))))
        continue;
      EXPECT_TRUE(keys.count(docs.prefix + spec.key))
          << table.scope() << ": '" << docs.prefix + spec.key << "' is not in " << docs.file << " § " << docs.heading;
      ++checked;
    }
  }
  EXPECT_GT(checked, 150u);
  for (const auto& [section, scope] : sections) {
    for (const std::string& key : documented_keys(section.first, section.second))
      EXPECT_NE(resolve(scope, key), nullptr)
          << section.first << " § " << section.second << " documents '" << key << "', which " << scope
          << " does not declare";
  }
}

// Every nested object's table is reachable and every table sits where a key declares it.
TEST(ParameterDocs, EveryTableHangsFromADeclaredObject) {
  for (const ParameterTable& table : all_parameter_tables()) {
    const std::string& scope = table.scope();
    if (scope.empty() || scope.back() == ':' || scope.find_first_of(".[") == std::string::npos) continue;
    std::string parent = scope, key;
    if (parent.size() > 2 && parent.substr(parent.size() - 2) == "[]") parent.resize(parent.size() - 2);
    const size_t cut = parent.find_last_of(".:");
    key = cut == std::string::npos ? parent : parent.substr(cut + 1);
    parent = cut == std::string::npos ? std::string() : parent.substr(0, parent[cut] == ':' ? cut + 1 : cut);
    const ParameterTable* holder = find_parameter_table(parent);
    ASSERT_NE(holder, nullptr) << scope;
    EXPECT_NE(holder->find(key), nullptr) << scope << ": " << parent << " does not declare " << key;
  }
}

}  // namespace
}  // namespace limner
