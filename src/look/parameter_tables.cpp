#include "look/parameter_tables.h"

#include "lines/line_style.h"
#include "look/lines_look.h"
#include "look/look.h"
#include "look/painterly_parameters.h"
#include "look/phong_look.h"
#include "look/watercolor_parameters.h"
#include "scene/scene_parameters.h"

#include <map>

namespace limner {

namespace {

// A style's table with the keys every look has in front: its look and its lines.
ParameterTable with_common_style_keys(const ParameterTable& style) {
  std::vector<ParameterSpec> specs = {
      parameter::choice("look", "", look_names())
          .describe("The look that paints the objects of this style: phong, watercolor, painterly or lines."),
      parameter::object("lines")
          .describe("Feature lines drawn over this style's objects: silhouettes, creases, borders, intersections, suggestive contours, material boundaries (docs/lines.md)."),
  };
  specs.insert(specs.end(), style.specs().begin(), style.specs().end());
  return ParameterTable(style.scope(), style.docs(), std::move(specs));
}

struct Index {
  std::map<std::string, const ParameterTable*, std::less<>> tables;
  std::map<std::string, const ParameterSpec*, std::less<>> specs;
};

const Index& index() {
  static const Index built = [] {
    Index index;
    for (const ParameterTable& table : all_parameter_tables()) {
      index.tables.emplace(table.scope(), &table);
      for (const ParameterSpec& spec : table.specs())
        index.specs.emplace(parameter_pattern(table.scope(), spec.key), &spec);
    }
    return index;
  }();
  return built;
}

}  // namespace

const std::vector<ParameterTable>& all_parameter_tables() {
  static const std::vector<ParameterTable> tables = [] {
    std::vector<ParameterTable> all = scene_parameter_tables();
    auto add = [&](std::vector<ParameterTable> tables) {
      for (ParameterTable& table : tables) all.push_back(std::move(table));
    };
    std::vector<ParameterTable> watercolor = watercolor_parameter_tables();
    watercolor[0] = with_common_style_keys(watercolor[0]);
    add(std::move(watercolor));
    std::vector<ParameterTable> painterly = painterly_parameter_tables();
    painterly[0] = with_common_style_keys(painterly[0]);
    add(std::move(painterly));
    all.push_back(with_common_style_keys(phong_parameter_table()));
    all.push_back(with_common_style_keys(lines_look_parameter_table()));
    for (const std::string& look : look_names()) add(line_parameter_tables(look + ":lines"));
    return all;
  }();
  return tables;
}

const ParameterTable* find_parameter_table(std::string_view scope) {
  const auto found = index().tables.find(scope);
  return found == index().tables.end() ? nullptr : found->second;
}

const ParameterSpec* find_parameter_spec(std::string_view pattern) {
  const auto found = index().specs.find(pattern);
  return found == index().specs.end() ? nullptr : found->second;
}

}  // namespace limner
