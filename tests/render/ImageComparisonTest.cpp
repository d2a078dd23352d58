// The baseline machinery itself: the decoder reads what the encoder writes, and the comparison
// tells noise on a few pixels from a real change.
#include <gtest/gtest.h>

#include "ImageComparison.h"
#include "PngDecoder.h"
#include "parley/base/Error.h"
#include "parley/render/Png.h"

using namespace parley;
using namespace parley::test;

namespace {

render::Image gradient(int w, int h) {
    render::Image img(w, h);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            std::uint8_t* p = img.pixel(x, y);
            p[0] = std::uint8_t(x * 7), p[1] = std::uint8_t(y * 5), p[2] = std::uint8_t((x * y) % 251);
        }
    return img;
}

}  // namespace

TEST(PngDecoder, ReadsBackWhatTheEncoderWrites) {
    const render::Image img = gradient(37, 23);
    const render::Image back = decodePng(render::encodePng(img));
    EXPECT_EQ(back.width, 37);
    EXPECT_EQ(back.height, 23);
    EXPECT_EQ(back.rgb, img.rgb);
}

TEST(PngDecoder, RefusesWhatIsNoPng) {
    EXPECT_THROW(decodePng("GIF89a, not a PNG"), Error);
    std::string png = render::encodePng(gradient(8, 8));
    EXPECT_THROW(decodePng(png.substr(0, png.size() / 2)), Error);
}

TEST(ImageComparison, IdenticalImagesDoNotDiffer) {
    const ImageDiff d = compareImages(gradient(20, 10), gradient(20, 10), 8);
    EXPECT_TRUE(d.sameSize);
    EXPECT_EQ(d.differing, 0u);
    EXPECT_EQ(d.maxChannel, 0);
    EXPECT_EQ(d.meanAbs, 0);
}

TEST(ImageComparison, CountsOnlyPixelsBeyondTheThreshold) {
    const render::Image a = gradient(20, 10);
    render::Image b = a;
    b.pixel(3, 4)[1] = std::uint8_t(b.pixel(3, 4)[1] + 5);     // within the threshold
    b.pixel(7, 2)[2] = std::uint8_t(b.pixel(7, 2)[2] ^ 0x80);  // far off
    const ImageDiff d = compareImages(b, a, 8);
    EXPECT_EQ(d.differing, 1u);
    EXPECT_DOUBLE_EQ(d.differingFraction, 1.0 / 200);
    EXPECT_EQ(d.maxChannel, 128);
    EXPECT_GT(d.meanAbs, 0);
    // The diff image marks the far pixel red, the near one yellow, the rest grey.
    const render::Image diff = diffImage(b, a, 8);
    EXPECT_GT(diff.pixel(7, 2)[0], 200);
    EXPECT_EQ(diff.pixel(7, 2)[1], 0);
    EXPECT_GT(diff.pixel(3, 4)[1], 100);
    EXPECT_EQ(diff.pixel(0, 0)[0], diff.pixel(0, 0)[2]);
}

TEST(ImageComparison, DifferentSizesDifferEverywhere) {
    const ImageDiff d = compareImages(gradient(20, 10), gradient(10, 20), 8);
    EXPECT_FALSE(d.sameSize);
    EXPECT_EQ(d.differingFraction, 1);
}
