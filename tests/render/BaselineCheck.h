#pragma once
// Compares a render with its committed baseline, tests/render/baselines/<name>.png. With
// PARLEY_UPDATE_BASELINES=1 (the switch the GL tests use) it writes the baseline instead: bless
// after a deliberate change, then look at the new images before committing them. On a mismatch
// the actual image and a diff image go to <build>/render-actual/ and the message says by how much
// and where they are.
#include <gtest/gtest.h>

#include <string>

#include "parley/render/SoftwareRenderer.h"

namespace parley::test {

struct BaselineTolerance {
    int pixelThreshold = 8;               // channel levels a pixel may be off before it counts
    double maxDifferingFraction = 0.003;  // of the pixels (edges flipping on another compiler or libm)
    double maxMeanAbs = 0.5;              // mean channel difference: a faint change everywhere
};

::testing::AssertionResult matchesBaseline(const render::Image& actual, const std::string& name,
                                           const BaselineTolerance& tolerance = {});

}  // namespace parley::test
