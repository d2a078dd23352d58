#pragma once
// One entry of the style library: a reference clip of the model's topology, from a dataset
// folder or an imported mesh sequence, with what the panel shows about it.
#include <QString>
#include <QVector>

#include "document/ProjectState.h"
#include "parley/base/Progress.h"
#include "parley/base/VertexSequence.h"

namespace parley::widgets {

struct LibraryClip {
    QString id;  // stable: "<vertex file>" or "<vertex file>#<subject>/<sentence>"
    QString name;
    QString group;      // subject, or "Imported"
    QString path;       // vertex sequence file
    QString audioPath;  // the clip's own audio, when it has one
    double fps = 30.0;  // of the file
    int stride = 1;
    int frames = 0;  // after the stride
    int vertices = 0;
    double duration = 0;
    QVector<float> sparkline;  // motion energy over time, normalised to [0, 1]

    StyleEntry toStyleEntry() const;
};

// Motion energy per frame (RMS distance from the clip's mean face), resampled to `points`.
QVector<float> motionSparkline(const parley::VertexSequence& sequence, int points = 48);

// Every clip of a dataset folder (any layout parley::Dataset reads), in its split order.
// Throws parley::Error naming the folder; honours cancel between clips.
QVector<LibraryClip> scanDataset(const QString& root, const parley::Progress& progress = {});
// The training split of a dataset folder (the clips a model saw), grouped under `group`. Ids
// are prefixed "training:" so they stay apart from the same clips opened as a dataset.
QVector<LibraryClip> scanTrainingSplit(const QString& root, const QString& group,
                                       const parley::Progress& progress = {});
// One mesh sequence file (npy, pc2, mdd, OBJ folder).
LibraryClip importSequence(const QString& path, double fps = 30.0);

}  // namespace parley::widgets
