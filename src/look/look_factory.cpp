#include "look/look.h"
#include "look/painterly_look.h"
#include "look/phong_look.h"
#include "look/watercolor_look.h"

#include "core/json_document.h"

namespace limner {

std::vector<std::string> look_names() { return {"phong", "watercolor", "painterly"}; }

std::unique_ptr<Look> create_look(const std::string& look, const Parameters& params, const LookContext& context,
                                  const SourceLocation& where) {
  (void)context;
  std::unique_ptr<Look> created;
  if (look == "phong") {
    created = std::make_unique<PhongLook>(read_phong_parameters(params));
  } else if (look == "watercolor") {
    created = create_watercolor_look(params, context);
  } else if (look == "painterly") {
    created = create_painterly_look(params, context);
  } else {
    std::string message = "unknown look '" + look + "'";
    const std::string suggestion = closest_match(look, look_names());
    if (!suggestion.empty()) message += " — did you mean '" + suggestion + "'?";
    message += " (looks: ";
    for (const std::string& name : look_names()) message += name + (name == look_names().back() ? ")" : ", ");
    throw_input_error(where, message);
  }
  params.finish();
  return created;
}

}  // namespace limner
