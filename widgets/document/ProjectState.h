#pragma once
// The content of a .parley project: plain values, compared and copied freely, so undo commands
// can hold the before/after of exactly the part they change.
#include <QString>
#include <QVector>
#include <array>

namespace parley::widgets {

// One reference clip in the style mix. `id` identifies the clip across sessions (its vertex file,
// plus "#subject/sentence" for dataset clips); `path` is where its vertices are read from.
struct StyleEntry {
    QString id;
    QString name;
    QString path;
    double fps = 30.0;  // the rate of the file's frames
    int stride = 1;     // take every stride-th frame (VOCASET ships 60 fps, used at 30)
    double weight = 1.0;
    bool operator==(const StyleEntry& o) const {
        return id == o.id && name == o.name && path == o.path && fps == o.fps && stride == o.stride &&
               weight == o.weight;
    }
};

// A regional intensity adjustment: scale the motion of chosen elements of W, or of the elements
// that drive a painted set of vertices, by `gain` (brows x1.5, lips x0.8).
struct RegionAdjustment {
    QString name;
    QVector<int> elements;  // explicit elements of W (inspector selection)
    QVector<int> vertices;  // a painted region; its elements are found through W's magnitudes
    double gain = 1.0;
    bool operator==(const RegionAdjustment& o) const {
        return name == o.name && elements == o.elements && vertices == o.vertices && gain == o.gain;
    }
};

struct ExportSettings {
    QString format = QStringLiteral("pc2");  // "obj", "pc2", "mdd", "npy"
    QString path;
    int firstFrame = 0;
    int lastFrame = 0;  // 0 = to the end
    double fps = 0;     // 0 = the animation's
    bool operator==(const ExportSettings& o) const {
        return format == o.format && path == o.path && firstFrame == o.firstFrame && lastFrame == o.lastFrame &&
               fps == o.fps;
    }
};

// A landmark on the user's character, in the character mesh's own coordinates and units.
// `guessed`: placed by "Guess the rest" rather than by the user.
struct CharacterLandmark {
    QString name;
    std::array<double, 3> position{0, 0, 0};
    bool guessed = false;
    bool operator==(const CharacterLandmark& o) const {
        return name == o.name && position == o.position && guessed == o.guessed;
    }
};

// The user's character: the mesh the landmarks are placed on, the fitted binding (.parleychar)
// and whether the viewport and export use it. An empty meshPath with a binding means the
// binding's own copy of the mesh.
struct CharacterState {
    QString meshPath;
    QString bindingPath;
    QVector<CharacterLandmark> landmarks;
    bool inUse = false;
    bool isEmpty() const { return meshPath.isEmpty() && bindingPath.isEmpty() && landmarks.isEmpty() && !inUse; }
    bool operator==(const CharacterState& o) const {
        return meshPath == o.meshPath && bindingPath == o.bindingPath && landmarks == o.landmarks && inUse == o.inUse;
    }
};

struct ProjectState {
    QString checkpointPath;  // empty: the bundled default model
    QString templatePath;    // empty: the checkpoint's template (or the procedural head)
    QString audioPath;       // empty: the bundled sample line
    QVector<StyleEntry> styleMix;
    QVector<RegionAdjustment> regions;
    ExportSettings exportSettings;
    CharacterState character;
    bool operator==(const ProjectState& o) const {
        return checkpointPath == o.checkpointPath && templatePath == o.templatePath && audioPath == o.audioPath &&
               styleMix == o.styleMix && regions == o.regions && exportSettings == o.exportSettings &&
               character == o.character;
    }
    bool operator!=(const ProjectState& o) const { return !(*this == o); }
};

}  // namespace parley::widgets
