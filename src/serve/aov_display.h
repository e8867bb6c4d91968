// An AOV as a picture for the preview: the film's channels of one AOV mapped
// into displayable colours, returned as linear RGBA (opaque) so that the usual
// PNG writer's sRGB encoding gives the mapped values on screen.
#pragma once

#include "io/image_buffer.h"
#include "look/look.h"

namespace limner {

// Vectors: 0.5 + 0.5·v when every component lies in [−1, 1] (normals,
// directions), else each component normalised over the image; UV: the
// fractional parts as red and green; objectid: a distinct colour per object;
// other scalars and colours: normalised to the image's range (colours kept as
// they are when already in [0, 1]). Pixels no object covers are dark grey.
ImageBuffer aov_display_image(const ImageBuffer& film, const AovChannel& channel);

}  // namespace limner
