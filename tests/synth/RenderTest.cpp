// The CPU renderer and PNG encoder, on the procedural head.
#include <gtest/gtest.h>

#include "parley/render/Png.h"
#include "parley/synth/FaceRig.h"
#include "parley/synth/HeadAppearance.h"

using namespace parley;
using namespace parley::synth;

namespace {

double meanBrightness(const render::Image& img, int x0, int y0, int x1, int y1) {
    double sum = 0;
    for (int y = y0; y < y1; ++y)
        for (int x = x0; x < x1; ++x) {
            const auto* p = img.pixel(x, y);
            sum += p[0] + p[1] + p[2];
        }
    return sum / (3.0 * (x1 - x0) * (y1 - y0));
}

}  // namespace

TEST(Render, HeadFillsTheFrameAndAnOpenMouthShowsItsDarkInterior) {
    const HeadModel head = buildHead();
    const FaceRig rig(head);
    const render::Image neutral = renderHead(head, head.mesh.positions, 200, 200);
    RigControls open;
    open.jawOpen = 1.0;
    const render::Image opened = renderHead(head, rig.evaluate(open), 200, 200);
    ASSERT_EQ(neutral.width, 200);
    ASSERT_EQ(neutral.rgb.size(), 200u * 200 * 3);
    // Background in the corner, skin in the middle of the face.
    EXPECT_GT(meanBrightness(neutral, 0, 0, 5, 5), 230);
    const auto* centre = neutral.pixel(100, 100);
    EXPECT_GT(int(centre[0]), int(centre[2]));  // skin is warm
    // Find the mouth: the rows between the nose and the chin, centre columns.
    double darkestNeutral = 1e9, darkestOpen = 1e9;
    for (int y = 100; y < 190; y += 2) {
        darkestNeutral = std::min(darkestNeutral, meanBrightness(neutral, 90, y, 110, y + 4));
        darkestOpen = std::min(darkestOpen, meanBrightness(opened, 90, y, 110, y + 4));
    }
    EXPECT_LT(darkestOpen, darkestNeutral - 40);
}

TEST(Render, PngHasSignatureHeaderAndEnd) {
    render::Image img(3, 2, {10, 20, 30});
    const std::string png = render::encodePng(img);
    ASSERT_GT(png.size(), 50u);
    EXPECT_EQ(png.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8));
    EXPECT_EQ(png.substr(12, 4), "IHDR");
    EXPECT_EQ(png[19], 3);  // width 3 (big-endian low byte)
    EXPECT_EQ(png[23], 2);  // height 2
    EXPECT_EQ(png.substr(png.size() - 8, 4), "IEND");
}

TEST(Render, HeatColoursSpanTheRamp) {
    const auto c = render::heatColors({0.f, 0.5f, 1.f});
    ASSERT_EQ(c.size(), 9u);
    EXPECT_GT(c[2], c[0]);  // low is blue
    EXPECT_GT(c[6], c[8]);  // high is red
}
