#pragma once
// A tolerant comparison of two renders: a pixel differs when any channel is off by more than a
// threshold (so antialiasing noise on an edge does not count as much as a wrong colour), and the
// mean difference catches a faint change spread over the whole image (a dimmer light).
#include <cstddef>

#include "parley/render/SoftwareRenderer.h"

namespace parley::test {

struct ImageDiff {
    bool sameSize = false;
    int maxChannel = 0;         // largest channel difference, 0..255
    double meanAbs = 0;         // mean absolute channel difference, 0..255
    std::size_t differing = 0;  // pixels with a channel off by more than the threshold
    double differingFraction = 0;
};

ImageDiff compareImages(const render::Image& actual, const render::Image& expected, int pixelThreshold);
// What a reviewer looks at: the expected image faded to grey, pixels off by more than the
// threshold in red, smaller differences in yellow, both brighter the larger the difference.
render::Image diffImage(const render::Image& actual, const render::Image& expected, int pixelThreshold);

}  // namespace parley::test
