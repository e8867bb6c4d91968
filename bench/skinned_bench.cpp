// make bench: the per-frame cost of a skinned mesh against the same mesh
// rigid, in the watercolor look (docs/animation.md#skinned-character).
//
// A tube of 50 000 triangles (250 rings of 100 vertices, radius 0.3, 4 high)
// on a chain of five joints, each vertex blended between its two nearest
// joints; the clip bends every joint about Z by ±12° over 48 frames keyed at
// f/24 s. The rigid file has the same mesh without a skin and turns its node
// about Y instead. Both are rendered for 48 frames at 480×360, 1 spp, with
// --look watercolor, each frame loaded, prepared and rendered exactly as
// `limner render --frames` does (files are not written). The skinned frames
// redo the skinning, the vertex normals and the ray-tracing structure; the
// watercolor preparation (curvature, direction field, LIC textures) is made
// once on the rest pose for both. Reports the mean of frames 2–48 for each
// and their ratio (the target is ≤ 1.5).
#include "../tests/support/gltf_builder.h"
#include "bench_timing.h"
#include "look/surface_preparation.h"
#include "render/embree_mesh_cache.h"
#include "render/render_mesh_cache.h"
#include "render/renderer.h"
#include "scene/scene_loader.h"

#include <tbb/info.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <numbers>
#include <unistd.h>

namespace {

using namespace limner;
using bench::seconds_since;
using Json = nlohmann::json;

constexpr int kRings = 251, kAround = 100, kJoints = 5, kFrames = 48;

std::filesystem::path write_tube(bool skinned) {
  testing::GltfBuilder b;
  std::vector<float> positions, normals, weights;
  std::vector<uint8_t> joints;
  std::vector<uint32_t> indices;
  for (int i = 0; i < kRings; ++i) {
    const float y = 4.0f * float(i) / float(kRings - 1);
    const float segment = y / 4.0f * float(kJoints - 1);
    const int j0 = std::min(int(segment), kJoints - 2);
    const float w1 = segment - float(j0);
    for (int k = 0; k < kAround; ++k) {
      const float phi = 2.0f * float(std::numbers::pi) * float(k) / float(kAround);
      positions.insert(positions.end(), {0.3f * std::sin(phi), y, 0.3f * std::cos(phi)});
      normals.insert(normals.end(), {std::sin(phi), 0.0f, std::cos(phi)});
      joints.insert(joints.end(), {uint8_t(j0), uint8_t(j0 + 1), 0, 0});
      weights.insert(weights.end(), {1.0f - w1, w1, 0.0f, 0.0f});
      if (i + 1 < kRings) {
        const uint32_t a = uint32_t(i * kAround + k), bb = uint32_t(i * kAround + (k + 1) % kAround);
        indices.insert(indices.end(), {a, bb, a + kAround, bb, bb + kAround, a + kAround});
      }
    }
  }
  Json attributes = {{"POSITION", b.add_vec3(positions)}, {"NORMAL", b.add_vec3(normals)}};
  if (skinned) {
    attributes["JOINTS_0"] =
        b.add_accessor(b.add_view(joints.data(), joints.size()), 0, testing::kGltfUnsignedByte, joints.size() / 4, "VEC4");
    attributes["WEIGHTS_0"] = b.add_floats(weights, "VEC4");
  }
  b.add_mesh("tube", {{"attributes", attributes}, {"indices", b.add_indices(indices, testing::kGltfUnsignedInt)}});
  std::vector<float> times;
  for (int f = 1; f <= kFrames; ++f) times.push_back(float(f) / 24.0f);
  const int input = b.add_floats(times, "SCALAR");
  auto turning = [&](const Vec3f& axis, float degrees, float phase) {
    std::vector<float> values;
    for (int f = 1; f <= kFrames; ++f) {
      const float angle = degrees * std::sin(2.0f * float(std::numbers::pi) * float(f - 1) / kFrames + phase);
      const Eigen::Quaternionf q(Eigen::AngleAxisf(angle * float(std::numbers::pi) / 180.0f, axis));
      values.insert(values.end(), {q.x(), q.y(), q.z(), q.w()});
    }
    return b.add_floats(values, "VEC4");
  };
  Json samplers = Json::array(), channels = Json::array();
  if (skinned) {
    Json nodes = Json::array({{{"name", "tube"}, {"mesh", 0}, {"skin", 0}}});
    std::vector<float> inverse_bind;
    for (int j = 0; j < kJoints; ++j) {
      Json joint = {{"name", "joint " + std::to_string(j)}, {"translation", {0, j == 0 ? 0.0 : 1.0, 0}}};
      if (j + 1 < kJoints) joint["children"] = {j + 2};
      nodes.push_back(joint);
      inverse_bind.insert(inverse_bind.end(), {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, -float(j), 0, 1});
      if (j > 0) {
        samplers.push_back({{"input", input}, {"output", turning(Vec3f::UnitZ(), 12.0f, 0.7f * float(j))}});
        channels.push_back({{"sampler", samplers.size() - 1}, {"target", {{"node", j + 1}, {"path", "rotation"}}}});
      }
    }
    b.doc["nodes"] = nodes;
    b.doc["skins"] = Json::array({{{"joints", {1, 2, 3, 4, 5}}, {"inverseBindMatrices", b.add_accessor(b.add_view(inverse_bind.data(), inverse_bind.size() * 4), 0, testing::kGltfFloat, kJoints, "MAT4")}}});
    b.set_scene({0, 1});
  } else {
    b.doc["nodes"] = Json::array({{{"name", "tube"}, {"mesh", 0}}});
    samplers.push_back({{"input", input}, {"output", turning(Vec3f::UnitY(), 30.0f, 0.0f)}});
    channels.push_back({{"sampler", 0}, {"target", {{"node", 0}, {"path", "rotation"}}}});
    b.set_scene({0});
  }
  b.doc["animations"] = Json::array({{{"name", "move"}, {"samplers", samplers}, {"channels", channels}}});
  const auto folder = std::filesystem::temp_directory_path() / ("limner-skinned-bench-" + std::to_string(::getpid()));
  std::filesystem::create_directories(folder);
  return b.write_gltf(folder / (skinned ? "skinned.gltf" : "rigid.gltf"));
}

struct Times {
  double first = 0.0, mean = 0.0, load = 0.0, prepare = 0.0, render = 0.0;
};

Times run(const std::filesystem::path& file) {
  const std::vector<std::string> overrides = {"render.width=480", "render.height=360", "render.spp=1",
                                              "camera={\"position\": [3, 2.5, 6], \"look_at\": [0, 2, 0]}"};
  const std::shared_ptr<JsonDocument> base = read_scene_document(file);
  clear_surface_cache();
  clear_render_mesh_cache();
  clear_embree_mesh_cache();
  RenderSceneOptions scene_options;
  scene_options.look_override = "watercolor";
  Times times;
  for (int frame = 1; frame <= kFrames; ++frame) {
    auto start = bench::Clock::now();
    const SceneDesc scene = load_scene_document(std::make_shared<JsonDocument>(*base), overrides, double(frame));
    const double load = seconds_since(start);
    start = bench::Clock::now();
    const RenderScene render_scene(scene, scene_options);
    const double prepare = seconds_since(start);
    start = bench::Clock::now();
    const ImageBuffer image = render_image(render_scene, RenderOptions{});
    const double render = seconds_since(start);
    if (frame == 1) {
      times.first = load + prepare + render;
      continue;
    }
    const double share = 1.0 / double(kFrames - 1);
    times.load += load * share;
    times.prepare += prepare * share;
    times.render += render * share;
    times.mean += (load + prepare + render) * share;
  }
  return times;
}

}  // namespace

int main() {
  const Times rigid = run(write_tube(false));
  const Times skinned = run(write_tube(true));
  std::printf("skinned vs rigid: a 50000-triangle tube, watercolor, %d frames, 480x360, 1 spp, %d threads\n", kFrames,
              tbb::info::default_concurrency());
  for (const auto& [name, t] : {std::pair{"rigid  ", rigid}, std::pair{"skinned", skinned}})
    std::printf("  %s: first frame %7.1f ms; frames 2-%d mean %7.1f ms (load %.1f, prepare %.1f, render %.1f)\n", name,
                t.first * 1e3, kFrames, t.mean * 1e3, t.load * 1e3, t.prepare * 1e3, t.render * 1e3);
  std::printf("  skinned / rigid per frame: %.2f (target <= 1.5)\n", skinned.mean / rigid.mean);
  return 0;
}
