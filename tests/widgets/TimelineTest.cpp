// The timeline's mapping between pixels and time, zooming around the cursor, and scrubbing.
#include <QSignalSpy>
#include <QTest>
#include <gtest/gtest.h>

#include "QtTestEnvironment.h"
#include "timeline/AudioPlayer.h"
#include "timeline/TimelineWidget.h"

using namespace parley::widgets;

TEST(TimelineWidget, PixelsAndTimeAgreeAndZoomKeepsTheCursor) {
    TimelineWidget t;
    t.resize(1000, 140);
    t.setDuration(10.0);
    EXPECT_DOUBLE_EQ(t.viewStart(), 0.0);
    EXPECT_DOUBLE_EQ(t.viewSpan(), 10.0);
    for (double s : {0.0, 2.5, 9.9}) EXPECT_NEAR(t.timeAt(t.xAt(s)), s, 10.0 / 984);
    const double under = t.timeAt(600);
    t.zoomAt(under, 4.0);
    EXPECT_NEAR(t.viewSpan(), 2.5, 1e-9);
    EXPECT_NEAR(t.timeAt(600), under, 0.01);
    t.setView(-5, 1.0);  // clamped into the audio
    EXPECT_DOUBLE_EQ(t.viewStart(), 0.0);
}

TEST(TimelineWidget, DragScrubs) {
    TimelineWidget t;
    t.resize(1000, 140);
    t.setDuration(4.0);
    t.show();
    QSignalSpy scrubbed(&t, &TimelineWidget::scrubbed);
    QTest::mousePress(&t, Qt::LeftButton, {}, QPoint(t.xAt(1.0), 60));
    QTest::mouseMove(&t, QPoint(t.xAt(3.0), 60));
    QTest::mouseRelease(&t, Qt::LeftButton, {}, QPoint(t.xAt(3.0), 60));
    ASSERT_GE(scrubbed.count(), 1);
    EXPECT_NEAR(scrubbed.first().at(0).toDouble(), 1.0, 0.01);
    EXPECT_NEAR(t.position(), 3.0, 0.01);
}

TEST(AudioPlayer, SilentClockSeeksAndLoops) {
    auto clip = std::make_shared<parley::AudioClip>();
    clip->originalRate = 8000;
    clip->channels = 1;
    clip->original.assign(8000, 0.f);  // one second
    AudioPlayer player;
    player.setForceSilent(true);
    player.setAudio(clip);
    EXPECT_DOUBLE_EQ(player.duration(), 1.0);
    player.seek(0.25);
    EXPECT_DOUBLE_EQ(player.position(), 0.25);
    QSignalSpy notices(&player, &AudioPlayer::notice);
    player.play();
    EXPECT_TRUE(player.isPlaying());
    EXPECT_TRUE(player.isSilent());
    EXPECT_EQ(notices.count(), 1);
    parley::widgets::testing::processUntil([&] { return player.position() > 0.3; }, 5000);
    EXPECT_GT(player.position(), 0.3);
    player.pause();
    const double paused = player.position();
    EXPECT_FALSE(player.isPlaying());
    EXPECT_DOUBLE_EQ(player.position(), paused);  // the clock stops while paused
    // Without loop, playback ends at the end.
    player.seek(0.95);
    player.play();
    parley::widgets::testing::processUntil([&] { return !player.isPlaying(); }, 5000);
    EXPECT_FALSE(player.isPlaying());
    EXPECT_DOUBLE_EQ(player.position(), 1.0);
    // With loop, it wraps instead.
    player.setLoop(true);
    player.seek(0.95);
    player.play();
    parley::widgets::testing::processUntil([&] { return player.position() < 0.5; }, 5000);
    EXPECT_TRUE(player.isPlaying());
    EXPECT_LT(player.position(), 0.5);
}
