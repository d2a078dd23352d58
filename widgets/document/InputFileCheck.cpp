#include "document/InputFileCheck.h"

#include <QCoreApplication>
#include <QFileInfo>
#include <exception>

#include "parley/base/Audio.h"
#include "parley/base/MeshIO.h"

namespace parley::widgets {
namespace {
QString tr(const char* text) { return QCoreApplication::translate("InputFileCheck", text); }
constexpr double kMinAudioSeconds = 0.1;  // loadAudio's own minimum: shorter clips animate nothing
}  // namespace

QString InputFileCheck::audioProblem(const QString& path) {
    if (!QFileInfo(path).isFile()) return tr("the file does not exist");
    try {
        // A header read: cheap even for long files, and what libsndfile cannot open fails here.
        const parley::AudioInfo info = parley::probeAudio(path.toStdString());
        if (info.sampleRate <= 0 || info.channels <= 0 || info.frames <= 0) return tr("it holds no audio samples");
        if (info.duration() < kMinAudioSeconds)
            return tr("it is %1 s long; at least %2 s are needed")
                .arg(info.duration(), 0, 'f', 3)
                .arg(kMinAudioSeconds);
        // Float samples can be NaN or Inf, which would animate every frame as NaN: read them all
        // through loadAudio's finite check (integer PCM cannot hold either, so the header is enough).
        if (QString::fromStdString(info.format).contains(QLatin1String("float")))
            (void)parley::loadAudio(path.toStdString());
        return {};
    } catch (const std::exception& e) {
        return QString::fromUtf8(e.what());
    }
}

QString InputFileCheck::templateProblem(const QString& path, std::size_t modelVertices, std::size_t fallbackVertices) {
    if (!QFileInfo(path).isFile()) return tr("the file does not exist");
    try {
        const parley::Mesh mesh = parley::readMesh(path.toStdString());
        const std::size_t n = mesh.vertexCount();
        if (n == 0) return tr("it has no vertices");
        if (modelVertices > 0 && n != modelVertices)
            return tr("it has %L1 vertices; the model animates a template of %L2 vertices in its own order "
                      "(use Load Character… to animate a head of another topology)")
                .arg(n)
                .arg(modelVertices);
        if (mesh.faceCount() == 0 && n != fallbackVertices) return tr("it has no faces to draw");
        return {};
    } catch (const std::exception& e) {
        return QString::fromUtf8(e.what());
    }
}

}  // namespace parley::widgets
