// Preferences: the HuBERT weights path goes to QSettings and comes back in a new dialog; Check
// tells a usable folder from an incomplete one and, with nothing anywhere, shows the download
// instructions. The training monitor passes the stored path on and refuses a HuBERT config
// without weights with those instructions instead of failing after loading the data.
#include <QAbstractButton>
#include <QApplication>
#include <QDir>
#include <QFile>
#include <QMessageBox>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <gtest/gtest.h>

#include "QtTestEnvironment.h"
#include "settings/HubertWeightsSetting.h"
#include "settings/PreferencesDialog.h"
#include "training/TrainingMonitor.h"
#include "training/TrainingSession.h"

using namespace parley::widgets;

namespace {
void touch(const QString& path, const QByteArray& bytes = "{}") {
    QFile f(path);
    ASSERT_TRUE(f.open(QIODevice::WriteOnly));
    f.write(bytes);
}

// Points the default place at an empty folder and clears the stored path, for one test.
class Preferences : public ::testing::Test {
protected:
    void SetUp() override {
        ASSERT_TRUE(emptyRoot_.isValid());
        saved_ = qgetenv("PARLEY_HUBERT_DIR");
        qputenv("PARLEY_HUBERT_DIR", emptyRoot_.path().toUtf8());
        HubertWeightsSetting::setPath({});
    }
    void TearDown() override {
        HubertWeightsSetting::setPath({});
        if (saved_.isEmpty()) qunsetenv("PARLEY_HUBERT_DIR");
        else qputenv("PARLEY_HUBERT_DIR", saved_);
    }
    QTemporaryDir emptyRoot_;
    QByteArray saved_;
};
}  // namespace

TEST_F(Preferences, HubertWeightsRoundTripThroughSettings) {
    QTemporaryDir weights;
    touch(weights.filePath(QStringLiteral("config.json")));
    touch(weights.filePath(QStringLiteral("model.safetensors")));
    {
        PreferencesDialog dialog;
        EXPECT_TRUE(dialog.hubertWeights().isEmpty());
        dialog.setHubertWeights(weights.path() + QStringLiteral("/"));
        const HubertWeightsCheck c = dialog.checkHubertWeights();
        EXPECT_TRUE(c.found) << c.message.toStdString();
        EXPECT_TRUE(dialog.checkResultText().contains(weights.path()));
        QSignalSpy changed(&dialog, &PreferencesDialog::hubertWeightsChanged);
        dialog.accept();
        ASSERT_EQ(changed.count(), 1);
        EXPECT_EQ(changed.at(0).at(0).toString(), QDir::cleanPath(weights.path()));
    }
    EXPECT_EQ(HubertWeightsSetting::path(), QDir::cleanPath(weights.path()));
    {
        PreferencesDialog again;  // a new dialog reads it back
        EXPECT_EQ(again.hubertWeights(), QDir::cleanPath(weights.path()));
        EXPECT_TRUE(again.checkResultText().startsWith(QStringLiteral("Found HuBERT weights")));
        again.setHubertWeights(QString());
        again.accept();
    }
    EXPECT_TRUE(HubertWeightsSetting::path().isEmpty());
    {
        PreferencesDialog cancelled;
        cancelled.setHubertWeights(weights.path());
        cancelled.reject();  // Cancel stores nothing
    }
    EXPECT_TRUE(HubertWeightsSetting::path().isEmpty());

    TrainingMonitor monitor;
    HubertWeightsSetting::setPath(weights.path());
    EXPECT_EQ(monitor.options().hubertWeights, QDir::cleanPath(weights.path()).toStdString());
}

TEST_F(Preferences, CheckNamesWhatIsMissing) {
    QTemporaryDir weights;
    touch(weights.filePath(QStringLiteral("model.safetensors")));  // no config.json
    HubertWeightsCheck c = HubertWeightsSetting::check(weights.path());
    EXPECT_FALSE(c.found);
    EXPECT_TRUE(c.message.contains(weights.path()));
    EXPECT_TRUE(c.message.contains(QStringLiteral("config.json"))) << c.message.toStdString();

    c = HubertWeightsSetting::check(weights.filePath(QStringLiteral("nope.pt")));
    EXPECT_FALSE(c.found);
    EXPECT_TRUE(c.message.contains(QStringLiteral("nope.pt"))) << c.message.toStdString();

    touch(weights.filePath(QStringLiteral("state.pt")));
    EXPECT_TRUE(HubertWeightsSetting::check(weights.filePath(QStringLiteral("state.pt"))).found);
}

TEST_F(Preferences, NothingFoundShowsTheDownloadInstructions) {
    const HubertWeightsCheck c = HubertWeightsSetting::check(QString());
    EXPECT_FALSE(c.found);
    EXPECT_TRUE(c.message.contains(HubertWeightsSetting::downloadInstructions())) << c.message.toStdString();
    EXPECT_TRUE(c.message.contains(QStringLiteral("model.safetensors")));
    EXPECT_TRUE(c.message.contains(emptyRoot_.path() + QStringLiteral("/hubert-large-ll60k")));
    PreferencesDialog dialog;
    EXPECT_TRUE(dialog.checkResultText().contains(HubertWeightsSetting::downloadInstructions()));

    // Once the files are where the instructions say, the default place is found.
    QDir(emptyRoot_.path()).mkpath(QStringLiteral("hubert-large-ll60k"));
    touch(emptyRoot_.filePath(QStringLiteral("hubert-large-ll60k/config.json")));
    touch(emptyRoot_.filePath(QStringLiteral("hubert-large-ll60k/model.safetensors")));
    EXPECT_TRUE(dialog.checkHubertWeights().found) << dialog.checkResultText().toStdString();
}

TEST_F(Preferences, HubertConfigWithoutWeightsShowsInstructionsInsteadOfTraining) {
    QTemporaryDir dir;
    const QString config = dir.filePath(QStringLiteral("hubert.json"));
    touch(config, R"({"preset": "hubert-test", "encoder": "hubert"})");
    TrainingMonitor monitor;
    monitor.setDatasetFolder(dir.path());
    monitor.setPreset(config);
    EXPECT_EQ(monitor.options().config, config.toStdString());
    monitor.startTraining();
    EXPECT_EQ(monitor.session()->state(), TrainingSession::State::Idle);
    QMessageBox* box = nullptr;
    for (QWidget* w : QApplication::topLevelWidgets())
        if (w->objectName() == QLatin1String("hubertInstructions") && w->isVisible())
            box = qobject_cast<QMessageBox*>(w);
    ASSERT_NE(box, nullptr);
    EXPECT_TRUE(box->informativeText().contains(HubertWeightsSetting::downloadInstructions()));
    QSignalSpy prefs(&monitor, &TrainingMonitor::preferencesRequested);
    for (QAbstractButton* b : box->buttons())
        if (b->text().startsWith(QStringLiteral("Preferences"))) b->click();
    EXPECT_EQ(prefs.count(), 1);
    EXPECT_TRUE(monitor.statusText().contains(QStringLiteral("HuBERT")));
}

TEST_F(Preferences, PaperHubertPresetAlsoAsksForWeights) {
    QTemporaryDir dir;
    TrainingMonitor monitor;
    monitor.setDatasetFolder(dir.path());
    monitor.setPreset(QStringLiteral("paper-hubert"));
    EXPECT_EQ(monitor.options().config, "paper-hubert");
    monitor.startTraining();
    EXPECT_EQ(monitor.session()->state(), TrainingSession::State::Idle);
    bool shown = false;
    for (QWidget* w : QApplication::topLevelWidgets())
        shown = shown || (w->objectName() == QLatin1String("hubertInstructions") && w->isVisible());
    EXPECT_TRUE(shown);
}

// Weights that vanish between the monitor's check and the run (or a wrong explicit path) end the
// session with the typed error, which the session reports as its own signal, not as text to match.
TEST_F(Preferences, SessionReportsMissingWeightsAsItsOwnSignal) {
    QTemporaryDir dir;
    TrainingSession session;
    QSignalSpy failed(&session, &TrainingSession::failed);
    QSignalSpy missing(&session, &TrainingSession::hubertWeightsMissing);
    parley::model::TrainOptions o;
    o.dataDir = dir.path().toStdString();
    o.runDir = dir.filePath(QStringLiteral("run")).toStdString();
    o.config = "paper-hubert";
    o.hubertWeights = dir.filePath(QStringLiteral("no-such-weights")).toStdString();
    session.start(o);
    ASSERT_TRUE(parley::widgets::testing::processUntil([&] { return missing.count() > 0; }, 60000));
    EXPECT_EQ(failed.count(), 1);
    EXPECT_TRUE(missing.first().at(0).toString().contains(QStringLiteral("no-such-weights")));
    EXPECT_EQ(session.state(), TrainingSession::State::Failed);
}
