// `limner paints`: the Kubelka–Munk paints a scene can use (Curtis et al.
// 1997's twelve built-ins plus a scene's own), as numbers and as a swatch chart.
#include "app/commands.h"
#include "app/scene_arguments.h"

#include "io/image_writer.h"
#include "pigment/kubelka_munk.h"
#include "pigment/paint_library.h"
#include "pigment/swatch_chart.h"

#include <cstdio>
#include <iostream>
#include <memory>
#include <sstream>

namespace limner::app {

namespace {

struct PaintsArguments {
  SceneArguments scene;  // empty scene: built-in paints only
  std::string output;
  int swatch = 48;
};

std::string format_triple(const Rgb& value) {
  char text[64];
  std::snprintf(text, sizeof text, "%6.3f %6.3f %6.3f", value[0], value[1], value[2]);
  return text;
}

int run_paints(const PaintsArguments& arguments) {
  PaintLibrary library;
  std::string source = "built-in paints (Curtis et al. 1997, Fig. 5)";
  if (!arguments.scene.scene.empty()) {
    const SceneDesc scene = load_scene(arguments.scene);
    if (scene.paints) library.add_scene_paints(*scene.paints);
    source = "paints of " + scene.source + " (built-in, then the scene's own)";
  }
  std::vector<Paint> paints;
  for (const std::string& name : library.names()) paints.push_back(*library.find(name));

  std::ostringstream out;
  out << source << "; K, S per unit thickness, linear RGB; colours of a unit-thickness layer:\n";
  char header[160];
  std::snprintf(header, sizeof header, "%-3s %-20s %-20s  %-20s  %-10s %-10s\n", "#", "paint", "K (R G B)",
                "S (R G B)", "over white", "over black");
  out << header;
  for (size_t i = 0; i < paints.size(); ++i) {
    const Paint& paint = paints[i];
    const KmLayer layer = km_layer(paint.K, paint.S, 1.0f);
    const Rgb over_white = km_over_paper(layer, Rgb::Ones());
    const Rgb over_black = km_over_paper(layer, Rgb::Zero());
    char line[200];
    std::snprintf(line, sizeof line, "%-3zu %-20s %s  %s  %-10s %-10s\n", i, paint.name.c_str(),
                  format_triple(paint.K).c_str(), format_triple(paint.S).c_str(), format_hex_color(over_white).c_str(),
                  format_hex_color(over_black).c_str());
    out << line;
  }
  if (!arguments.output.empty()) {
    const std::filesystem::path output = arguments.output;
    const SourceLocation where{"-o " + output.string()};
    image_format_for(output, where);
    check_output_path(output, where);
    if (arguments.swatch < 1) throw_input_error(SourceLocation{"--swatch"}, "--swatch must be at least 1 pixel");
    write_image(output, render_swatch_chart(paints, arguments.swatch));
    out << "\nwrote " << output.string() << ": row i = paint i above; left, thicknesses";
    for (float x : kSwatchThicknesses) out << " " << x;
    out << " over white, then the same over a black stripe;\nbelow, the glaze grid: row i, column j = paint i "
           "(thickness 1) over paint j (thickness 1), over white.\n";
  }
  std::cout << out.str();
  return 0;
}

}  // namespace

std::function<int()> add_paints_command(CLI::App& app) {
  auto arguments = std::make_shared<PaintsArguments>();
  CLI::App* command =
      app.add_subcommand("paints", "List the Kubelka-Munk paints (built-in, or a scene's) or draw their swatch chart.");
  command->add_option("scene", arguments->scene.scene,
                      "A scene whose `paints` are listed after the built-in ones. Omitted: the built-in paints only.");
  command->add_option("--set", arguments->scene.sets, "Override a scene value, as for render. Repeatable.")
      ->type_name("KEY=VALUE")
      ->allow_extra_args(false);
  command->add_option("-o,--output", arguments->output,
                      "Also write a swatch chart (.png, .jpg, .exr, .tif): every paint at several thicknesses over white\n"
                      "and over black, and a grid of glazes of every pair.");
  command->add_option("--swatch", arguments->swatch, "Swatch size in pixels (default 48).")->type_name("PIXELS");
  command->footer(
      "Examples:\n"
      "  limner paints                          list the twelve built-in paints with K, S and colours\n"
      "  limner paints -o chart.png             ... and draw their swatch chart\n"
      "  limner paints scene.json -o chart.png  include the scene's own paints\n"
      "A paint in a scene is a built-in name, {\"K\": [r,g,b], \"S\": [r,g,b]} or\n"
      "{\"over_white\": colour, \"over_black\": colour}; see docs/watercolor.md.");
  return [arguments] { return run_paints(*arguments); };
}

}  // namespace limner::app
