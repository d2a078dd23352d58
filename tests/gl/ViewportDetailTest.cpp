// The viewport draws a big mesh's level of detail while its picture moves (playback, a drag) and
// the full mesh once it is still, in every shading mode; nothing of the kind when it is turned off
// or for a mesh that draws fast enough in full (issue 17).
#include <QElapsedTimer>
#include <QTest>
#include <gtest/gtest.h>

#include "GlFixtures.h"
#include "parley/base/VertexSequence.h"
#include "viewport/Viewport.h"

using namespace parley::widgets;
using namespace parley::widgets::testing;

namespace {

// Sets the process-wide policy for one test.
class PolicyGuard {
public:
    explicit PolicyGuard(Viewport::DetailPolicy policy) { Viewport::setDetailPolicy(policy); }
    ~PolicyGuard() { Viewport::setDetailPolicy(Viewport::DetailPolicy::Automatic); }
};

// Three frames of a sphere breathing in and out.
std::shared_ptr<parley::VertexSequence> breathing(const parley::Mesh& mesh) {
    auto seq = std::make_shared<parley::VertexSequence>(3, mesh.vertexCount(), 30.0);
    for (std::size_t t = 0; t < 3; ++t)
        for (std::size_t i = 0; i < mesh.positions.size(); ++i)
            seq->frame(t)[i] = mesh.positions[i] * (1.f + 0.05f * float(t));
    return seq;
}

// Grabs frames until the settle timer has brought the full mesh back (a busy machine may be late).
QImage grabWhenStill(Viewport& view) {
    QElapsedTimer clock;
    clock.start();
    QImage image = view.grabFramebuffer();
    while (view.drewLevelOfDetail() && clock.elapsed() < 10000) {
        QTest::qWait(50);
        image = view.grabFramebuffer();
    }
    return image;
}

}  // namespace

TEST(ViewportDetail, DrawsTheLevelOfDetailWhileMovingAndTheFullMeshWhenStill) {
    PARLEY_REQUIRE_DISPLAY();
    const PolicyGuard policy(Viewport::DetailPolicy::Always);
    Viewport view;
    view.resize(320, 240);
    view.setOverlayVisible(false);
    view.setMotionTimings(60000, 200);  // every change after the first is motion, however busy the machine
    const auto mesh = std::make_shared<parley::Mesh>(bumpySphere(160, 200));  // 32k vertices
    view.setMesh(mesh);
    view.show();
    view.grabFramebuffer();  // the first paint starts the build
    ASSERT_TRUE(view.waitForLevelOfDetail(120000));
    ASSERT_TRUE(view.hasLevelOfDetail());
    EXPECT_LT(view.levelOfDetailVertices(), mesh->vertexCount() * 3 / 4);
    view.setMesh(mesh);  // the same template again (a project reopened): no new build
    EXPECT_TRUE(view.hasLevelOfDetail());

    view.setAnimation(breathing(*mesh));
    view.grabFramebuffer();
    EXPECT_FALSE(view.drewLevelOfDetail());  // one change is a step, drawn in full at once
    for (const bool heat : {false, true}) {
        SCOPED_TRACE(heat ? "motion heat map" : "shaded");
        view.setDisplayMode(heat ? Viewport::DisplayMode::MotionHeat : Viewport::DisplayMode::Shaded);
        view.setFrame(2);
        view.setFrame(1);  // a second change soon after: motion
        const QImage moving = view.grabFramebuffer();
        EXPECT_TRUE(view.drewLevelOfDetail());
        const QImage still = grabWhenStill(view);
        EXPECT_FALSE(view.drewLevelOfDetail());
        // The same frame, the same colours: the LOD is a faithful stand-in.
        const ImageDiff d = compareImages(moving, still);
        EXPECT_LT(d.meanAbs, 2.0);
        EXPECT_LT(d.badFraction, 0.02);
    }
    view.setWireframe(true);
    view.setFrame(2);
    view.setFrame(1);
    view.grabFramebuffer();
    EXPECT_TRUE(view.drewLevelOfDetail());
    view.setWireframe(false);
    grabWhenStill(view);
    // Painting picks the full mesh's vertices: it is shown even while the picture moves.
    view.setPaintMode(true);
    view.setFrame(2);
    view.setFrame(1);
    view.grabFramebuffer();
    EXPECT_FALSE(view.drewLevelOfDetail());
}

TEST(ViewportDetail, BuildsNoLevelOfDetailWhenTurnedOffOrForASmallMesh) {
    PARLEY_REQUIRE_DISPLAY();
    for (const bool big : {true, false}) {
        const PolicyGuard policy(big ? Viewport::DetailPolicy::Off : Viewport::DetailPolicy::Always);
        Viewport view;
        view.resize(320, 240);
        view.setMotionTimings(60000, 200);
        const auto mesh = std::make_shared<parley::Mesh>(big ? bumpySphere(160, 200) : bumpySphere(60, 80));
        view.setMesh(mesh);
        view.show();
        view.grabFramebuffer();
        ASSERT_TRUE(view.waitForLevelOfDetail(120000));
        EXPECT_FALSE(view.hasLevelOfDetail());
        view.setAnimation(breathing(*mesh));
        view.setFrame(1);
        view.grabFramebuffer();
        EXPECT_FALSE(view.drewLevelOfDetail());
    }
}
