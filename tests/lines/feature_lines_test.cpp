// Feature lines with known answers: a cube's creases on its projected edges
// and its hidden edges hidden, a sphere's silhouette the analytic circle as
// one closed chain, a torus' two contours seen from above.
#include "render/scene_lines.h"
#include "support/test_scene.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <string>

namespace limner {
namespace {

using testing::scene_from_json;

float distance_to_segment(const Vec2f& p, const Vec2f& a, const Vec2f& b) {
  const Vec2f ab = b - a;
  const float t = ab.squaredNorm() > 0.0f ? clamp01((p - a).dot(ab) / ab.squaredNorm()) : 0.0f;
  return (a + t * ab - p).norm();
}

float distance_to_stroke(const Vec2f& p, const Stroke& stroke) {
  float best = std::numeric_limits<float>::infinity();
  const size_t n = stroke.points.size();
  for (size_t i = 0; i + 1 < n; ++i) best = std::min(best, distance_to_segment(p, stroke.points[i], stroke.points[i + 1]));
  if (stroke.closed && n > 1) best = std::min(best, distance_to_segment(p, stroke.points[n - 1], stroke.points[0]));
  if (n == 1) best = (p - stroke.points[0]).norm();
  return best;
}

struct CubeEdge {
  Vec2f a, b;
  int front_faces = 0;  // of its two faces, how many face the eye
};

TEST(FeatureLines, CubeCreasesLieOnTheProjectedEdgesAndHiddenEdgesAreHidden) {
  const Vec3f eye(3.0f, 2.2f, 4.0f);
  const SceneDesc scene = scene_from_json(R"({
    "render": {"width": 240, "height": 180, "spp": 1},
    "camera": {"position": [3, 2.2, 4], "look_at": [0, 0, 0], "fov": 30},
    "objects": [{"name": "cube", "mesh": "builtin:cube", "style": "ink"}],
    "styles": {"ink": {"look": "lines", "lines": {"hidden": {"style": "faint"}}}}
  })");
  const RenderScene render_scene(scene);
  const Camera& camera = render_scene.camera();
  // The twelve edges of the cube of side 1.5, with the faces (normal ±axis) that meet there.
  std::vector<CubeEdge> edges;
  const float h = 0.75f;
  for (int axis = 0; axis < 3; ++axis)
    for (int s1 : {-1, 1})
      for (int s2 : {-1, 1}) {
        const int u = (axis + 1) % 3, v = (axis + 2) % 3;
        Vec3f a = Vec3f::Zero(), b = Vec3f::Zero();
        a[axis] = -h, b[axis] = h;
        a[u] = b[u] = float(s1) * h;
        a[v] = b[v] = float(s2) * h;
        CubeEdge edge{*camera.project(a), *camera.project(b), 0};
        // Face normal s1·e_u at the face u = s1·h, and s2·e_v at v = s2·h: front when eye is outside that plane.
        edge.front_faces = int(float(s1) * eye[u] > h) + int(float(s2) * eye[v] > h);
        edges.push_back(edge);
      }
  int hidden_edges = 0;
  for (const CubeEdge& edge : edges) hidden_edges += edge.front_faces == 0;
  ASSERT_EQ(hidden_edges, 3);

  const LineDrawing drawing = draw_scene_lines(render_scene, camera);
  ASSERT_FALSE(drawing.strokes.empty());
  std::vector<Vec2f> corners;
  for (const CubeEdge& edge : edges) corners.push_back(edge.a), corners.push_back(edge.b);
  auto near_corner = [&](const Vec2f& p) {
    for (const Vec2f& c : corners)
      if ((p - c).norm() < 1.5f) return true;
    return false;
  };
  for (const Stroke& stroke : drawing.strokes)
    for (const Vec2f& p : stroke.points) {
      float nearest_any = std::numeric_limits<float>::infinity();
      for (const CubeEdge& edge : edges) nearest_any = std::min(nearest_any, distance_to_segment(p, edge.a, edge.b));
      ASSERT_LE(nearest_any, 0.5f) << "stroke point " << p.transpose();
      if (near_corner(p)) continue;  // visibility changes at the corners, within half a pixel of them
      float best = std::numeric_limits<float>::infinity();
      const CubeEdge* nearest = nullptr;
      for (const CubeEdge& edge : edges) {
        if ((edge.front_faces == 0) != stroke.hidden) continue;
        const float d = distance_to_segment(p, edge.a, edge.b);
        if (d < best) best = d, nearest = &edge;
      }
      ASSERT_LE(best, 0.5f) << (stroke.hidden ? "hidden" : "visible") << " stroke point " << p.transpose();
      // An edge between two front faces is a crease; one between a front and a back face an occluding contour.
      if (!stroke.hidden && best < 0.01f && (p - nearest->a).norm() > 3.0f && (p - nearest->b).norm() > 3.0f)
        EXPECT_EQ(stroke.type, nearest->front_faces == 2 ? LineType::Crease : LineType::Silhouette) << p.transpose();
    }
  // Every edge is drawn, in the style its visibility asks for (away from the corners, where visibility changes).
  for (const CubeEdge& edge : edges) {
    const float length = (edge.b - edge.a).norm();
    for (float s = 3.0f; s < length - 3.0f; s += 2.0f) {
      const Vec2f p = edge.a + (s / length) * (edge.b - edge.a);
      float best = std::numeric_limits<float>::infinity();
      for (const Stroke& stroke : drawing.strokes)
        if (stroke.hidden == (edge.front_faces == 0)) best = std::min(best, distance_to_stroke(p, stroke));
      EXPECT_LE(best, 0.5f) << "edge point " << p.transpose() << (edge.front_faces == 0 ? " (hidden)" : " (visible)");
    }
  }
}

TEST(FeatureLines, SphereSilhouetteIsTheAnalyticCircleAsOneClosedChain) {
  // A unit sphere seen from distance d along the camera's axis: its contour is
  // the circle of angular radius asin(1/d), on the film a circle about the
  // centre of radius f·tan(asin(1/d)) with f = (height/2)/tan(fov/2).
  const SceneDesc scene = scene_from_json(R"({
    "render": {"width": 200, "height": 200, "spp": 1},
    "camera": {"position": [0.6, 1.3, 4.6], "look_at": [0, 0, 0], "fov": 40},
    "objects": [{"mesh": "builtin:sphere", "subdivision": 1, "style": "ink"}],
    "styles": {"ink": {"look": "lines"}}
  })");
  const RenderScene render_scene(scene);
  const LineDrawing drawing = draw_scene_lines(render_scene, render_scene.camera());
  const float d = Vec3f(0.6f, 1.3f, 4.6f).norm();
  const float f = 100.0f / std::tan(radians(20.0f));
  const float radius = f * std::tan(std::asin(1.0f / d));
  ASSERT_EQ(drawing.strokes.size(), 1u);
  const Stroke& stroke = drawing.strokes.front();
  EXPECT_EQ(stroke.type, LineType::Silhouette);
  EXPECT_TRUE(stroke.closed);
  EXPECT_FALSE(stroke.hidden);
  // Round the whole circle, at most a pixel apart.
  EXPECT_GE(stroke.points.size(), size_t(2.0f * kPi * radius));
  for (const Vec2f& p : stroke.points) EXPECT_NEAR((p - Vec2f(100.0f, 100.0f)).norm(), radius, 0.5f) << p.transpose();
}

TEST(FeatureLines, TorusFromAboveHasItsOuterAndInnerContoursBothVisible) {
  // Orthographic, straight down the torus' axis: contours where N is
  // horizontal, the circles of radius R + r and R − r (R = 1, r = 0.35).
  const SceneDesc scene = scene_from_json(R"({
    "render": {"width": 240, "height": 240, "spp": 1},
    "camera": {"type": "orthographic", "height": 3, "position": [0, 5, 0], "look_at": [0, 0, 0], "up": [0, 0, -1]},
    "objects": [{"mesh": "builtin:torus", "style": "ink"}],
    "styles": {"ink": {"look": "lines", "lines": {"hidden": {"style": "faint"}}}}
  })");
  const RenderScene render_scene(scene);
  const LineDrawing drawing = draw_scene_lines(render_scene, render_scene.camera());
  const float pixels_per_unit = 240.0f / 3.0f;
  std::vector<float> radii;
  for (const Stroke& stroke : drawing.strokes) {
    EXPECT_FALSE(stroke.hidden);
    EXPECT_TRUE(stroke.closed);
    float sum = 0.0f;
    for (const Vec2f& p : stroke.points) sum += (p - Vec2f(120.0f, 120.0f)).norm();
    const float mean = sum / float(stroke.points.size());
    for (const Vec2f& p : stroke.points) EXPECT_NEAR((p - Vec2f(120.0f, 120.0f)).norm(), mean, 0.5f);
    radii.push_back(mean);
  }
  ASSERT_EQ(radii.size(), 2u);
  std::sort(radii.begin(), radii.end());
  EXPECT_NEAR(radii[0], 0.65f * pixels_per_unit, 0.5f);
  EXPECT_NEAR(radii[1], 1.35f * pixels_per_unit, 0.5f);
}

TEST(FeatureLines, TorusSeenObliquelyHidesPartOfItsInnerContourBehindTheTube) {
  // From 25° above the equator plane the near half of the tube hides the
  // inner contour's near part, while the outer outline is seen all round.
  const SceneDesc scene = scene_from_json(R"({
    "render": {"width": 240, "height": 160, "spp": 1},
    "camera": {"type": "orthographic", "height": 2, "position": [0, 2.113, 4.532], "look_at": [0, 0, 0]},
    "objects": [{"mesh": "builtin:torus", "subdivision": 1, "style": "ink"}],
    "styles": {"ink": {"look": "lines", "lines": {"hidden": {"style": "faint"}}}}
  })");
  const RenderScene render_scene(scene);
  const Camera& camera = render_scene.camera();
  const LineDrawing drawing = draw_scene_lines(render_scene, camera);
  // The outer outline: the projection of the circle of radius R + r in the
  // equator plane, an ellipse of half-axes 1.35 and 1.35·sin 25°, seen from the side.
  const float ppu = 160.0f / 2.0f;
  int outer_visible = 0, outer_hidden = 0, hidden = 0;
  for (const Stroke& stroke : drawing.strokes)
    for (const Vec2f& p : stroke.points) {
      hidden += stroke.hidden;
      const Vec2f q = (p - Vec2f(120.0f, 80.0f)) / ppu;
      // The outer contour lies outside the ellipse of half-axes (1.35 − ε) and (1.35·sin 25° + 0.35·cos 25° − ε):
      const float ex = q.x() / 1.3f, ey = q.y() / (1.35f * std::sin(radians(25.0f)) + 0.3f);
      if (ex * ex + ey * ey > 1.0f) (stroke.hidden ? outer_hidden : outer_visible)++;
    }
  EXPECT_GT(outer_visible, 100);
  EXPECT_EQ(outer_hidden, 0);
  EXPECT_GT(hidden, 20);
}

TEST(FeatureLines, APlaneThroughASphereGivesTheirIntersectionCircle) {
  // The plane y = 0.3 cuts the unit sphere in the circle of radius √(1 − 0.3²),
  // seen from straight above as a circle of that radius about the centre.
  const SceneDesc scene = scene_from_json(R"({
    "render": {"width": 240, "height": 240, "spp": 1},
    "camera": {"type": "orthographic", "height": 3, "position": [0, 5, 0], "look_at": [0, 0, 0], "up": [0, 0, -1]},
    "objects": [{"name": "ball", "mesh": "builtin:sphere", "style": "ink"},
                {"name": "ground", "mesh": "builtin:plane", "transform": {"scale": 3, "translate": [0.013, 0.3, 0.007]}}],
    "styles": {"ink": {"look": "lines"}}
  })");
  const RenderScene render_scene(scene);
  const LineDrawing drawing = draw_scene_lines(render_scene, render_scene.camera());
  const float radius = std::sqrt(1.0f - 0.09f) * 240.0f / 3.0f;
  int intersections = 0;
  for (const Stroke& stroke : drawing.strokes) {
    if (stroke.type != LineType::Intersection) continue;
    ++intersections;
    EXPECT_TRUE(stroke.closed);
    EXPECT_FALSE(stroke.hidden);
    EXPECT_EQ(stroke.object, 0);  // drawn in the style of the object that asks for it
    EXPECT_GE(stroke.points.size(), size_t(2.0f * kPi * radius));
    for (const Vec2f& p : stroke.points) EXPECT_NEAR((p - Vec2f(120.0f, 120.0f)).norm(), radius, 0.5f) << p.transpose();
  }
  EXPECT_EQ(intersections, 1);
  // The sphere's own contour (its equator) lies under the plane: hidden, so not drawn.
  for (const Stroke& stroke : drawing.strokes) EXPECT_NE(stroke.type, LineType::Silhouette);
}

TEST(FeatureLines, TwoInterpenetratingSpheresMeetInTheirRadicalPlane) {
  // Unit sphere at the origin and one of radius 0.8 at (1.2, 0, 0) meet in the
  // circle x = (1.2² + 1 − 0.8²)/2.4 = 0.75, radius √(1 − 0.75²); seen along −Z
  // it is the segment x = 0.75, |y| ≤ 0.661, its front half visible.
  const SceneDesc scene = scene_from_json(R"({
    "render": {"width": 300, "height": 200, "spp": 1},
    "camera": {"type": "orthographic", "height": 2.5, "position": [0.5, 0, 5], "look_at": [0.5, 0, 0]},
    "objects": [{"mesh": "builtin:sphere", "style": "ink"},
                {"mesh": "builtin:sphere", "style": "ink", "transform": {"scale": 0.8, "translate": [1.2, 0, 0]}}],
    "styles": {"ink": {"look": "lines", "lines": {"hidden": {"style": "faint"}}}}
  })");
  const RenderScene render_scene(scene);
  const Camera& camera = render_scene.camera();
  const LineDrawing drawing = draw_scene_lines(render_scene, camera);
  const float ppu = 200.0f / 2.5f;
  const Vec2f top = *camera.project(Vec3f(0.75f, 0.6614f, 0.0f));
  int visible = 0;
  for (const Stroke& stroke : drawing.strokes) {
    if (stroke.type != LineType::Intersection) continue;
    for (const Vec2f& p : stroke.points) {
      EXPECT_NEAR(p.x(), top.x(), 0.5f) << p.transpose();
      EXPECT_LE(std::abs(p.y() - 100.0f), 0.6614f * ppu + 0.5f) << p.transpose();
      visible += !stroke.hidden;
    }
  }
  EXPECT_GT(visible, int(2.0f * 0.6614f * ppu * 0.9f));
}

// Two boxes touching along a face: every mesh edge of one that meets the
// other does so at its end point (the shared face's plane), so nothing
// crosses and there is no intersection line (the fix in c3f8f3e: a hit at an
// edge's end is no crossing). The first box pushed 0.3 into the second does
// cross it, in the square where the second's faces cut the first.
int intersection_strokes(float offset_x, float offset_y, float offset_z) {
  const std::string translate = "[" + std::to_string(offset_x) + ", " + std::to_string(offset_y) + ", " +
                                std::to_string(offset_z) + "]";
  const SceneDesc scene = scene_from_json(R"({
    "render": {"width": 240, "height": 180, "spp": 1},
    "camera": {"position": [3, 2.5, 5], "look_at": [0.75, 0, 0], "fov": 45},
    "objects": [{"name": "a", "mesh": "builtin:cube", "style": "ink"},
                {"name": "b", "mesh": "builtin:cube", "style": "ink", "transform": {"translate": )" + translate + R"(}}],
    "styles": {"ink": {"look": "lines", "lines": {"hidden": {"style": "faint"}}}}
  })");
  const RenderScene render_scene(scene);
  const LineDrawing drawing = draw_scene_lines(render_scene, render_scene.camera());
  int count = 0;
  for (const Stroke& stroke : drawing.strokes) count += stroke.type == LineType::Intersection;
  return count;
}

TEST(FeatureLines, BoxesTouchingAlongAFaceHaveNoIntersectionLine) {
  // builtin:cube is 1.5 on a side: a box moved by 1.5 along x shares the face x = 0.75.
  EXPECT_EQ(intersection_strokes(1.5f, 0.0f, 0.0f), 0);     // face to face, corner to corner
  EXPECT_EQ(intersection_strokes(1.5f, 0.4f, 0.3f), 0);     // offset: corners of each on the other's face
  EXPECT_GT(intersection_strokes(1.2f, 0.4f, 0.3f), 0);     // pushed 0.3 in: they cross
}

// A closed mesh wound inside out (its faces and normals inward, as some
// exporters write them) has the same lines as the mesh wound outward: the
// sphere's silhouette, visible, on the analytic circle (mesh_orientation.h).
TEST(FeatureLines, AnInsideOutSphereHasTheSameVisibleSilhouette) {
  SceneDesc scene = scene_from_json(R"({
    "render": {"width": 200, "height": 200, "spp": 1},
    "camera": {"type": "orthographic", "height": 3, "position": [0, 0, 5], "look_at": [0, 0, 0]},
    "objects": [{"mesh": "builtin:sphere", "subdivision": 1, "style": "ink", "transform": {"rotate": [17, 0, 0]}}],
    "styles": {"ink": {"look": "lines", "lines": {"hidden": {"style": "faint"}}}}
  })");
  auto inside_out = std::make_shared<TriangleMesh>(*scene.objects[0].mesh);
  for (Vec3i& t : inside_out->triangles) std::swap(t[1], t[2]);
  for (Vec3f& n : inside_out->normals) n = -n;
  scene.objects[0].mesh = inside_out;
  const RenderScene render_scene(scene);
  const LineDrawing drawing = draw_scene_lines(render_scene, render_scene.camera());
  ASSERT_EQ(drawing.strokes.size(), 1u);
  const Stroke& stroke = drawing.strokes[0];
  EXPECT_FALSE(stroke.hidden);
  EXPECT_TRUE(stroke.closed);
  for (const Vec2f& p : stroke.points) EXPECT_NEAR((p - Vec2f(100.0f, 100.0f)).norm(), 200.0f / 3.0f, 0.5f);
}

}  // namespace
}  // namespace limner
