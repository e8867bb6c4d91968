// The slow phases poll the process-wide stop request (core/stop_request.h)
// that SIGINT/SIGTERM set: with the request set, each throws StopRequested
// instead of running to its end, and once cleared the same work succeeds. (The
// signals themselves, through the binary: tests/app/bad_input_campaign_test.cpp.)
#include "core/stop_request.h"
#include "geometry/loop_subdivision.h"
#include "look/surface_preparation.h"
#include "render/embree_scene.h"
#include "render/renderer.h"
#include "render/scene_lines.h"
#include "scene/builtin_meshes.h"
#include "support/test_scene.h"

#include <gtest/gtest.h>

#include <signal.h>

#include <atomic>
#include <cstdint>

namespace limner {
namespace {

using testing::scene_from_json;

// Each test starts with nothing prepared, so the work it expects to stop is
// not skipped because an earlier test in this process cached it.
class StopRequest : public ::testing::Test {
 protected:
  void SetUp() override {
    clear_stop_request();
  }
  void TearDown() override { clear_stop_request(); }
};

const char* kWatercolorTeapot = R"({
  "render": {"width": 32, "height": 24, "spp": 1, "paper": {"grain": {"size": 3}}},
  "objects": [{"mesh": "builtin:teapot", "subdivision": 1, "style": "wash"}],
  "styles": {"wash": {"look": "watercolor"}}
})";

const char* kLinedCube = R"({
  "render": {"width": 32, "height": 24, "spp": 1},
  "objects": [{"mesh": "builtin:cube", "style": "ink"}],
  "styles": {"ink": {"look": "lines", "lines": {"width": 2}}}
})";

TEST_F(StopRequest, SubdivisionStops) {
  const auto cube = builtin_mesh("cube", {});
  request_stop(SIGINT);
  EXPECT_THROW(loop_subdivide(*cube, 2), StopRequested);
  clear_stop_request();
  EXPECT_EQ(loop_subdivide(*cube, 2).triangle_count(), 12u * 16u);  // each level splits a triangle in four
}

TEST_F(StopRequest, ABvhBuildStops) {
  const auto teapot = builtin_mesh("teapot", {});
  request_stop(SIGTERM);
  EXPECT_THROW(EmbreeMeshScene(shared_embree_device(), *teapot), StopRequested);
  clear_stop_request();
  // The cancelled build left no error behind on the shared device.
  EXPECT_NO_THROW(EmbreeMeshScene(shared_embree_device(), *teapot));
}

// Subdivision, curvature, the direction field, streamlines and LIC textures,
// the BVH: whichever runs first sees the request.
TEST_F(StopRequest, PreparingAWatercolorSceneStops) {
  const SceneDesc scene = scene_from_json(kWatercolorTeapot);
  request_stop(SIGINT);
  EXPECT_THROW(RenderScene{scene}, StopRequested);
  clear_stop_request();
  EXPECT_NO_THROW(RenderScene{scene});
}

// The tile loop polls RenderOptions::cancelled (the app's handler answers it);
// a render without one still stops in the image-space passes after the tiles.
TEST_F(StopRequest, TheMediaPassesAfterTheTilesStop) {
  const SceneDesc scene = scene_from_json(kWatercolorTeapot);
  const RenderScene render_scene(scene);
  (void)render_image(render_scene, RenderOptions{});  // streamlines made lazily by shading exist from here on
  request_stop(SIGINT);
  EXPECT_THROW(render_image(render_scene, RenderOptions{}), StopRequested);
}

TEST_F(StopRequest, LineExtractionStops) {
  const SceneDesc scene = scene_from_json(kLinedCube);
  const RenderScene render_scene(scene);
  request_stop(SIGTERM);
  EXPECT_THROW(draw_scene_lines(render_scene, render_scene.camera()), StopRequested);
  clear_stop_request();
  EXPECT_FALSE(draw_scene_lines(render_scene, render_scene.camera()).strokes.empty());
}

// The tile loop itself stops through RenderOptions::cancelled within a pixel,
// not at the end of a tile: asked to stop at its fourth poll, the render
// finishes no tile (a tile is 1024 pixels), though each of this frame's
// pixels takes 65536 samples.
TEST_F(StopRequest, AFrameOfManySamplesStopsWithinAPixel) {
  const SceneDesc scene = scene_from_json(kLinedCube);
  const RenderScene render_scene(scene);
  RenderOptions options;
  options.spp = 65536;
  options.width = 256;
  options.height = 256;
  std::atomic<int> polls{0};
  std::atomic<int64_t> pixels_finished{0};
  options.cancelled = [&polls] { return ++polls > 3; };
  options.on_progress = [&pixels_finished](int64_t pixels) { pixels_finished += pixels; };
  EXPECT_THROW(render_image(render_scene, options), RenderCancelled);
  EXPECT_EQ(pixels_finished.load(), 0);
}

}  // namespace
}  // namespace limner
