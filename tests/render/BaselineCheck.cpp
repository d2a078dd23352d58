#include "BaselineCheck.h"

#include <cstdlib>
#include <filesystem>
#include <sstream>

#include "ImageComparison.h"
#include "PngDecoder.h"
#include "parley/base/Error.h"
#include "parley/render/Png.h"

namespace parley::test {

namespace {

bool blessing() {
    const char* v = std::getenv("PARLEY_UPDATE_BASELINES");
    return v && std::string(v) == "1";
}

}  // namespace

::testing::AssertionResult matchesBaseline(const render::Image& actual, const std::string& name,
                                           const BaselineTolerance& tolerance) {
    const std::string baseline = std::string(PARLEY_RENDER_BASELINE_DIR) + "/" + name + ".png";
    if (blessing()) {
        render::writePng(baseline, actual);
        std::cout << "[ blessed  ] " << baseline << "\n";
        return ::testing::AssertionSuccess();
    }
    const std::filesystem::path outDir = std::filesystem::path(PARLEY_BINARY_DIR) / "render-actual";
    const std::string actualPath = (outDir / (name + ".png")).string();
    const std::string diffPath = (outDir / (name + "-diff.png")).string();
    const std::string bless = "PARLEY_UPDATE_BASELINES=1 rewrites the baselines";

    render::Image expected;
    try {
        expected = readPng(baseline);
    } catch (const Error& e) {
        std::filesystem::create_directories(outDir);
        render::writePng(actualPath, actual);
        return ::testing::AssertionFailure() << name << ": no readable baseline (" << e.what()
                                             << "); actual written to " << actualPath << "; " << bless;
    }
    const ImageDiff d = compareImages(actual, expected, tolerance.pixelThreshold);
    if (d.sameSize && d.differingFraction <= tolerance.maxDifferingFraction && d.meanAbs <= tolerance.maxMeanAbs)
        return ::testing::AssertionSuccess();

    std::filesystem::create_directories(outDir);
    render::writePng(actualPath, actual);
    std::ostringstream why;
    if (!d.sameSize) {
        why << "size " << actual.width << "x" << actual.height << ", baseline " << expected.width << "x"
            << expected.height;
    } else {
        render::writePng(diffPath, diffImage(actual, expected, tolerance.pixelThreshold));
        why << d.differing << " pixels (" << 100 * d.differingFraction << "%, allowed "
            << 100 * tolerance.maxDifferingFraction << "%) off by more than " << tolerance.pixelThreshold
            << " levels, mean difference " << d.meanAbs << " (allowed " << tolerance.maxMeanAbs << "), largest "
            << d.maxChannel << "; diff image " << diffPath;
    }
    return ::testing::AssertionFailure() << name << " differs from " << baseline << ": " << why.str()
                                         << "; actual written to " << actualPath << "; " << bless;
}

}  // namespace parley::test
