// The rig: each control acts where it should, lips close on contact and never pass through
// each other, lids close, the deformation is smooth and valid over the rig's range.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

#include "parley/base/Error.h"
#include "parley/render/SoftwareRenderer.h"
#include "parley/synth/FaceRig.h"
#include "parley/synth/Random.h"

using namespace parley;
using namespace parley::synth;

namespace {

Vec3 at(const std::vector<float>& p, std::uint32_t v) {
    return Vec3{p[3 * v], p[3 * v + 1], p[3 * v + 2]} * 100.0;
}  // cm

const HeadModel& head() {
    static const HeadModel h = buildHead();
    return h;
}

double lipGap(const std::vector<float>& p) { return length(at(p, head().upperLipMid()) - at(p, head().lowerLipMid())); }

double lidGap(const std::vector<float>& p, int eye) {
    const auto& up = head().upperLid[eye];
    const std::size_t mid = up.size() / 2;
    return length(at(p, up[mid]) - at(p, head().lowerLid[eye][mid]));
}

RigControls randomControls(Rng& rng) {
    RigControls c;
    c.jawOpen = rng.uniform(0, 1);
    c.lipRound = rng.uniform(0, 1);
    c.lipStretch = rng.uniform(0, 1);
    c.lipPress = rng.uniform() < 0.3 ? rng.uniform(0, 1) : 0;
    c.lowerLipTuck = rng.uniform() < 0.3 ? rng.uniform(0, 1) : 0;
    c.upperLipRaise = rng.uniform(0, 0.6);
    c.smile = rng.uniform(-0.4, 1);
    c.browRaise = rng.uniform(-0.6, 1.2);
    c.browFrown = rng.uniform(0, 1);
    c.blinkLeft = rng.uniform(0, 1);
    c.blinkRight = rng.uniform(0, 1);
    c.cheekPuff = rng.uniform(0, 1);
    c.mouthAsymmetry = rng.uniform(-0.3, 0.3);
    c.jawSideways = rng.uniform(-0.3, 0.3);
    return c;
}

}  // namespace

TEST(FaceRig, NeutralControlsGiveTheTemplate) {
    const FaceRig rig(head());
    const auto p = rig.evaluate({});
    ASSERT_EQ(p.size(), head().mesh.positions.size());
    for (std::size_t i = 0; i < p.size(); ++i) ASSERT_FLOAT_EQ(p[i], head().mesh.positions[i]);
}

TEST(FaceRig, JawOpensTheMouthAndLeavesTheUpperFace) {
    const FaceRig rig(head());
    RigControls c;
    c.jawOpen = 1.0;
    const auto p = rig.evaluate(c);
    EXPECT_GT(lipGap(p), 1.5);  // cm
    EXPECT_LT(lipGap(p), 4.0);
    // The chin goes down, the forehead and eyes stay.
    for (std::uint32_t v = 0; v < head().rest.size(); ++v) {
        const Vec3 d = at(p, v) - head().rest[v];
        if (head().rest[v].y > head().browCenter.y - 2.5 && head().rest[v].z > 3.0) {
            ASSERT_LT(length(d), 1e-4) << v;
        }
    }
}

TEST(FaceRig, LipPressClosesTheLipsWhateverTheJaw) {
    const FaceRig rig(head());
    for (double jaw : {0.0, 0.3, 0.6}) {
        RigControls c;
        c.jawOpen = jaw;
        c.lipRound = 0.5;
        c.lipPress = 1.0;
        EXPECT_LT(lipGap(rig.evaluate(c)), 0.01) << "jaw " << jaw;
        c.lipPress = 0.4;
        if (jaw > 0) {
            EXPECT_GT(lipGap(rig.evaluate(c)), 0.1) << "partial press must not close, jaw " << jaw;
        }
    }
}

TEST(FaceRig, LipsNeverPassThroughEachOther) {
    const FaceRig rig(head());
    Rng rng(3);
    for (int trial = 0; trial < 40; ++trial) {
        const auto p = rig.evaluate(randomControls(rng));
        for (std::size_t i = 0; i < head().upperLip.size(); ++i)
            ASSERT_GE(at(p, head().upperLip[i]).y - at(p, head().lowerLip[i]).y, -1e-6) << "column " << i;
    }
}

TEST(FaceRig, BlinkClosesEachEyeSeparately) {
    const FaceRig rig(head());
    RigControls c;
    c.blinkLeft = 1.0;
    const auto p = rig.evaluate(c);
    EXPECT_LT(lidGap(p, 0), 0.1);  // cm
    EXPECT_GT(lidGap(p, 1), 0.7);
    c.blinkLeft = 0.5;
    const double half = lidGap(rig.evaluate(c), 0);
    EXPECT_GT(half, 0.2);
    EXPECT_LT(half, lidGap(head().mesh.positions, 0));
}

TEST(FaceRig, ControlsMoveTheirRegions) {
    const FaceRig rig(head());
    const HeadModel& h = head();
    auto displacementNear = [&](const RigControls& c, const Vec3& where, double radius) {
        const auto p = rig.evaluate(c);
        double m = 0;
        for (std::uint32_t v = 0; v < h.rest.size(); ++v)
            if (length(h.rest[v] - where) < radius) m = std::max(m, length(at(p, v) - h.rest[v]));
        return m;
    };
    RigControls brow;
    brow.browRaise = 1;
    EXPECT_GT(displacementNear(brow, h.browCenter, 1.0), 0.3);
    EXPECT_LT(displacementNear(brow, h.mouthCenter, 2.0), 1e-3);
    RigControls smile;
    smile.smile = 1;
    EXPECT_GT(displacementNear(smile, h.mouthCorner, 0.5), 0.4);
    EXPECT_LT(displacementNear(smile, h.browCenter + Vec3{0, 1.5, 0}, 1.0), 1e-3);
    RigControls round;
    round.lipRound = 1;
    const auto p = rig.evaluate(round);
    EXPECT_GT(at(p, h.upperLipMid()).z - h.rest[h.upperLipMid()].z, 0.4);                          // forward
    EXPECT_LT(std::abs(at(p, h.upperLip.back()).x), std::abs(h.rest[h.upperLip.back()].x) - 0.5);  // corners in
    RigControls puff;
    puff.cheekPuff = 1;
    EXPECT_GT(displacementNear(puff, h.cheek, 2.5), 0.4);
    RigControls tuck;
    tuck.lowerLipTuck = 1;
    tuck.jawOpen = 0.2;
    const auto t = rig.evaluate(tuck);
    EXPECT_LT(at(t, h.lowerLipMid()).z, h.rest[h.lowerLipMid()].z - 0.3);  // lower lip drawn back
}

TEST(FaceRig, DeformationIsSmoothAndFacesDoNotFlip) {
    const FaceRig rig(head());
    const HeadModel& h = head();
    const auto tris = render::triangulate(h.mesh);
    Rng rng(11);
    for (int trial = 0; trial < 12; ++trial) {
        RigControls c = randomControls(rng);
        c.blinkLeft = c.blinkRight = 0;  // the eyeball sheet folds by design when blinking
        const auto p = rig.evaluate(c);
        for (float x : p) ASSERT_TRUE(std::isfinite(x));
        int flipped = 0;
        for (std::size_t f = 0; f < tris.size(); f += 3) {
            const Vec3 a0 = h.rest[tris[f]], b0 = h.rest[tris[f + 1]], c0 = h.rest[tris[f + 2]];
            const Vec3 a1 = at(p, tris[f]), b1 = at(p, tris[f + 1]), c1 = at(p, tris[f + 2]);
            const Vec3 n0 = cross(b0 - a0, c0 - a0), n1 = cross(b1 - a1, c1 - a1);
            if (dot(n0, n1) < 0) ++flipped;
        }
        EXPECT_EQ(flipped, 0) << "trial " << trial;
        if (flipped) {
            for (const auto& [name, field] : RigControls::fields()) std::cerr << name << "=" << c.*field << " ";
            std::cerr << "\n";
        }
        // Small control changes give small motion (no cracks, no jumps).
        RigControls d = c;
        d.jawOpen += 0.01, d.smile += 0.01, d.lipRound += 0.01, d.browRaise += 0.01;
        const auto q = rig.evaluate(d);
        double step = 0;
        for (std::size_t i = 0; i < p.size(); ++i) step = std::max(step, double(std::abs(p[i] - q[i])));
        EXPECT_LT(step, 0.0006);  // metres
    }
}

TEST(FaceRig, ParsesControlLists) {
    const RigControls c = parseRigControls("jawOpen=0.5,smile=-0.25,blinkLeft");
    EXPECT_DOUBLE_EQ(c.jawOpen, 0.5);
    EXPECT_DOUBLE_EQ(c.smile, -0.25);
    EXPECT_DOUBLE_EQ(c.blinkLeft, 1.0);
    EXPECT_THROW(parseRigControls("jaw=1"), Error);
    EXPECT_THROW(parseRigControls("jawOpen=abc"), Error);
}
