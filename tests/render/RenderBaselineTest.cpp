// The software renderer's output against committed baselines: the procedural head at rest, with
// its mouth open, turned and smiling, as a heat map, the plain-mesh and contact-sheet paths of
// `parley-cli render`, a character in its own frame, and the landmark picture. Small images
// (192 px) keep the repository small; the renderer is single-threaded and seeded by nothing, so
// each image is the same on every run.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>

#include "BaselineCheck.h"
#include "parley/character/CharacterPictures.h"
#include "parley/character/SourceRig.h"
#include "parley/synth/FaceRig.h"
#include "parley/synth/HeadAppearance.h"
#include "parley/synth/VisemeSheet.h"

using namespace parley;
using parley::test::matchesBaseline;

namespace {

constexpr int kSize = 192;

class RenderBaseline : public ::testing::Test {
protected:
    static void SetUpTestSuite() { head_ = new synth::HeadModel(synth::buildHead()); }
    static void TearDownTestSuite() {
        delete head_;
        head_ = nullptr;
    }
    static const synth::HeadModel& head() { return *head_; }
    static std::vector<float> posed(const synth::RigControls& controls) {
        return synth::FaceRig(head()).evaluate(controls);
    }

private:
    static synth::HeadModel* head_;
};
synth::HeadModel* RenderBaseline::head_ = nullptr;

synth::RigControls jawOpen() {
    synth::RigControls c;
    c.jawOpen = 1.0;
    return c;
}

// The head as a user's character arrives: centimetres, Z-up, turned 25 degrees, shifted.
character::Similarity characterFrame() {
    character::Similarity s;
    s.scale = 100;
    s.rotation = (Eigen::AngleAxisd(25 * M_PI / 180, Eigen::Vector3d::UnitZ()) *
                  Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitX()))
                     .toRotationMatrix();
    s.translation = {12, -5, 140};
    return s;
}

std::vector<float> moved(const std::vector<float>& positions, const character::Similarity& s) {
    std::vector<float> out(positions.size());
    for (std::size_t i = 0; i < positions.size(); i += 3) {
        const Eigen::Vector3d p = s.apply({positions[i], positions[i + 1], positions[i + 2]});
        for (int k = 0; k < 3; ++k) out[i + std::size_t(k)] = float(p[k]);
    }
    return out;
}

}  // namespace

TEST_F(RenderBaseline, HeadAtRest) {
    EXPECT_TRUE(matchesBaseline(synth::renderHead(head(), head().mesh.positions, kSize, kSize), "head_rest"));
}

TEST_F(RenderBaseline, HeadWithTheMouthOpen) {
    EXPECT_TRUE(matchesBaseline(synth::renderHead(head(), posed(jawOpen()), kSize, kSize), "head_jaw_open"));
}

TEST_F(RenderBaseline, HeadTurnedSmilingWithBrowsRaised) {
    synth::RigControls c;
    c.smile = 1.0, c.browRaise = 1.0;
    EXPECT_TRUE(matchesBaseline(synth::renderHead(head(), posed(c), kSize, kSize, 38.0), "head_smile_yaw38"));
}

// `render --heat`: per-vertex values as colours; here how far each vertex moves when the jaw opens.
TEST_F(RenderBaseline, HeatMapOfTheJawOpening) {
    const std::vector<float> open = posed(jawOpen());
    const std::vector<float>& rest = head().mesh.positions;
    std::vector<float> distance(rest.size() / 3);
    for (std::size_t v = 0; v < distance.size(); ++v)
        distance[v] =
            std::hypot(open[3 * v] - rest[3 * v], open[3 * v + 1] - rest[3 * v + 1], open[3 * v + 2] - rest[3 * v + 2]);
    const std::vector<float> colors = render::heatColors(distance);
    EXPECT_TRUE(matchesBaseline(synth::renderHead(head(), open, kSize, kSize, 0.0, &colors), "head_heat_jaw_open"));
}

// `render --template MESH`: no colours (grey), framed by the mesh's own bounding box.
TEST_F(RenderBaseline, PlainMeshFramedByItsBounds) {
    render::RenderOptions options;
    options.width = options.height = kSize;
    options.view.yawDegrees = -30;
    options.view.pitchDegrees = 10;
    const render::Image image =
        render::renderTriangles(head().mesh.positions, render::triangulate(head().mesh), {}, options);
    EXPECT_TRUE(matchesBaseline(image, "mesh_grey_yaw-30"));
}

// `render --head --visemes`: the contact sheet, seven poses from the front and turned.
TEST_F(RenderBaseline, VisemeContactSheet) {
    EXPECT_TRUE(matchesBaseline(synth::renderVisemeSheet(head(), 64, 72), "viseme_sheet"));
}

// `render --character`: a character in its own units and orientation comes out frontal, framed
// by its rest pose, in its own topology.
TEST_F(RenderBaseline, CharacterInItsOwnFrameTalking) {
    character::CharacterBinding binding;
    binding.sourceToTarget = characterFrame();
    binding.target = head().mesh;
    binding.target.positions = moved(head().mesh.positions, binding.sourceToTarget);
    const std::vector<float> frame = moved(posed(jawOpen()), binding.sourceToTarget);
    EXPECT_TRUE(matchesBaseline(character::renderCharacter(binding, frame.data(), kSize, kSize), "character_jaw_open"));
}

// `character landmarks --picture`: the template's landmarks, seeds red, the rest blue.
TEST_F(RenderBaseline, TemplateLandmarks) {
    const character::SourceRig rig = character::sourceRigFor(head().mesh);
    EXPECT_TRUE(
        matchesBaseline(character::renderLandmarks(rig.templ, rig.landmarks, {}, kSize, kSize), "template_landmarks"));
}

// Baselines only catch regressions if a render is a pure function of its inputs.
TEST_F(RenderBaseline, RenderingTwiceGivesTheSameBytes) {
    const auto first = synth::renderHead(head(), posed(jawOpen()), 96, 96, 20.0);
    const auto second = synth::renderHead(head(), posed(jawOpen()), 96, 96, 20.0);
    EXPECT_EQ(first.rgb, second.rgb);
}
