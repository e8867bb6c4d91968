// The image-space passes around render_image's tile loop (see frame_passes.h).
#include "render/frame_passes.h"

#include "render/film_storage.h"

#include <tbb/parallel_for.h>

#include <algorithm>

namespace limner {

namespace {

bool contains(const std::vector<std::string>& names, const std::string& name) {
  return std::find(names.begin(), names.end(), name) != names.end();
}

std::vector<std::vector<MediaLayer>> object_media_layers(const RenderScene& scene) {
  std::vector<std::vector<MediaLayer>> layers;
  for (const RenderObject& object : scene.objects()) layers.push_back(object.look->media_layers());
  return layers;
}

}  // namespace

std::vector<std::string> frame_pass_aov_names(const RenderScene& scene) {
  if (!scene.desc().render.effects) return {};
  MediaFrame frame;
  frame.object_layers = object_media_layers(scene);
  return media_aov_names(media_layer_count(frame));
}

float resolved_background_alpha(const RenderScene& scene) {
  if (scene.desc().render.background_alpha) return *scene.desc().render.background_alpha;
  for (const Look* look : scene.looks())
    if (look->name() != "phong") return 1.0f;
  return 0.0f;
}

FramePlan plan_frame(const RenderScene& scene, const RenderOptions& options, const RenderSettings& settings) {
  FramePlan plan;
  plan.media.settings = &settings;
  plan.media.background_alpha = resolved_background_alpha(scene);
  plan.media.pixel_scale = float(scene.desc().render.width) / float(settings.width);
  plan.media.solo_layer = options.solo_layer;
  plan.media.cache = &scene.cache();
  if (settings.effects) plan.media.object_layers = object_media_layers(scene);
  const std::vector<std::string> media_names = frame_pass_aov_names(scene);
  plan.film_aovs = options.aovs;
  for (const std::string& name : options.aovs)
    if (contains(media_names, name)) plan.media_aovs.push_back(name);
  const int layer_count = media_layer_count(plan.media);
  if (layer_count > 0)
    for (const std::string& name : media_input_aovs(plan.media))
      if (!contains(plan.film_aovs, name)) {
        plan.film_aovs.push_back(name);
        plan.extra_inputs = true;
      }
  return plan;
}

ImageBuffer finish_frame(ImageBuffer film, const FramePlan& plan, const std::vector<std::string>& channel_names) {
  run_media_passes(film, plan.media);
  if (film.channel_names() == channel_names) {
    composite_background(film, plan.media);
    return film;
  }
  ImageBuffer image;
  {
    const PassClock clock(plan.media.pass_seconds, "channels");
    image = ImageBuffer(film.width(), film.height(), channel_names);
    std::vector<int> source;
    for (const std::string& name : channel_names) source.push_back(film.channel_index(name));
    tbb::parallel_for(0, film.height(), [&](int y) {
      for (int x = 0; x < film.width(); ++x) {
        const float* from = film.pixel(x, y);
        float* to = image.pixel(x, y);
        for (size_t c = 0; c < source.size(); ++c) to[c] = from[source[c]];
      }
    });
    keep_film_storage(film.release_storage());
  }
  // After the copy: the background streams the narrower image, not the wide film.
  composite_background(image, plan.media);
  return image;
}

}  // namespace limner
