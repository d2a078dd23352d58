// The export dialog writes through core's writers on a worker, with the frame range it shows,
// and records the settings in the document as one undoable edit.
#include <QLabel>
#include <QPushButton>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <gtest/gtest.h>

#include <filesystem>
#include <iostream>

#include "QtTestEnvironment.h"
#include "export/ExportDialog.h"
#include "parley/base/Npy.h"
#include "parley/base/SequenceIO.h"
#include "parley/base/WeightsTable.h"
#include "parley/blendshape/ModelBlendShapes.h"
#include "parley/model/Animator.h"
#include "parley/model/SilenceGate.h"

using namespace parley::widgets;

namespace {
std::shared_ptr<parley::VertexSequence> ramp(std::size_t frames, std::size_t vertices) {
    auto s = std::make_shared<parley::VertexSequence>(frames, vertices, 25.0);
    for (std::size_t t = 0; t < frames; ++t)
        for (std::size_t i = 0; i < vertices * 3; ++i) s->frame(t)[i] = float(t) + 0.001f * float(i);
    return s;
}
std::shared_ptr<parley::Mesh> triangle() {
    auto m = std::make_shared<parley::Mesh>();
    m->positions = {0, 0, 0, 1, 0, 0, 0, 1, 0};
    m->addFace({0, 1, 2});
    return m;
}
}  // namespace

TEST(ExportDialog, WritesTheChosenRangeAndRemembersIt) {
    QTemporaryDir dir;
    ProjectDocument doc;
    ExportDialog dialog(&doc, ramp(10, 3), triangle());
    ExportSettings s;
    s.format = QStringLiteral("npy");
    s.path = dir.filePath(QStringLiteral("out.npy"));
    s.firstFrame = 2;
    s.lastFrame = 6;
    dialog.setSettings(s);
    QSignalSpy done(&dialog, &ExportDialog::exported);
    dialog.startExport();
    ASSERT_TRUE(parley::widgets::testing::processUntil([&] { return !dialog.isExporting(); }));
    ASSERT_EQ(done.count(), 1);
    const parley::NpyArray a = parley::readNpy(s.path.toStdString());
    ASSERT_EQ(a.shape, (std::vector<std::size_t>{4, 9}));  // frames 2..5, 3 vertices x 3
    EXPECT_FLOAT_EQ(a.data[0], 2.f);
    EXPECT_FLOAT_EQ(a.data[9], 3.f);
    EXPECT_EQ(doc.state().exportSettings, dialog.settings());
    EXPECT_EQ(doc.undoStack()->count(), 1);
}

TEST(ExportDialog, MddKeepsFrameTimes) {
    QTemporaryDir dir;
    ProjectDocument doc;
    ExportDialog dialog(&doc, ramp(8, 2), triangle());
    ExportSettings s;
    s.format = QStringLiteral("mdd");
    s.path = dir.filePath(QStringLiteral("out.mdd"));
    dialog.setSettings(s);
    dialog.startExport();
    ASSERT_TRUE(parley::widgets::testing::processUntil([&] { return !dialog.isExporting(); }));
    const parley::VertexSequence back = parley::readSequence(s.path.toStdString());
    EXPECT_EQ(back.frames, 8u);
    EXPECT_EQ(back.vertices, 2u);
    EXPECT_NEAR(back.fps, 25.0, 1e-3);
    EXPECT_FLOAT_EQ(back.frame(7)[0], 7.f);
}

// 60 fps from a 25 fps animation is twice the frames over the same duration, resampled in time;
// the dialog says so before writing.
TEST(ExportDialog, AnotherFrameRateResamplesInTime) {
    QTemporaryDir dir;
    ProjectDocument doc;
    ExportDialog dialog(&doc, ramp(10, 2), triangle());
    ExportSettings s;
    s.format = QStringLiteral("mdd");
    s.path = dir.filePath(QStringLiteral("out.mdd"));
    s.fps = 50.0;
    dialog.setSettings(s);
    bool said = false;
    for (QLabel* l : dialog.findChildren<QLabel*>())
        said = said || l->text().startsWith(QStringLiteral("20 frames at 50 fps (0.40 s)"));
    EXPECT_TRUE(said);
    dialog.startExport();
    ASSERT_TRUE(parley::widgets::testing::processUntil([&] { return !dialog.isExporting(); }));
    const parley::VertexSequence back = parley::readSequence(s.path.toStdString());
    ASSERT_EQ(back.frames, 20u);
    EXPECT_NEAR(back.fps, 50.0, 1e-3);
    EXPECT_NEAR(back.duration(), 0.4, 1e-6);
    EXPECT_FLOAT_EQ(back.frame(2)[0], 1.f);   // t = 0.04 s is source frame 1
    EXPECT_FLOAT_EQ(back.frame(3)[0], 1.5f);  // halfway between frames 1 and 2
}

TEST(ExportDialog, SixtyFpsFromThirtyIsTwiceTheFrames) {
    QTemporaryDir dir;
    ProjectDocument doc;
    auto anim = ramp(93, 2);
    anim->fps = 30.0;
    ExportDialog dialog(&doc, anim, triangle());
    ExportSettings s;
    s.format = QStringLiteral("pc2");
    s.path = dir.filePath(QStringLiteral("out.pc2"));
    s.fps = 60.0;
    dialog.setSettings(s);
    dialog.startExport();
    ASSERT_TRUE(parley::widgets::testing::processUntil([&] { return !dialog.isExporting(); }));
    const parley::VertexSequence back = parley::readPc2(s.path.toStdString(), 60.0);
    EXPECT_EQ(back.frames, 186u);
}

TEST(ExportDialog, EveryExportOfOneDialogIsOneUndoStep) {
    QTemporaryDir dir;
    ProjectDocument doc;
    ExportDialog dialog(&doc, ramp(6, 2), triangle());
    for (const char* format : {"npy", "mdd", "pc2"}) {
        ExportSettings s;
        s.format = QString::fromLatin1(format);
        s.path = dir.filePath(QStringLiteral("out.") + s.format);
        dialog.setSettings(s);
        dialog.startExport();
        ASSERT_TRUE(parley::widgets::testing::processUntil([&] { return !dialog.isExporting(); }));
    }
    EXPECT_EQ(doc.undoStack()->count(), 1);
    EXPECT_EQ(doc.state().exportSettings.format, QStringLiteral("pc2"));
    doc.undoStack()->undo();
    EXPECT_EQ(doc.state().exportSettings, ExportSettings{});
    ExportDialog second(&doc, ramp(6, 2), triangle());  // another dialog: another step
    ExportSettings s;
    s.format = QStringLiteral("npy");
    s.path = dir.filePath(QStringLiteral("again.npy"));
    second.setSettings(s);
    second.startExport();
    ASSERT_TRUE(parley::widgets::testing::processUntil([&] { return !second.isExporting(); }));
    EXPECT_EQ(doc.undoStack()->count(), 1);  // the undone step was replaced
    EXPECT_EQ(doc.undoStack()->index(), 1);
}

namespace {
// The engine's decode inputs for the bundled model speaking the bundled sample with silence
// after it, and the animation the engine would show for them.
struct BundledDecode {
    std::shared_ptr<DecodeInputs> inputs = std::make_shared<DecodeInputs>();
    std::shared_ptr<parley::VertexSequence> animation;
    BundledDecode() {
        auto animator =
            std::make_shared<parley::model::Animator>(std::string(PARLEY_RESOURCE_DIR) + "/models/default.parleymodel");
        auto audio = std::make_shared<parley::AudioClip>(
            parley::loadAudio(std::string(PARLEY_RESOURCE_DIR) + "/samples/hello.wav"));
        audio->mono16k.resize(audio->mono16k.size() + 16000, 0.f);
        inputs->animator = animator;
        inputs->audio = audio;
        inputs->templ = std::make_shared<parley::Mesh>(animator->defaultTemplate());
        inputs->features = std::make_shared<parley::model::AudioFeatures>(animator->encodeAudio(*audio));
        inputs->style = animator->neutralStyle();
        animation = std::make_shared<parley::VertexSequence>(
            animator->decode(*inputs->features, inputs->style, *inputs->templ, {}));
        parley::model::restInSilence(*animation, *inputs->templ, *audio);
    }
};
}  // namespace

// Blend shapes from the dialog: a weights table over the chosen range at another frame rate
// whose frames (template + weights x targets) are the vertex export of the same settings, rest
// in silence included; without decode inputs the format cannot be exported.
TEST(ExportDialog, BlendShapeTableMatchesTheVertexExport) {
    const BundledDecode d;
    QTemporaryDir dir;
    ProjectDocument doc;
    ExportDialog dialog(&doc, d.animation, d.inputs->templ);
    auto exportAs = [&](const QString& format, const QString& name) {
        ExportSettings s;
        s.format = format;
        s.path = dir.filePath(name);
        s.firstFrame = 10;
        s.lastFrame = int(d.animation->frames);
        s.fps = 60;
        dialog.setSettings(s);
        dialog.startExport();
        EXPECT_TRUE(parley::widgets::testing::processUntil([&] { return !dialog.isExporting(); }));
        return s.path.toStdString();
    };
    dialog.setDecodeInputs(d.inputs);
    const std::string csv = exportAs(QStringLiteral("csv"), QStringLiteral("w.csv"));
    const std::string npy = exportAs(QStringLiteral("npy"), QStringLiteral("v.npy"));
    const parley::BlendShapeWeights w = parley::readWeightsTable(csv);
    const parley::VertexSequence v = parley::readSequence(npy, 60.0, d.animation->vertices);
    ASSERT_EQ(w.frames, v.frames);
    EXPECT_DOUBLE_EQ(w.fps, 60.0);
    const auto shapes = parley::blendshape::modelBlendShapes(*d.inputs->animator, *d.inputs->templ);
    ASSERT_EQ(w.count(), shapes.count());
    const parley::VertexSequence rebuilt = parley::evaluateBlendShapes(d.inputs->templ->positions, shapes, w);
    double err = 0, motion = 0;
    for (std::size_t i = 0; i < v.data.size(); ++i) {
        err = std::max(err, double(std::abs(rebuilt.data[i] - v.data[i])));
        motion = std::max(motion, double(std::abs(v.data[i] - d.inputs->templ->positions[i % (3 * v.vertices)])));
    }
    std::cout << "  weights table vs vertex export: max |error| " << err << " (motion " << motion << ")\n";
    EXPECT_LT(err, 0.02 * motion);  // the rest in silence differs per element vs per vertex

    const std::string glb = exportAs(QStringLiteral("glb"), QStringLiteral("face.glb"));
    EXPECT_GT(std::filesystem::file_size(glb), 100000u);
}

TEST(ExportDialog, BlendShapesNeedTheModel) {
    QTemporaryDir dir;
    ProjectDocument doc;
    ExportDialog dialog(&doc, ramp(10, 3), triangle());
    ExportSettings s;
    s.format = QStringLiteral("glb");
    s.path = dir.filePath(QStringLiteral("face.glb"));
    dialog.setSettings(s);
    bool said = false, enabled = true;
    for (QLabel* l : dialog.findChildren<QLabel*>())
        said = said || l->text().contains(QStringLiteral("need the model"));
    for (QPushButton* b : dialog.findChildren<QPushButton*>())
        if (b->text() == QStringLiteral("Export")) enabled = b->isEnabled();
    EXPECT_TRUE(said);
    EXPECT_FALSE(enabled);
    dialog.startExport();
    ASSERT_TRUE(parley::widgets::testing::processUntil([&] { return !dialog.isExporting(); }));
    EXPECT_FALSE(std::filesystem::exists(s.path.toStdString()));
}
