#include "ImageComparison.h"

#include <algorithm>
#include <cstdlib>

namespace parley::test {

namespace {

int channelDifference(const std::uint8_t* a, const std::uint8_t* b) {
    return std::max({std::abs(a[0] - b[0]), std::abs(a[1] - b[1]), std::abs(a[2] - b[2])});
}

}  // namespace

ImageDiff compareImages(const render::Image& actual, const render::Image& expected, int pixelThreshold) {
    ImageDiff d;
    d.sameSize =
        actual.width == expected.width && actual.height == expected.height && actual.width > 0 && actual.height > 0;
    if (!d.sameSize) {
        d.maxChannel = 255;
        d.meanAbs = 255;
        d.differingFraction = 1;
        return d;
    }
    double sum = 0;
    for (std::size_t i = 0; i < actual.rgb.size(); ++i) sum += std::abs(actual.rgb[i] - expected.rgb[i]);
    for (int y = 0; y < actual.height; ++y)
        for (int x = 0; x < actual.width; ++x) {
            const int delta = channelDifference(actual.pixel(x, y), expected.pixel(x, y));
            d.maxChannel = std::max(d.maxChannel, delta);
            if (delta > pixelThreshold) ++d.differing;
        }
    d.meanAbs = sum / double(actual.rgb.size());
    d.differingFraction = double(d.differing) / (double(actual.width) * actual.height);
    return d;
}

render::Image diffImage(const render::Image& actual, const render::Image& expected, int pixelThreshold) {
    if (actual.width != expected.width || actual.height != expected.height) return actual;
    render::Image out(actual.width, actual.height);
    for (int y = 0; y < actual.height; ++y)
        for (int x = 0; x < actual.width; ++x) {
            const std::uint8_t* e = expected.pixel(x, y);
            std::uint8_t* o = out.pixel(x, y);
            const int delta = channelDifference(actual.pixel(x, y), e);
            const auto grey = std::uint8_t(160 + (e[0] + e[1] + e[2]) / 12);  // faded, so differences stand out
            const auto strength = std::uint8_t(std::min(255, 128 + 4 * delta));
            if (delta > pixelThreshold) {
                o[0] = strength, o[1] = 0, o[2] = 0;
            } else if (delta > 0) {
                o[0] = strength, o[1] = strength, o[2] = 0;
            } else {
                o[0] = o[1] = o[2] = grey;
            }
        }
    return out;
}

}  // namespace parley::test
