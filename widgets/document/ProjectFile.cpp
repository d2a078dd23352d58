#include "document/ProjectFile.h"

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <algorithm>

#include "parley/base/AtomicFile.h"
#include "parley/base/Error.h"

namespace parley::widgets {
namespace {

QString storePath(const QString& path, const QDir& base) {
    if (path.isEmpty()) return path;
    const QString absolute = QFileInfo(path).absoluteFilePath();
    const QString relative = base.relativeFilePath(absolute);
    return relative.startsWith(QLatin1String("..")) ? absolute : relative;
}

QString loadPath(const QString& stored, const QDir& base) {
    if (stored.isEmpty() || QFileInfo(stored).isAbsolute()) return stored;
    return QDir::cleanPath(base.absoluteFilePath(stored));
}

QJsonArray intArray(const QVector<int>& values) {
    QJsonArray a;
    for (int v : values) a.append(v);
    return a;
}

QVector<int> readIntArray(const QJsonValue& value, const QString& file, const char* what) {
    QVector<int> out;
    if (value.isUndefined()) return out;
    if (!value.isArray()) throw Error(file.toStdString(), std::string(what) + " must be an array of integers");
    for (const QJsonValue& v : value.toArray()) {
        if (!v.isDouble() || v.toDouble() < 0 || v.toDouble() != double(v.toInt()))
            throw Error(file.toStdString(), std::string(what) + " holds a value that is not a non-negative integer");
        out.append(v.toInt());
    }
    return out;
}

QJsonObject characterObject(const CharacterState& c, const QDir& base) {
    QJsonObject o;
    o[QStringLiteral("mesh")] = storePath(c.meshPath, base);
    o[QStringLiteral("binding")] = storePath(c.bindingPath, base);
    o[QStringLiteral("inUse")] = c.inUse;
    QJsonArray landmarks;
    for (const CharacterLandmark& l : c.landmarks) {
        QJsonObject lo;
        lo[QStringLiteral("name")] = l.name;
        lo[QStringLiteral("position")] = QJsonArray{l.position[0], l.position[1], l.position[2]};
        if (l.guessed) lo[QStringLiteral("guessed")] = true;
        landmarks.append(lo);
    }
    o[QStringLiteral("landmarks")] = landmarks;
    return o;
}

CharacterState readCharacterState(const QJsonValue& value, const QDir& base, const std::string& file) {
    CharacterState c;
    if (value.isUndefined()) return c;  // projects from before characters
    if (!value.isObject()) throw Error(file, "\"character\" must be an object");
    const QJsonObject o = value.toObject();
    c.meshPath = loadPath(o.value(QStringLiteral("mesh")).toString(), base);
    c.bindingPath = loadPath(o.value(QStringLiteral("binding")).toString(), base);
    c.inUse = o.value(QStringLiteral("inUse")).toBool(false);
    for (const QJsonValue& v : o.value(QStringLiteral("landmarks")).toArray()) {
        const QJsonObject lo = v.toObject();
        CharacterLandmark l;
        l.name = lo.value(QStringLiteral("name")).toString();
        if (l.name.isEmpty()) throw Error(file, "a character landmark has no \"name\"");
        const QJsonArray p = lo.value(QStringLiteral("position")).toArray();
        if (p.size() != 3)
            throw Error(file, "character landmark \"" + l.name.toStdString() + "\" needs a position of three numbers");
        for (int k = 0; k < 3; ++k) {
            if (!p[k].isDouble())
                throw Error(file, "character landmark \"" + l.name.toStdString() +
                                      "\" has a position that is not three numbers");
            l.position[std::size_t(k)] = p[k].toDouble();
        }
        l.guessed = lo.value(QStringLiteral("guessed")).toBool(false);
        const bool duplicate = std::any_of(c.landmarks.begin(), c.landmarks.end(),
                                           [&](const CharacterLandmark& o2) { return o2.name == l.name; });
        if (duplicate) throw Error(file, "character landmark \"" + l.name.toStdString() + "\" appears twice");
        c.landmarks.append(l);
    }
    return c;
}

}  // namespace

QByteArray serializeProject(const ProjectState& state, const QString& projectPath) {
    const QDir base = QFileInfo(projectPath).absoluteDir();
    QJsonObject root;
    root[QStringLiteral("format")] = QStringLiteral("parley-project");
    root[QStringLiteral("version")] = kProjectFormatVersion;
    root[QStringLiteral("checkpoint")] = storePath(state.checkpointPath, base);
    root[QStringLiteral("template")] = storePath(state.templatePath, base);
    root[QStringLiteral("audio")] = storePath(state.audioPath, base);

    QJsonArray mix;
    for (const StyleEntry& e : state.styleMix) {
        QJsonObject o;
        o[QStringLiteral("id")] = e.id;
        o[QStringLiteral("name")] = e.name;
        o[QStringLiteral("path")] = storePath(e.path, base);
        o[QStringLiteral("fps")] = e.fps;
        if (e.stride != 1) o[QStringLiteral("stride")] = e.stride;
        o[QStringLiteral("weight")] = e.weight;
        mix.append(o);
    }
    root[QStringLiteral("styleMix")] = mix;

    QJsonArray regions;
    for (const RegionAdjustment& r : state.regions) {
        QJsonObject o;
        o[QStringLiteral("name")] = r.name;
        o[QStringLiteral("gain")] = r.gain;
        if (!r.elements.isEmpty()) o[QStringLiteral("elements")] = intArray(r.elements);
        if (!r.vertices.isEmpty()) o[QStringLiteral("vertices")] = intArray(r.vertices);
        regions.append(o);
    }
    root[QStringLiteral("regions")] = regions;

    QJsonObject ex;
    ex[QStringLiteral("format")] = state.exportSettings.format;
    ex[QStringLiteral("path")] = storePath(state.exportSettings.path, base);
    ex[QStringLiteral("firstFrame")] = state.exportSettings.firstFrame;
    ex[QStringLiteral("lastFrame")] = state.exportSettings.lastFrame;
    ex[QStringLiteral("fps")] = state.exportSettings.fps;
    root[QStringLiteral("export")] = ex;
    if (!state.character.isEmpty()) root[QStringLiteral("character")] = characterObject(state.character, base);
    return QJsonDocument(root).toJson(QJsonDocument::Indented);
}

ProjectState deserializeProject(const QByteArray& json, const QString& projectPath) {
    const std::string file = projectPath.toStdString();
    QJsonParseError parseError;
    const QJsonDocument doc = QJsonDocument::fromJson(json, &parseError);
    if (parseError.error != QJsonParseError::NoError)
        throw Error(file, "not valid JSON at offset " + std::to_string(parseError.offset) + ": " +
                              parseError.errorString().toStdString());
    if (!doc.isObject()) throw Error(file, "the top level is not a JSON object");
    const QJsonObject root = doc.object();
    if (root.value(QStringLiteral("format")).toString() != QLatin1String("parley-project"))
        throw Error(file, "not a Parley project (missing \"format\": \"parley-project\")");
    const int version = root.value(QStringLiteral("version")).toInt(0);
    if (version < 1 || version > kProjectFormatVersion)
        throw Error(file, "project format version " + std::to_string(version) +
                              " is not supported (this Parley reads 1.." + std::to_string(kProjectFormatVersion) + ")");

    const QDir base = QFileInfo(projectPath).absoluteDir();
    ProjectState s;
    s.checkpointPath = loadPath(root.value(QStringLiteral("checkpoint")).toString(), base);
    s.templatePath = loadPath(root.value(QStringLiteral("template")).toString(), base);
    s.audioPath = loadPath(root.value(QStringLiteral("audio")).toString(), base);

    for (const QJsonValue& v : root.value(QStringLiteral("styleMix")).toArray()) {
        const QJsonObject o = v.toObject();
        StyleEntry e;
        e.id = o.value(QStringLiteral("id")).toString();
        e.name = o.value(QStringLiteral("name")).toString();
        e.path = loadPath(o.value(QStringLiteral("path")).toString(), base);
        e.fps = o.value(QStringLiteral("fps")).toDouble(30.0);
        e.stride = std::max(1, o.value(QStringLiteral("stride")).toInt(1));
        e.weight = o.value(QStringLiteral("weight")).toDouble(1.0);
        if (e.id.isEmpty()) throw Error(file, "a style clip has no \"id\"");
        if (e.weight < 0) throw Error(file, "style clip \"" + e.name.toStdString() + "\" has a negative weight");
        s.styleMix.append(e);
    }
    for (const QJsonValue& v : root.value(QStringLiteral("regions")).toArray()) {
        const QJsonObject o = v.toObject();
        RegionAdjustment r;
        r.name = o.value(QStringLiteral("name")).toString();
        r.gain = o.value(QStringLiteral("gain")).toDouble(1.0);
        r.elements = readIntArray(o.value(QStringLiteral("elements")), projectPath, "region elements");
        r.vertices = readIntArray(o.value(QStringLiteral("vertices")), projectPath, "region vertices");
        if (r.gain < 0) throw Error(file, "region \"" + r.name.toStdString() + "\" has a negative gain");
        s.regions.append(r);
    }
    const QJsonObject ex = root.value(QStringLiteral("export")).toObject();
    s.exportSettings.format = ex.value(QStringLiteral("format")).toString(QStringLiteral("pc2"));
    s.exportSettings.path = loadPath(ex.value(QStringLiteral("path")).toString(), base);
    s.exportSettings.firstFrame = ex.value(QStringLiteral("firstFrame")).toInt(0);
    s.exportSettings.lastFrame = ex.value(QStringLiteral("lastFrame")).toInt(0);
    s.exportSettings.fps = ex.value(QStringLiteral("fps")).toDouble(0);
    s.character = readCharacterState(root.value(QStringLiteral("character")), base, file);
    return s;
}

ProjectState readProjectFile(const QString& path) {
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly)) throw Error(path.toStdString(), f.errorString().toStdString());
    return deserializeProject(f.readAll(), path);
}

void writeProjectFile(const QString& path, const ProjectState& state) {
    writeFileAtomically(path.toStdString(), serializeProject(state, path).toStdString());
}

}  // namespace parley::widgets
