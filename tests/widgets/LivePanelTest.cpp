// The Live panel (issue 14): a file played live moves the face and a recording becomes a take of
// the right length; a device lost mid-stream ends the session cleanly and keeps the take; without
// a model or an input device the panel says why.
#include <QAudioDevice>
#include <QMediaDevices>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTimer>
#include <gtest/gtest.h>

#include "QtTestEnvironment.h"
#include "engine/AnimationEngine.h"
#include "live/LiveAudioInput.h"
#include "live/LivePanel.h"
#include "live/LiveSession.h"
#include "parley/base/Audio.h"

using namespace parley::widgets;
using parley::widgets::testing::processUntil;

namespace {

const QString kModel = QStringLiteral(PARLEY_RESOURCE_DIR "/models/default.parleymodel");
const QString kHello = QStringLiteral(PARLEY_RESOURCE_DIR "/samples/hello.wav");

// The first `seconds` of hello.wav.
QString writeSpeech(const QTemporaryDir& dir, double seconds) {
    auto clip = parley::loadAudio(kHello.toStdString());
    clip.mono16k.resize(std::size_t(seconds * 16000));
    const QString path = dir.filePath(QStringLiteral("speech.wav"));
    parley::writeWav(path.toStdString(), clip.mono16k, 16000);
    return path;
}

// A microphone that delivers speech every 10 ms and is unplugged after `lifeMs`.
class UnpluggedInput : public LiveAudioInput {
public:
    explicit UnpluggedInput(int lifeMs) : lifeMs_(lifeMs) {
        speech_ = parley::loadAudio(kHello.toStdString()).mono16k;
        timer_.setParent(this);  // runs on the input's thread, as a device's callbacks would
        timer_.setInterval(10);
        connect(&timer_, &QTimer::timeout, this, [this] {
            const std::size_t n = std::min<std::size_t>(160, speech_.size() - at_);
            emit samples(
                std::vector<float>(speech_.begin() + std::ptrdiff_t(at_), speech_.begin() + std::ptrdiff_t(at_ + n)));
            at_ += n;
            if (clock_.elapsed() > lifeMs_) {
                timer_.stop();
                emit failed(QStringLiteral("Live input from the test device ended: the device was unplugged."));
            }
        });
    }
    void start() override {
        clock_.start();
        timer_.start();
    }
    void stop() override { timer_.stop(); }
    QString description() const override { return QStringLiteral("test device"); }

private:
    int lifeMs_;
    std::vector<float> speech_;
    std::size_t at_ = 0;
    QTimer timer_;
    QElapsedTimer clock_;
};

void loadModel(AnimationEngine& engine) {
    engine.setInputs({kModel, QString(), kHello, {}, {}});
    ASSERT_TRUE(engine.waitForIdle(60000));
    ASSERT_TRUE(processUntil([&] { return !engine.isBusy() && engine.animator(); }, 60000));
}

double wavSeconds(const QString& path) { return parley::loadAudio(path.toStdString()).duration(); }

}  // namespace

TEST(LivePanel, AFilePlayedLiveMovesTheFaceAndRecordsATake) {
    QTemporaryDir dir;
    AnimationEngine engine;
    loadModel(engine);
    LivePanel panel(&engine);
    QSignalSpy frames(&panel, &LivePanel::frame);
    QSignalSpy live(&panel, &LivePanel::liveChanged);
    QSignalSpy takes(&panel, &LivePanel::takeRecorded);
    panel.goLiveFromFile(writeSpeech(dir, 1.5));
    ASSERT_TRUE(panel.isLive()) << panel.statusText().toStdString();
    panel.setRecording(true);
    ASSERT_TRUE(processUntil([&] { return !panel.isLive(); }, 20000));
    EXPECT_GT(frames.count(), 5);
    // The frames are the face moving: not all the same.
    const auto first = frames.first().at(0).value<std::shared_ptr<const parley::VertexSequence>>();
    const auto last = frames.last().at(0).value<std::shared_ptr<const parley::VertexSequence>>();
    ASSERT_TRUE(first && last);
    EXPECT_NE(first->data, last->data);
    ASSERT_EQ(live.count(), 2);
    EXPECT_FALSE(live.last().at(0).toBool());
    ASSERT_EQ(takes.count(), 1);
    EXPECT_NEAR(wavSeconds(takes.first().at(0).toString()), 1.5, 0.1);
}

TEST(LivePanel, ADeviceLostMidStreamEndsTheSessionAndKeepsTheTake) {
    AnimationEngine engine;
    loadModel(engine);
    LivePanel panel(&engine);
    QSignalSpy takes(&panel, &LivePanel::takeRecorded);
    panel.goLive(std::make_unique<UnpluggedInput>(600));
    ASSERT_TRUE(panel.isLive());
    panel.setRecording(true);
    ASSERT_TRUE(processUntil([&] { return !panel.isLive(); }, 10000));
    EXPECT_TRUE(panel.statusText().contains(QStringLiteral("unplugged"))) << panel.statusText().toStdString();
    ASSERT_EQ(takes.count(), 1);
    EXPECT_GT(wavSeconds(takes.first().at(0).toString()), 0.3);
    // Live again afterwards works: nothing was left half-stopped.
    QTemporaryDir dir;
    panel.goLiveFromFile(writeSpeech(dir, 0.5));
    EXPECT_TRUE(panel.isLive());
    EXPECT_TRUE(processUntil([&] { return !panel.isLive(); }, 10000));
}

// A live session on the default model, and 3 s of speech (90 frames) to push in 20 ms chunks.
class LiveSessionTest : public ::testing::Test {
protected:
    void SetUp() override {
        loadModel(engine);
        const auto animator = engine.animator();
        ASSERT_TRUE(animator);
        session = std::make_unique<LiveSession>(animator, *engine.templateMesh(), animator->neutralStyle(),
                                                parley::model::ElementGains{});
        speech = parley::loadAudio(kHello.toStdString()).mono16k;
        speech.resize(3 * 16000);
    }
    void push(std::size_t from, std::size_t to) {
        for (std::size_t at = from; at < to; at += 320)
            session->push(
                std::vector<float>(speech.begin() + std::ptrdiff_t(at), speech.begin() + std::ptrdiff_t(at + 320)));
    }
    AnimationEngine engine;
    std::unique_ptr<LiveSession> session;
    std::vector<float> speech;
};

TEST_F(LiveSessionTest, AStalledViewerDropsFramesInsteadOfQueueingThem) {
    // Nobody takes frames for the 90: at most the queue's eight are held, the rest are counted
    // as dropped, and the newest frame is what the viewer gets.
    // A second at a time, each taken by the worker before the next: faster than that would
    // drop audio instead (the other counter), which is not what this test is about.
    for (std::size_t second = 0; second < 3; ++second) {
        push(second * 16000, (second + 1) * 16000);
        ASSERT_TRUE(processUntil([&] { return session->status().frames + 4 >= 30 * (second + 1); }, 30000));
    }
    session->finish();
    ASSERT_TRUE(processUntil([&] { return session->status().frames == 90; }, 30000)) << session->status().frames;
    const LiveStatus status = session->status();
    EXPECT_EQ(status.droppedFrames, 90u - 8u);
    EXPECT_EQ(status.droppedAudioMs, 0u);
    EXPECT_TRUE(session->takeLatestFrame());
    EXPECT_FALSE(session->takeLatestFrame());  // that was all that was held
}

TEST_F(LiveSessionTest, AudioTheWorkerCannotKeepUpWithIsDroppedAndCounted) {
    // 3 s of audio pushed at once, faster than any worker: at most 2 s wait, the oldest goes.
    push(0, speech.size());
    session->finish();
    processUntil([&] { return session->status().frames >= 60; }, 30000);
    EXPECT_GT(session->status().droppedAudioMs, 0u);
    EXPECT_LE(session->status().droppedAudioMs, 1000u);
}

TEST(LivePanel, WithoutAModelOrAFileItSaysWhy) {
    QTemporaryDir dir;
    AnimationEngine engine;
    engine.setFallbackTemplate([] {
        parley::Mesh m;
        m.positions = {0, 0, 0, 1, 0, 0, 0, 1, 0};
        m.addFace({0, 1, 2});
        return m;
    });
    engine.setInputs({QString(), QString(), QString(), {}, {}});
    ASSERT_TRUE(engine.waitForIdle(20000));
    LivePanel panel(&engine);
    panel.goLiveFromFile(writeSpeech(dir, 0.5));
    EXPECT_FALSE(panel.isLive());
    EXPECT_TRUE(panel.statusText().contains(QStringLiteral("needs a model"))) << panel.statusText().toStdString();

    AnimationEngine withModel;
    loadModel(withModel);
    LivePanel other(&withModel);
    other.goLiveFromFile(dir.filePath(QStringLiteral("missing.wav")));
    EXPECT_FALSE(other.isLive());
    EXPECT_TRUE(other.statusText().contains(QStringLiteral("missing.wav"))) << other.statusText().toStdString();
    if (!QMediaDevices::audioInputs().isEmpty()) GTEST_SKIP() << "this machine has an audio input device";
    other.goLive();  // the source list holds "No input device found" first
    EXPECT_FALSE(other.isLive());
    EXPECT_TRUE(other.statusText().contains(QStringLiteral("No audio input device")))
        << other.statusText().toStdString();
}
