// The twelve watercolour pigments measured by Curtis et al. 1997 (Fig. 5),
// named as in reference/curtis_pigments.json: quinacridone_rose, indian_red,
// cadmium_yellow, hookers_green, cerulean_blue, burnt_umber, cadmium_red,
// brilliant_orange, hansa_yellow, phthalo_green, french_ultramarine,
// interference_lilac.
#pragma once

#include "pigment/paint.h"

#include <string>
#include <vector>

namespace limner {

// In the order of Curtis' figure.
const std::vector<Paint>& builtin_paints();
// nullptr when there is no built-in paint of that name.
const Paint* find_builtin_paint(const std::string& name);

}  // namespace limner
