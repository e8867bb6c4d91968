// K and S of the pigments in Curtis, Anderson, Seims, Fleischer, Salesin,
// "Computer-Generated Watercolor", SIGGRAPH 1997, Figure 5 (a–l): per linear
// RGB channel, per unit thickness. Curtis gives each pigment a granularity
// but publishes no values; the granulation here (0 staining … 1 strongly
// granulating) follows the granulation marks pigment makers print for these
// pigments: French ultramarine, cerulean and burnt umber settle in the grain,
// the quinacridone, phthalo and hansa pigments stain smoothly.
#include "pigment/builtin_paints.h"

namespace limner {

const std::vector<Paint>& builtin_paints() {
  static const std::vector<Paint> paints = {
      {"quinacridone_rose", Rgb(0.22f, 1.47f, 0.57f), Rgb(0.05f, 0.003f, 0.03f), 0.0f},
      {"indian_red", Rgb(0.46f, 1.07f, 1.50f), Rgb(1.28f, 0.38f, 0.21f), 0.4f},
      {"cadmium_yellow", Rgb(0.10f, 0.36f, 3.45f), Rgb(0.97f, 0.65f, 0.007f), 0.2f},
      {"hookers_green", Rgb(1.62f, 0.61f, 1.64f), Rgb(0.01f, 0.012f, 0.003f), 0.0f},
      {"cerulean_blue", Rgb(1.52f, 0.32f, 0.25f), Rgb(0.06f, 0.26f, 0.40f), 0.8f},
      {"burnt_umber", Rgb(0.74f, 1.54f, 2.10f), Rgb(0.09f, 0.09f, 0.004f), 0.6f},
      {"cadmium_red", Rgb(0.14f, 1.08f, 1.68f), Rgb(0.77f, 0.015f, 0.018f), 0.2f},
      {"brilliant_orange", Rgb(0.13f, 0.81f, 3.45f), Rgb(0.005f, 0.009f, 0.007f), 0.0f},
      {"hansa_yellow", Rgb(0.06f, 0.21f, 1.78f), Rgb(0.50f, 0.88f, 0.009f), 0.0f},
      {"phthalo_green", Rgb(1.55f, 0.47f, 0.63f), Rgb(0.01f, 0.05f, 0.035f), 0.0f},
      {"french_ultramarine", Rgb(0.86f, 0.86f, 0.06f), Rgb(0.005f, 0.005f, 0.09f), 1.0f},
      {"interference_lilac", Rgb(0.08f, 0.11f, 0.07f), Rgb(1.25f, 0.42f, 1.43f), 0.2f},
  };
  return paints;
}

const Paint* find_builtin_paint(const std::string& name) {
  for (const Paint& paint : builtin_paints()) {
    if (paint.name == name) return &paint;
  }
  return nullptr;
}

}  // namespace limner
