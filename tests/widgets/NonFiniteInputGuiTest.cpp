// The NaN/Inf policy in the app (issue 15): a float WAV holding a NaN, or a template with an Inf
// coordinate, is refused at the door with a dialog that names the file and the first bad value,
// before it replaces the working file; a style clip holding a NaN is reported against that clip
// and left out of the mix, and the animation stays finite.
#include <QApplication>
#include <QFile>
#include <QMessageBox>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QWidget>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "MessageBoxes.h"
#include "QtTestEnvironment.h"
#include "document/InputGate.h"
#include "document/ProjectDocument.h"
#include "engine/AnimationEngine.h"
#include "parley/base/Audio.h"
#include "parley/base/Npy.h"
#include "parley/model/Animator.h"

using namespace parley::widgets;
using parley::widgets::testing::closeMessageBoxes;
using parley::widgets::testing::shownMessageBox;

namespace {
void put32(QByteArray& out, std::uint32_t v) {
    for (int i = 0; i < 4; ++i) out.append(char((v >> (8 * i)) & 0xff));
}

// A mono float32 WAV (16-bit PCM cannot hold a NaN).
QString floatWav(const QTemporaryDir& dir, const QString& name, const std::vector<float>& samples) {
    QByteArray b("RIFF");
    const auto data = std::uint32_t(samples.size() * 4);
    put32(b, 36 + data);
    b += "WAVEfmt ";
    put32(b, 16);
    b.append("\x03\x00\x01\x00", 4);  // IEEE float, mono
    put32(b, 16000);
    put32(b, 16000 * 4);
    b.append("\x04\x00\x20\x00", 4);  // block align 4, 32 bits
    b += "data";
    put32(b, data);
    b.append(reinterpret_cast<const char*>(samples.data()), int(data));
    const QString path = dir.filePath(name);
    QFile f(path);
    if (f.open(QIODevice::WriteOnly)) f.write(b);
    return path;
}

std::vector<float> tone(std::size_t n) {
    std::vector<float> s(n);
    for (std::size_t i = 0; i < n; ++i) s[i] = 0.3f * std::sin(0.05f * float(i));
    return s;
}
}  // namespace

TEST(NonFiniteInputGui, FloatWavWithANanIsRefusedNamingTheSample) {
    QTemporaryDir dir;
    const QString good = floatWav(dir, QStringLiteral("good.wav"), tone(16000));
    auto samples = tone(16000);
    samples[4321] = std::numeric_limits<float>::quiet_NaN();
    const QString bad = floatWav(dir, QStringLiteral("nan.wav"), samples);
    QWidget window;
    ProjectDocument doc;
    InputGate gate(&doc, &window);
    ASSERT_TRUE(gate.setAudio(good));
    const ProjectState before = doc.state();
    EXPECT_FALSE(gate.setAudio(bad));
    EXPECT_EQ(doc.state(), before);
    QMessageBox* box = shownMessageBox();
    ASSERT_NE(box, nullptr);
    EXPECT_TRUE(box->text().contains(QStringLiteral("nan.wav")));
    EXPECT_TRUE(box->informativeText().contains(QStringLiteral("not a finite number")))
        << box->informativeText().toStdString();
    EXPECT_TRUE(box->informativeText().contains(QStringLiteral("4321"))) << box->informativeText().toStdString();
    closeMessageBoxes();
}

TEST(NonFiniteInputGui, TemplateWithAnInfIsRefused) {
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("inf.obj"));
    QFile f(path);
    ASSERT_TRUE(f.open(QIODevice::WriteOnly));
    f.write("v 0 0 0\nv 1 inf 0\nv 0 1 0\nf 1 2 3\n");
    f.close();
    QWidget window;
    ProjectDocument doc;
    InputGate gate(&doc, &window);
    gate.setVertexCounts([] { return std::size_t(0); }, 5336);
    EXPECT_FALSE(gate.setTemplate(path));
    EXPECT_TRUE(doc.state().templatePath.isEmpty());
    QMessageBox* box = shownMessageBox();
    ASSERT_NE(box, nullptr);
    EXPECT_TRUE(box->text().contains(QStringLiteral("inf.obj")));
    EXPECT_TRUE(box->informativeText().contains(QStringLiteral("non-finite"))) << box->informativeText().toStdString();
    closeMessageBoxes();
}

TEST(NonFiniteInputGui, StyleClipWithANanIsReportedAndLeftOutOfTheMix) {
    const QString checkpoint = QStringLiteral(PARLEY_RESOURCE_DIR) + QStringLiteral("/models/default.parleymodel");
    QTemporaryDir dir;
    const parley::model::Animator animator(checkpoint.toStdString());
    const std::size_t n = animator.info().vertexCount;
    // A still clip on the template, one coordinate NaN.
    std::vector<float> clip;
    for (int t = 0; t < 40; ++t)
        clip.insert(clip.end(), animator.defaultTemplate().positions.begin(),
                    animator.defaultTemplate().positions.end());
    clip[3 * n * 7 + 11] = std::numeric_limits<float>::quiet_NaN();
    const QString style = dir.filePath(QStringLiteral("nan-style.npy"));
    parley::writeNpy(style.toStdString(), clip.data(), {40, 3 * n});
    const QString audio = floatWav(dir, QStringLiteral("speech.wav"), tone(16000));

    AnimationEngine engine;
    QSignalSpy failures(&engine, &AnimationEngine::failed);
    StyleEntry entry;
    entry.id = QStringLiteral("bad");
    entry.name = QStringLiteral("bad");
    entry.path = style;
    engine.setInputs({checkpoint, QString(), audio, {entry}, {}});
    ASSERT_TRUE(engine.waitForIdle(120000));
    parley::widgets::testing::processUntil([&] { return !engine.isBusy() && engine.animation(); });
    ASSERT_GE(failures.count(), 1);
    const QString message = failures.first().at(0).toString();
    EXPECT_TRUE(message.contains(QStringLiteral("nan-style.npy"))) << message.toStdString();
    EXPECT_TRUE(message.contains(QStringLiteral("non-finite"))) << message.toStdString();
    const auto animation = engine.animation();
    ASSERT_TRUE(animation);
    for (float v : animation->data) ASSERT_TRUE(std::isfinite(v));
}
