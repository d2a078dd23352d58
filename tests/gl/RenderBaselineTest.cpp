// Rendering regressions: a fixed mesh and camera rendered offscreen (lit, heat map, wireframe)
// must match the committed baselines within a tolerance; the viewport widget draws the mesh.
#include <QOpenGLContext>
#include <gtest/gtest.h>

#include "GlFixtures.h"
#include "viewport/OffscreenRenderer.h"
#include "viewport/Viewport.h"

using namespace parley::widgets;
using namespace parley::widgets::testing;

namespace {
Camera fixedCamera(const parley::Mesh& m) {
    Camera cam;
    const Bounds b = boundsOf(m.positions.data(), m.vertexCount());
    cam.frame(b.center, b.radius);
    cam.setOrientation(0.5f, 0.3f);
    return cam;
}
}  // namespace

TEST(RenderBaseline, LitHeatAndWireframe) {
    PARLEY_REQUIRE_DISPLAY();
    OffscreenRenderer r;
    ASSERT_TRUE(r.isValid()) << r.error().toStdString();
    const parley::Mesh mesh = bumpySphere(24, 32);
    r.setMesh(mesh);
    const Camera cam = fixedCamera(mesh);
    RenderStyle lit;
    expectMatchesBaseline(r.render(nullptr, {}, cam, {192, 192}, lit), QStringLiteral("sphere_lit"));

    std::vector<float> height(mesh.vertexCount());
    for (std::size_t v = 0; v < height.size(); ++v) height[v] = mesh.positions[v * 3 + 1] + 0.11f;
    RenderStyle heat;
    heat.shading = RenderStyle::Shading::Heat;
    heat.scalarMax = 0.22f;
    expectMatchesBaseline(r.render(nullptr, height, cam, {192, 192}, heat), QStringLiteral("sphere_heat"));

    RenderStyle wire;
    wire.wireframe = true;
    expectMatchesBaseline(r.render(nullptr, {}, cam, {192, 192}, wire), QStringLiteral("sphere_wire"));
}

TEST(RenderBaseline, DeformedFrameDiffersFromRestPose) {
    PARLEY_REQUIRE_DISPLAY();
    OffscreenRenderer r;
    ASSERT_TRUE(r.isValid()) << r.error().toStdString();
    const parley::Mesh mesh = bumpySphere(24, 32);
    r.setMesh(mesh);
    const Camera cam = fixedCamera(mesh);
    const QImage rest = r.render(nullptr, {}, cam, {128, 128}, {});
    std::vector<float> squashed = mesh.positions;
    for (std::size_t v = 0; v < mesh.vertexCount(); ++v) squashed[v * 3 + 1] *= 0.5f;
    const QImage deformed = r.render(squashed.data(), {}, cam, {128, 128}, {});
    EXPECT_GT(compareImages(rest, deformed).badFraction, 0.05);  // the per-frame upload took effect
    const QImage again = r.render(mesh.positions.data(), {}, cam, {128, 128}, {});
    EXPECT_LT(compareImages(rest, again).meanAbs, 0.01);  // and back
}

TEST(Viewport, DrawsTheMesh) {
    PARLEY_REQUIRE_DISPLAY();
    Viewport view;
    view.resize(320, 240);
    view.setOverlayVisible(false);
    view.setMesh(std::make_shared<parley::Mesh>(bumpySphere(16, 24)));
    view.show();
    const QImage withMesh = view.grabFramebuffer();
    ASSERT_FALSE(withMesh.isNull());
    EXPECT_TRUE(view.hasDrawnMesh());
    // The centre shows the lit surface, brighter than the dark background corner.
    const QColor centre = withMesh.pixelColor(withMesh.width() / 2, withMesh.height() / 2);
    const QColor corner = withMesh.pixelColor(2, withMesh.height() - 3);
    EXPECT_GT(centre.lightness(), corner.lightness() + 40);
}

TEST(Viewport, DrawsTheOverlayOverTheScene) {
    PARLEY_REQUIRE_DISPLAY();
    Viewport view;
    view.resize(320, 240);
    view.setMesh(std::make_shared<parley::Mesh>(bumpySphere(16, 24)));
    view.show();
    view.setOverlayVisible(false);
    const QImage bare = view.grabFramebuffer();
    view.setOverlayVisible(true);
    const QImage labelled = view.grabFramebuffer();
    // The mode label sits in the top-left corner, the vertex count bottom-left.
    EXPECT_GT(compareImages(bare.copy(0, 0, 120, 40), labelled.copy(0, 0, 120, 40)).badFraction, 0.02);
    EXPECT_GT(compareImages(bare.copy(0, 200, 200, 40), labelled.copy(0, 200, 200, 40)).badFraction, 0.02);
}
