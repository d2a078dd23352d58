// The training monitor's feedback: a run folder holding an earlier run is not reused silently,
// a single validation point is drawn, and no ETA is shown while idle.
#include <QDir>
#include <QFile>
#include <QLabel>
#include <QTemporaryDir>
#include <QtCharts/QChartView>
#include <QtCharts/QLineSeries>
#include <gtest/gtest.h>

#include "QtTestEnvironment.h"
#include "training/TrainingMonitor.h"

using namespace parley::widgets;

TEST(TrainingMonitorFeedback, AnEarlierRunFolderIsNotReused) {
    QTemporaryDir dir;
    const QString run1 = dir.filePath(QStringLiteral("run1"));
    EXPECT_EQ(TrainingMonitor::freshRunFolder(run1), run1);   // new: used as it is
    QDir().mkpath(run1);
    EXPECT_EQ(TrainingMonitor::freshRunFolder(run1), run1);   // empty: too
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
