#include "library/LibraryClip.h"

#include <QDir>
#include <QFileInfo>
#include <algorithm>
#include <cmath>

#include "parley/base/Dataset.h"
#include "parley/base/SequenceIO.h"

namespace parley::widgets {

StyleEntry LibraryClip::toStyleEntry() const {
    StyleEntry e;
    e.id = id;
    e.name = name;
    e.path = path;
    e.fps = fps;
    e.stride = stride;
    e.weight = 1.0;
    return e;
}

QVector<float> motionSparkline(const parley::VertexSequence& s, int points) {
    QVector<float> out;
    if (s.frames == 0 || s.vertices == 0 || points <= 0) return out;
    std::vector<double> mean(s.vertices * 3, 0.0);
    for (std::size_t t = 0; t < s.frames; ++t)
        for (std::size_t i = 0; i < s.vertices * 3; ++i) mean[i] += s.frame(t)[i];
    for (double& m : mean) m /= double(s.frames);
    std::vector<double> energy(s.frames, 0.0);
    for (std::size_t t = 0; t < s.frames; ++t) {
        double sum = 0;
        const float* f = s.frame(t);
        for (std::size_t i = 0; i < s.vertices * 3; ++i) sum += (f[i] - mean[i]) * (f[i] - mean[i]);
        energy[t] = std::sqrt(sum / double(s.vertices));
    }
    const double peak = *std::max_element(energy.begin(), energy.end());
    const int n = std::min<int>(points, int(s.frames));
    for (int p = 0; p < n; ++p) {
        const std::size_t a = std::size_t(p) * s.frames / std::size_t(n),
                          b = std::size_t(p + 1) * s.frames / std::size_t(n);
        double m = 0;
        for (std::size_t t = a; t < std::max(b, a + 1); ++t) m = std::max(m, energy[t]);
        out.append(peak > 0 ? float(m / peak) : 0.f);
    }
    return out;
}

namespace {
QVector<LibraryClip> readClips(const parley::Dataset& dataset, const std::vector<parley::ClipRef>& clips,
                               const parley::Progress& progress) {
    QVector<LibraryClip> out;
    for (std::size_t i = 0; i < clips.size(); ++i) {
        progress.checkCancelled();
        const parley::ClipRef& ref = clips[i];
        const parley::VertexSequence seq = dataset.loadVertices(ref);
        LibraryClip c;
        c.path = QString::fromStdString(ref.verticesPath);
        c.id = c.path + QStringLiteral("#") + QString::fromStdString(ref.subject) + QStringLiteral("/") +
               QString::fromStdString(ref.sentence);
        c.name = QString::fromStdString(ref.subject + " · " + ref.sentence);
        c.group = QString::fromStdString(ref.subject);
        c.audioPath = QString::fromStdString(ref.audioPath);
        c.stride = dataset.frameStride();
        c.fps = dataset.fps() * c.stride;
        c.frames = int(seq.frames);
        c.vertices = int(seq.vertices);
        c.duration = seq.duration();
        c.sparkline = motionSparkline(seq);
        out.append(c);
        progress.report(double(i + 1) / double(clips.size()), ref.subject + "/" + ref.sentence);
    }
    return out;
}
}  // namespace

QVector<LibraryClip> scanDataset(const QString& root, const parley::Progress& progress) {
    const parley::Dataset dataset = parley::Dataset::open(root.toStdString());
    return readClips(dataset, dataset.clips(), progress);
}

QVector<LibraryClip> scanTrainingSplit(const QString& root, const QString& group, const parley::Progress& progress) {
    const parley::Dataset dataset = parley::Dataset::open(root.toStdString());
    QVector<LibraryClip> clips = readClips(dataset, dataset.splits().train, progress);
    for (LibraryClip& c : clips) {
        c.id = QStringLiteral("training:") + c.id;
        c.group = group;
    }
    return clips;
}

LibraryClip importSequence(const QString& path, double fps) {
    const parley::VertexSequence seq = parley::readSequence(path.toStdString(), fps);
    LibraryClip c;
    c.path = QFileInfo(path).absoluteFilePath();
    c.id = c.path;
    c.name = QFileInfo(path).completeBaseName();
    c.group = QObject::tr("Imported");
    c.fps = seq.fps;
    c.frames = int(seq.frames);
    c.vertices = int(seq.vertices);
    c.duration = seq.duration();
    c.sparkline = motionSparkline(seq);
    return c;
}

}  // namespace parley::widgets
