// Coherent rays (issue 16): camera and shadow rays traced as Embree packets
// must meet exactly what the same rays traced one at a time meet, so the
// image is the same byte for byte. Checked ray by ray (every packet width,
// rays from all around the scene, misses, limited t ranges, rays starting
// inside objects) and on whole renders of the demo (watercolor, lines,
// paper), the painterly still life (see-through broken edges: rays go on
// behind a first surface) and a glTF BLEND quad over a backdrop (see-through
// shadows), for 1 and 2 threads and odd tile sizes, AOVs and ray counts included.
#include "core/random.h"
#include "material/material_test_files.h"
#include "render/light_sampling.h"
#include "render/ray_batch.h"
#include "render/renderer.h"
#include "scene/scene_loader.h"
#include "support/test_paths.h"
#include "support/test_scene.h"

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <limits>

namespace limner {
namespace {

using testing::scene_from_json;

bool same_hit(const RayHit& a, const RayHit& b) {
  if (a.hit != b.hit) return false;
  if (!a.hit) return true;
  return std::bit_cast<uint32_t>(a.t) == std::bit_cast<uint32_t>(b.t) && a.instance == b.instance &&
         a.triangle == b.triangle && std::bit_cast<uint32_t>(a.barycentric.x()) == std::bit_cast<uint32_t>(b.barycentric.x()) &&
         std::bit_cast<uint32_t>(a.barycentric.y()) == std::bit_cast<uint32_t>(b.barycentric.y());
}

// Rays toward the demo's objects from every side, a third of them with a
// finite far end, some starting inside the scene (t_near > 0), and a grid of
// camera rays (the coherent case).
std::vector<RayQuery> test_rays(const RenderScene& scene, int count) {
  std::vector<RayQuery> rays;
  HashRng rng(12345);
  const float scale = scene.scene_scale();
  for (int i = 0; i < count; ++i) {
    const Vec3f from = Vec3f(rng.next_float() - 0.5f, rng.next_float() - 0.5f, rng.next_float() - 0.5f) * 6.0f * scale;
    const Vec3f to = Vec3f(rng.next_float() - 0.5f, rng.next_float() - 0.5f, rng.next_float() - 0.5f) * 1.5f * scale;
    const Vec3f direction = (to - from).normalized();
    const float t_near = i % 5 == 0 ? rng.next_float() * scale : 0.0f;
    const float t_far = i % 3 == 0 ? t_near + rng.next_float() * 5.0f * scale : std::numeric_limits<float>::infinity();
    rays.push_back({from, direction, t_near, t_far});
  }
  const Camera& camera = scene.camera();
  for (int y = 0; y < 24; ++y)
    for (int x = 0; x < 32; ++x) {
      const Ray ray = camera.generate_ray(float(x) * camera.width() / 32.0f, float(y) * camera.height() / 24.0f);
      rays.push_back({ray.origin, ray.direction, 0.0f, std::numeric_limits<float>::infinity()});
    }
  return rays;
}

TEST(RayPackets, EveryPacketWidthMeetsWhatSingleRaysMeet) {
  const SceneDesc desc = scene_from_json(demo_scene_json(), {"render.width=64", "render.height=48"});
  const RenderScene scene(desc, RenderSceneOptions{"phong"});  // the demo's geometry, without watercolor's preparation
  const std::vector<RayQuery> rays = test_rays(scene, 3001);  // not a multiple of any width: partial packets
  const EmbreeScene& embree = scene.embree();
  int hits = 0, blocked = 0;
  std::vector<RayHit> single(rays.size());
  std::vector<uint8_t> single_occluded(rays.size());
  for (size_t i = 0; i < rays.size(); ++i) {
    single[i] = embree.intersect(rays[i].origin, rays[i].direction, rays[i].t_near, rays[i].t_far);
    single_occluded[i] = embree.occluded(rays[i].origin, rays[i].direction, rays[i].t_near, rays[i].t_far);
    hits += single[i].hit;
    blocked += single_occluded[i];
  }
  // Both cases are well represented, else the comparison proves little.
  EXPECT_GT(hits, 500);
  EXPECT_LT(hits, int(rays.size()) - 500);
  EXPECT_EQ(hits, blocked);
  for (int width : kRayPacketWidths) {
    std::vector<RayHit> packed(rays.size());
    std::vector<uint8_t> occluded(rays.size(), 2);
    embree.intersect_packets(rays, packed, width);
    embree.occluded_packets(rays, occluded, width);
    int differing = 0;
    for (size_t i = 0; i < rays.size(); ++i) {
      if (!same_hit(single[i], packed[i]) || occluded[i] != single_occluded[i]) ++differing;
    }
    EXPECT_EQ(differing, 0) << "width " << width;
  }
  EXPECT_GE(embree.native_packet_width(), 4);  // this machine's Embree traces packets
}

// A batch's first hits and its lights (shadow rays traced as packets) equal
// the single-ray path's: intersect() and sample_lights() at the same point.
TEST(RayPackets, ABatchGivesTheLightsSampleLightsGives) {
  const SceneDesc desc = scene_from_json(demo_scene_json(), {"render.width=64", "render.height=48"});
  const RenderScene scene(desc, RenderSceneOptions{"phong"});  // the demo's geometry, without watercolor's preparation
  RayBatch batch;
  const Camera& camera = scene.camera();
  for (int y = 0; y < 48; ++y)
    for (int x = 0; x < 64; ++x) batch.add(camera.generate_ray(float(x) + 0.5f, float(y) + 0.5f));
  batch.trace(scene, 8, true);
  std::vector<LightSample> lights;
  int shadowed = 0, lit = 0;
  for (size_t i = 0; i < batch.size(); ++i) {
    const Ray& ray = batch.ray(i);
    const RayHit hit = scene.embree().intersect(ray.origin, ray.direction, 0.0f, std::numeric_limits<float>::infinity());
    ASSERT_TRUE(same_hit(hit, batch.hit(i))) << i;
    if (!hit.hit) continue;
    const int rays = sample_lights(scene, ray.origin + hit.t * ray.direction, geometric_normal_facing(scene, ray, hit), lights);
    EXPECT_EQ(rays, batch.shadow_rays(i));
    for (size_t l = 0; l < lights.size(); ++l) {
      const LightSample& a = lights[l];
      const LightSample& b = batch.lights(i)[l];
      EXPECT_EQ(a.visibility, b.visibility);
      EXPECT_TRUE(a.L == b.L && (a.radiance == b.radiance).all() && a.ambient == b.ambient && a.light_index == b.light_index);
      if (!a.ambient && a.L.dot(geometric_normal_facing(scene, ray, hit)) > 0.0f) (a.visibility > 0.0f ? lit : shadowed)++;
    }
  }
  EXPECT_GT(shadowed, 5);  // the teapot's shadow on the ground
  EXPECT_GT(lit, 200);
}

void expect_same_render(const RenderScene& scene, std::vector<std::string> aovs, const std::string& what) {
  RenderOptions options;
  options.aovs = std::move(aovs);
  options.threads = 1;
  options.ray_packet_width = 1;
  RenderStats single_stats;
  const ImageBuffer single = render_image(scene, options, &single_stats);
  for (int width : {0, 4, 8, 16}) {
    for (int threads : {1, 2}) {
      options.ray_packet_width = width;
      options.threads = threads;
      options.tile_size = threads == 2 ? 7 : 32;  // odd tiles: a strip of one row at the bottom
      RenderStats stats;
      const ImageBuffer packed = render_image(scene, options, &stats);
      ASSERT_EQ(single.channel_names(), packed.channel_names());
      EXPECT_TRUE(single.data() == packed.data()) << what << ": width " << width << ", " << threads << " threads";
      EXPECT_EQ(single_stats.camera_rays, stats.camera_rays) << what;
      EXPECT_EQ(single_stats.shadow_rays, stats.shadow_rays) << what;
    }
  }
}

TEST(RayPackets, TheDemoIsTheSameImageWithPackets) {
  // 16 spp: adaptive sampling's two passes; watercolor, its media passes, paper and lines.
  const SceneDesc desc = scene_from_json(demo_scene_json(), {"render.width=72", "render.height=54", "render.spp=16"});
  expect_same_render(RenderScene(desc), {"N", "Z", "objectid", "CryptoObject"}, "demo");
}

TEST(RayPackets, ThePainterlyStillLifeIsTheSameImageWithPackets) {
  const SceneDesc desc = load_scene_file(testing::source_dir() / "examples/painterly/still-life.json",
                                         {"render.width=80", "render.height=45", "render.spp=4"});
  expect_same_render(RenderScene(desc), {"painterly_uv"}, "still life");
}

TEST(RayPackets, SeeThroughShadowsAreTheSameWithPackets) {
  const auto dir = testing::material_test_dir("packets");
  nlohmann::json material = {{"name", "glass"}, {"pbrMetallicRoughness", {{"baseColorFactor", {0.9, 0.1, 0.1, 0.3}}}},
                             {"alphaMode", "BLEND"}};
  const auto quad = testing::write_textured_quad(dir / "glass.gltf", material);
  const SceneDesc desc = scene_from_json(R"({
    "render": {"width": 40, "height": 40, "spp": 4},
    "camera": {"position": [1.5, 1, 5], "look_at": [0, 0, -1], "fov": 50},
    "lights": [{"type": "directional", "direction": [-0.3, -0.2, -1]}, {"type": "point", "position": [2, 2, 3], "intensity": 9},
               {"type": "ambient", "intensity": 0.2}],
    "objects": [{"mesh": ")" + quad.string() + R"(", "style": "s"},
                {"mesh": "builtin:cube", "style": "s", "transform": {"translate": [0, 0, -3], "scale": [3, 3, 0.5]}}],
    "styles": {"s": {"look": "phong"}}})");
  expect_same_render(RenderScene(desc), {}, "BLEND quad");
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace limner
