// The training monitor's feedback: a run folder holding an earlier run is not reused silently,
// a single validation point is drawn, no ETA is shown while idle, and one ETA while training.
#include <QDir>
#include <QFile>
#include <QLabel>
#include <QTemporaryDir>
#include <QtCharts/QChartView>
#include <QtCharts/QLineSeries>
#include <QtCharts/QValueAxis>
#include <gtest/gtest.h>

#include <cmath>

#include "QtTestEnvironment.h"
#include "training/TrainingMonitor.h"
#include "training/TrainingSession.h"

using namespace parley::widgets;

TEST(TrainingMonitorFeedback, AnEarlierRunFolderIsNotReused) {
    QTemporaryDir dir;
    const QString run1 = dir.filePath(QStringLiteral("run1"));
    EXPECT_EQ(TrainingMonitor::freshRunFolder(run1), run1);  // new: used as it is
    QDir().mkpath(run1);
    EXPECT_EQ(TrainingMonitor::freshRunFolder(run1), run1);  // empty: too
    QFile f(run1 + QStringLiteral("/latest.parleymodel"));
    ASSERT_TRUE(f.open(QIODevice::WriteOnly));
    f.close();
    EXPECT_EQ(TrainingMonitor::freshRunFolder(run1), dir.filePath(QStringLiteral("run2")));
    const QString voca = dir.filePath(QStringLiteral("voca"));
    QDir().mkpath(voca + QStringLiteral("/logs"));
    EXPECT_EQ(TrainingMonitor::freshRunFolder(voca), dir.filePath(QStringLiteral("voca-2")));
}

TEST(TrainingMonitorFeedback, ValidationPointsAreDrawnAloneAndNoEtaWhileIdle) {
    TrainingMonitor monitor;
    int validation = 0;
    for (auto* view : monitor.findChildren<QChartView*>())
        for (QAbstractSeries* s : view->chart()->series())
            if (auto* line = qobject_cast<QLineSeries*>(s); line && line->pointsVisible()) ++validation;
    EXPECT_EQ(validation, 4);
    bool staleEta = false;
    for (auto* l : monitor.findChildren<QLabel*>())
        staleEta = staleEta || (l->text().startsWith(QStringLiteral("ETA ")) && l->text() != QStringLiteral("ETA —"));
    EXPECT_FALSE(staleEta);
}

// Two ETAs at once (the label's and the one in core's progress line) disagreed: only the
// label's is shown, the rest of the progress line stays.
TEST(TrainingMonitorFeedback, OneEtaOnScreen) {
    TrainingMonitor monitor;
    emit monitor.session()->progressChanged(
        0.35, QStringLiteral("epoch 1/3 step 80/288 loss 2.472 2.783 steps/s ETA 1m14s"), 147);
    EXPECT_EQ(monitor.statusText(), QStringLiteral("epoch 1/3 step 80/288 loss 2.472 2.783 steps/s"));
    int etas = 0;
    for (auto* l : monitor.findChildren<QLabel*>()) etas += l->text().contains(QStringLiteral("ETA")) ? 1 : 0;
    EXPECT_EQ(etas, 1);
}

// The step axis is labelled with whole numbers ("%d"): its ticks must fall on whole steps before
// the first loss point arrives too (five ticks over 0..10 read "0 2 5 7 10").
TEST(TrainingMonitorFeedback, StepAxisTicksFallOnWholeSteps) {
    TrainingMonitor monitor;
    bool found = false;
    for (auto* view : monitor.findChildren<QChartView*>())
        for (QAbstractAxis* a : view->chart()->axes(Qt::Horizontal))
            if (auto* axis = qobject_cast<QValueAxis*>(a); axis && axis->titleText() == QStringLiteral("step")) {
                found = true;
                const double spacing = (axis->max() - axis->min()) / (axis->tickCount() - 1);
                EXPECT_DOUBLE_EQ(spacing, std::round(spacing)) << axis->tickCount() << " ticks over " << axis->max();
            }
    EXPECT_TRUE(found);
}
