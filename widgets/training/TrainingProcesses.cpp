#include "training/TrainingProcesses.h"

#include <signal.h>
#include <sys/prctl.h>

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>

#include "parley/base/Error.h"
#include "parley/hubert/WeightsLocation.h"

namespace parley::widgets {
namespace {

constexpr int kPollMs = 50;
constexpr qsizetype kStderrKept = 16 * 1024;

QString q(const std::string& s) { return QString::fromStdString(s); }

// What the job said about itself, gathered from its records.
struct JobReport {
    std::string checkpoint;
    QString launcherError, firstRankError, errorKind;
    int failedRank = -1;
};

void handle(const QJsonObject& r, const TrainingProcesses& run, const parley::model::TrainEvents& events,
            const parley::Progress& progress, JobReport& report) {
    const QString type = r.value(QStringLiteral("type")).toString();
    auto num = [&r](const char* key) { return r.value(QLatin1String(key)).toDouble(); };
    if (type == QLatin1String("progress")) {
        progress.report(num("fraction"), r.value(QStringLiteral("message")).toString().toStdString());
    } else if (type == QLatin1String("loss") && events.onLoss) {
        parley::model::LossPoint p;
        p.step = long(num("step"));
        p.epoch = num("epoch");
        p.total = num("total");
        p.reconstruction = num("rec");
        p.l1 = num("l1");
        p.contact = num("contact");  // absent (0) when the lip contact term is off
        p.lr = num("lr");
        events.onLoss(p);
    } else if (type == QLatin1String("val") && events.onValidation) {
        parley::model::ValidationPoint v;
        v.step = long(num("step"));
        v.epoch = num("epoch");
        v.loss = num("rec");
        v.lipMax = num("lip_max");
        v.lipMean = num("lip_mean");
        v.upperMean = num("upper_mean");
        v.faceMean = num("face_mean");
        events.onValidation(v);
    } else if (type == QLatin1String("checkpoint")) {
        report.checkpoint = r.value(QStringLiteral("path")).toString().toStdString();
        if (events.onCheckpoint) events.onCheckpoint(report.checkpoint);
    } else if (type == QLatin1String("done")) {
        report.checkpoint = r.value(QStringLiteral("checkpoint")).toString().toStdString();
    } else if (type == QLatin1String("ranks") && events.onRankThroughput) {
        parley::model::RankThroughput t;
        t.step = long(num("step"));
        const QJsonArray steps = r.value(QStringLiteral("steps_per_s")).toArray();
        const QJsonArray samples = r.value(QStringLiteral("samples_per_s")).toArray();
        const QJsonArray waiting = r.value(QStringLiteral("waiting")).toArray();
        for (qsizetype i = 0; i < steps.size(); ++i)
            t.ranks.push_back({steps.at(i).toDouble(), samples.at(i).toDouble(), waiting.at(i).toDouble()});
        events.onRankThroughput(t);
    } else if (type == QLatin1String("rank_started") && run.onRankStarted) {
        run.onRankStarted(int(num("rank")), qint64(num("pid")));
    } else if (type == QLatin1String("warning") && events.onWarning) {
        events.onWarning(r.value(QStringLiteral("message")).toString().toStdString());
    } else if (type == QLatin1String("error")) {
        const QString message = r.value(QStringLiteral("message")).toString();
        if (r.value(QStringLiteral("kind")).isString()) report.errorKind = r.value(QStringLiteral("kind")).toString();
        if (!r.contains(QStringLiteral("rank"))) report.launcherError = message;
        else if (report.firstRankError.isEmpty()) {
            report.firstRankError = message;
            report.failedRank = r.value(QStringLiteral("rank")).toInt();
        }
    }
}

QString lastLine(const QByteArray& text) {
    const QList<QByteArray> lines = text.trimmed().split('\n');
    return lines.isEmpty() ? QString() : QString::fromUtf8(lines.back()).trimmed();
}

}  // namespace

QStringList trainCommandArguments(const parley::model::TrainOptions& o, int processes) {
    QStringList a{QStringLiteral("train"),    QStringLiteral("--progress-json"),
                  QStringLiteral("--data"),   q(o.dataDir),
                  QStringLiteral("--out"),    q(o.runDir),
                  QStringLiteral("--config"), q(o.config)};
    if (processes > 1) a << QStringLiteral("--nproc") << QString::number(processes);
    auto number = [&a](const char* name, long value) { a << QLatin1String(name) << QString::number(value); };
    if (o.epochs >= 0) number("--epochs", o.epochs);
    if (o.maxSteps >= 0) number("--steps", o.maxSteps);
    if (o.batch > 0) number("--batch", o.batch);
    if (o.threads > 0) number("--threads", o.threads);
    if (o.keepEvery > 0) number("--keep-every", o.keepEvery);
    number("--seed", long(o.seed));
    if (o.resume) a << QStringLiteral("--resume");
    if (o.noComposite) a << QStringLiteral("--no-composite");
    if (o.noRegional) a << QStringLiteral("--no-regional");
    a << QStringLiteral("--style-ref") << q(o.styleReference) << QStringLiteral("--device") << q(o.device);
    a << QStringLiteral("--batchnorm") << (o.syncBatchNorm ? QStringLiteral("sync") : QStringLiteral("local"));
    if (!o.hubertWeights.empty()) a << QStringLiteral("--hubert") << q(o.hubertWeights);
    if (!o.augment.empty()) a << QStringLiteral("--augment") << q(o.augment);
    if (!o.shipPath.empty()) a << QStringLiteral("--ship") << q(o.shipPath);
    return a;
}

std::string trainInProcesses(const TrainingProcesses& run, const parley::model::TrainEvents& events,
                             const parley::Progress& progress) {
    if (run.cli.isEmpty()) throw Error("no parley-cli to start the training processes with");
    QProcess process;
    process.setProgram(run.cli);
    process.setArguments(trainCommandArguments(run.options, run.processes));
    // The job ends with the GUI: its launcher gets SIGTERM (and passes it on) if the GUI dies.
    process.setChildProcessModifier([] { ::prctl(PR_SET_PDEATHSIG, SIGTERM); });
    process.start();
    if (!process.waitForStarted(30000))
        throw Error(run.cli.toStdString(),
                    "cannot start the training processes: " + process.errorString().toStdString());

    JobReport report;
    QByteArray stderrTail;
    bool stopSent = false;
    auto drain = [&] {
        while (process.canReadLine()) {
            const QByteArray line = process.readLine().trimmed();
            if (!line.startsWith('{')) continue;  // not a record (nothing else is written there)
            const QJsonDocument doc = QJsonDocument::fromJson(line);
            if (doc.isObject()) handle(doc.object(), run, events, progress, report);
        }
        stderrTail.append(process.readAllStandardError());
        if (stderrTail.size() > kStderrKept) stderrTail = stderrTail.right(kStderrKept);
    };
    for (bool done = false; !done;) {
        done = process.waitForFinished(kPollMs);
        if (!done && process.state() == QProcess::NotRunning) done = true;
        drain();
        if (!done && !stopSent && progress.cancelled()) {
            process.terminate();  // SIGTERM: the launcher stops its ranks after the same step
            stopSent = true;
        }
    }
    drain();

    const bool crashed = process.exitStatus() == QProcess::CrashExit;
    const int code = process.exitCode();
    if (!crashed && code == 0) return report.checkpoint;
    // Stopped as asked (the ranks saved first), or asked before its handlers were in place and
    // ended by SIGTERM: a cancel, reported as core reports one.
    if ((!crashed && code == 130) || (stopSent && crashed)) throw parley::Cancelled();
    QString message = report.launcherError.isEmpty() ? report.firstRankError : report.launcherError;
    if (!report.launcherError.isEmpty() && !report.firstRankError.isEmpty())
        message += QStringLiteral(" (rank %1: %2)").arg(report.failedRank).arg(report.firstRankError);
    if (message.isEmpty()) message = lastLine(stderrTail);
    if (message.isEmpty())
        message = crashed ? QStringLiteral("%1 crashed").arg(run.cli)
                          : QStringLiteral("%1 exited with status %2").arg(run.cli).arg(code);
    if (report.errorKind == QLatin1String("hubert-weights-missing"))
        throw parley::hubert::WeightsNotFound(message.toStdString());
    throw Error(message.toStdString());
}

}  // namespace parley::widgets
