#include "look/look.h"
#include "look/look_name_check.h"
#include "look/lines_look.h"
#include "look/painterly_look.h"
#include "look/lined_look.h"
#include "look/phong_look.h"
#include "look/watercolor_look.h"

#include "core/json_document.h"
#include "pigment/paint_library.h"

#include <algorithm>

namespace limner {

std::vector<std::string> look_names() { return {"phong", "watercolor", "painterly", "lines"}; }

void check_look_name(const std::string& look, const SourceLocation& where) {
  const std::vector<std::string> names = look_names();
  if (look.empty() || std::find(names.begin(), names.end(), look) != names.end()) return;
  std::string message = "unknown look '" + look + "'";
  const std::string suggestion = closest_match(look, names);
  if (!suggestion.empty()) message += " — did you mean '" + suggestion + "'?";
  message += " (looks: ";
  for (const std::string& name : names) message += name + (name == names.back() ? ")" : ", ");
  throw_input_error(where, message);
}

std::unique_ptr<Look> create_look(const std::string& look, const Parameters& params, const LookContext& context,
                                  const SourceLocation& where) {
  // The line layer any look can add (read first: the looks' readers finish their objects).
  std::optional<LineStyle> lines;
  const std::vector<std::string> names = look_names();
  const bool known = std::find(names.begin(), names.end(), look) != names.end();
  if (known) {
    const std::optional<Parameters> line_params = params.optional_child("lines");
    if (line_params || look == "lines") {
      const LineCompositing compositing = look == "watercolor" ? LineCompositing::KubelkaMunk : LineCompositing::Blend;
      PaintLibrary paints;
      if (context.scene && context.scene->paints) paints.add_scene_paints(*context.scene->paints);
      lines = line_params ? read_line_style(*line_params, compositing, &paints) : LineStyle();
      lines->compositing = compositing;
    }
  }
  std::unique_ptr<Look> created;
  if (look == "lines") {
    created = create_lines_look(params);
  } else if (look == "phong") {
    created = std::make_unique<PhongLook>(read_phong_parameters(params));
  } else if (look == "watercolor") {
    created = create_watercolor_look(params, context);
  } else if (look == "painterly") {
    created = create_painterly_look(params, context);
  } else {
    check_look_name(look, where);
  }
  params.finish();
  // Painterly's outline drawn from the silhouette lines, unless the style's own `lines` draws them.
  if (const auto* painterly = dynamic_cast<const PainterlyLook*>(created.get());
      !lines && painterly && painterly->parameters().outline.source == EdgeSource::Lines)
    lines = painterly_outline_style(painterly->parameters());
  if (lines && lines->any_enabled()) created = std::make_unique<LinedLook>(std::move(created), *lines);
  return created;
}

}  // namespace limner
