// The animation engine without and with a model: the template and audio arrive as snapshots,
// and with a checkpoint every style or gain change re-decodes to a fresh animation.
#include <QFileInfo>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <cmath>
#include <gtest/gtest.h>

#include "QtTestEnvironment.h"
#include "engine/AnimationEngine.h"
#include "parley/base/Audio.h"
#include "parley/model/Animator.h"

using namespace parley::widgets;
using parley::widgets::testing::processUntil;

namespace {
parley::Mesh triangleMesh() {
    parley::Mesh m;
    m.positions = {0, 0, 0, 1, 0, 0, 0, 1, 0};
    m.addFace({0, 1, 2});
    return m;
}
QString writeTone(const QTemporaryDir& dir, double seconds) {
    std::vector<float> s(std::size_t(16000 * seconds));
    for (std::size_t i = 0; i < s.size(); ++i) s[i] = 0.3f * float(std::sin(2 * M_PI * 220.0 * double(i) / 16000.0));
    const QString path = dir.filePath(QStringLiteral("tone.wav"));
    parley::writeWav(path.toStdString(), s, 16000);
    return path;
}
}  // namespace

TEST(AnimationEngine, WithoutModelShowsTemplateAndLoadsAudio) {
    QTemporaryDir dir;
    AnimationEngine engine;
    engine.setFallbackTemplate(triangleMesh);
    QSignalSpy templates(&engine, &AnimationEngine::templateChanged);
    QSignalSpy audio(&engine, &AnimationEngine::audioChanged);
    QSignalSpy failures(&engine, &AnimationEngine::failed);
    engine.setInputs({QString(), QString(), writeTone(dir, 0.5), {}, {}});
    ASSERT_TRUE(engine.waitForIdle(20000));
    ASSERT_TRUE(processUntil([&] { return !engine.isBusy(); }));
    EXPECT_EQ(failures.count(), 0);
    ASSERT_TRUE(engine.templateMesh());
    EXPECT_EQ(engine.templateMesh()->vertexCount(), 3u);
    ASSERT_TRUE(engine.audio());
    EXPECT_NEAR(engine.audio()->duration(), 0.5, 1e-3);
    EXPECT_FALSE(engine.animation());  // no model, no animation
    EXPECT_GE(templates.count(), 1);

    // A missing audio file is reported, naming it, and leaves no stale audio behind.
    engine.setAudio(dir.filePath(QStringLiteral("missing.wav")));
    ASSERT_TRUE(engine.waitForIdle(20000));
    processUntil([&] { return !engine.isBusy(); });
    ASSERT_GE(failures.count(), 1);
    EXPECT_TRUE(failures.last().at(0).toString().contains(QStringLiteral("missing.wav")));
    EXPECT_FALSE(engine.audio());
}

TEST(AnimationEngine, ReDecodesWhenGainsChange) {
    // The bundled model, or any checkpoint named by PARLEY_TEST_CHECKPOINT.
    const QString checkpoint = qEnvironmentVariableIsEmpty("PARLEY_TEST_CHECKPOINT")
                                   ? QStringLiteral(PARLEY_RESOURCE_DIR) + QStringLiteral("/models/default.parleymodel")
                                   : qEnvironmentVariable("PARLEY_TEST_CHECKPOINT");
    if (!QFileInfo::exists(checkpoint)) GTEST_SKIP() << "no bundled model at " << checkpoint.toStdString();
    QTemporaryDir dir;
    AnimationEngine engine;
    QSignalSpy failures(&engine, &AnimationEngine::failed);
    engine.setInputs({checkpoint, QString(), writeTone(dir, 1.0), {}, {}});
    ASSERT_TRUE(engine.waitForIdle(120000));
    processUntil([&] { return !engine.isBusy(); });
    ASSERT_EQ(failures.count(), 0) << failures.first().at(0).toString().toStdString();
    auto first = engine.animation();
    ASSERT_TRUE(first);
    EXPECT_NEAR(double(first->frames), first->fps * 1.0, 2.0);
    ASSERT_TRUE(engine.elementMagnitudes());

    RegionAdjustment silence;  // all elements at gain 0: the face stays on the template
    silence.name = QStringLiteral("all");
    for (std::size_t c = 0; c < engine.animator()->info().channels; ++c) silence.elements.append(int(c));
    silence.gain = 0.0;
    engine.setRegions({silence});
    ASSERT_TRUE(engine.waitForIdle(60000));
    processUntil([&] { return engine.animation() != first; });
    auto still = engine.animation();
    ASSERT_TRUE(still && still != first);
    const auto& templ = *engine.templateMesh();
    double maxOffset = 0;
    for (std::size_t i = 0; i < templ.positions.size(); ++i)
        maxOffset = std::max(maxOffset, double(std::abs(still->frame(still->frames / 2)[i] - templ.positions[i])));
    EXPECT_LT(maxOffset, 1e-5);
}

// A new audio file while the previous one is still being encoded cancels that encode and starts
// over with the new one: the animation that arrives is the new audio's, and the engine goes idle.
TEST(AnimationEngine, NewAudioSupersedesARunningEncode) {
    const QString checkpoint = QStringLiteral(PARLEY_RESOURCE_DIR) + QStringLiteral("/models/default.parleymodel");
    if (!QFileInfo::exists(checkpoint)) GTEST_SKIP() << "no bundled model at " << checkpoint.toStdString();
    QTemporaryDir longDir, shortDir;
    const QString longAudio = writeTone(longDir, 60.0), shortAudio = writeTone(shortDir, 1.5);
    AnimationEngine engine;
    engine.setInputs({checkpoint, QString(), longAudio, {}, {}});
    ASSERT_TRUE(processUntil([&] { return engine.isBusy(); }, 10000));
    engine.setAudio(shortAudio);
    ASSERT_TRUE(engine.waitForIdle(120000));
    ASSERT_TRUE(
        processUntil([&] { return !engine.isBusy() && engine.animation() && engine.animation()->frames < 60; }, 60000));
    EXPECT_NEAR(double(engine.animation()->frames), 1.5 * engine.animation()->fps, 2.0);
    ASSERT_TRUE(engine.audio());
    EXPECT_EQ(QString::fromStdString(engine.audio()->path), shortAudio);
}
