// The Python module `limner` (docs/python.md): scenes loaded and edited as
// the CLI loads them, rendered by the same library, images and AOVs as numpy arrays.
#include "python/errors.h"
#include "python/image.h"
#include "python/render.h"
#include "python/scene.h"

#include "core/color.h"
#include "look/look.h"
#include "pigment/builtin_paints.h"
#include "pigment/kubelka_munk.h"
#include "render/cryptomatte.h"

#include <pybind11/stl.h>

PYBIND11_MODULE(limner, module) {
  module.doc() = "limner paints 3D scenes: watercolor, painterly, lines and phong looks (docs/python.md).";
  module.attr("__version__") = LIMNER_VERSION;
  limner::python::bind_errors(module);
  limner::python::bind_image(module);
  limner::python::bind_scene(module);
  limner::python::bind_render(module);
  module.def("looks", &limner::look_names, "The looks limner knows.");
  module.def("cryptomatte_metadata", &limner::cryptomatte_metadata, pybind11::arg("layer"), pybind11::arg("names"),
             "The Cryptomatte specification's attributes of layer LAYER whose IDs are the MurmurHash3 of NAMES: "
             "cryptomatte/KEY/name, hash, conversion and manifest, KEY the first 7 hex digits of LAYER's hash "
             "(as limner's EXR has them for CryptoObject and CryptoMaterial).");
  module.def(
      "paints",
      [] {
        pybind11::list paints;
        for (const limner::Paint& paint : limner::builtin_paints()) {
          const limner::KmLayer layer = limner::km_layer(paint.K, paint.S, 1.0f);
          paints.append(pybind11::dict(
              pybind11::arg("name") = paint.name,
              pybind11::arg("over_white") = limner::format_hex_color(limner::km_over_paper(layer, limner::Rgb::Ones())),
              pybind11::arg("over_black") = limner::format_hex_color(limner::km_over_paper(layer, limner::Rgb::Zero()))));
        }
        return paints;
      },
      "The built-in Kubelka-Munk paints, in Curtis' order: name, and the colour of a layer of thickness 1 over "
      "white and over black paper (\"#rrggbb\", sRGB), as `limner paints` charts them.");
}
