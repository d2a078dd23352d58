#pragma once
// The style library as an item model. Dragging clips out produces kMimeType data (a JSON list
// of style entries); the mixer's model accepts exactly that, so drag and drop is testable by
// calling mimeData()/dropMimeData() without a real drag.
#include <QAbstractListModel>
#include <QPixmap>

#include "library/LibraryClip.h"

namespace parley::widgets {

inline constexpr const char* kStyleClipsMimeType = "application/x-parley-style-clips";

QMimeData* encodeStyleEntries(const QVector<StyleEntry>& entries);
QVector<StyleEntry> decodeStyleEntries(const QMimeData* data);  // empty when not ours / malformed

class StyleLibraryModel : public QAbstractListModel {
    Q_OBJECT
public:
    enum Role { IdRole = Qt::UserRole + 1, PathRole, DurationRole, FramesRole, SparklineRole, GroupRole, AudioRole };

    explicit StyleLibraryModel(QObject* parent = nullptr);
    void setClips(const QVector<LibraryClip>& clips);
    void addClips(const QVector<LibraryClip>& clips);  // replaces clips with the same id
    void clear();
    void removeGroup(const QString& group);
    const LibraryClip& clip(int row) const { return clips_.at(row); }
    int rowOf(const QString& id) const;

    int rowCount(const QModelIndex& parent = {}) const override;
    QVariant data(const QModelIndex& index, int role) const override;
    Qt::ItemFlags flags(const QModelIndex& index) const override;
    QStringList mimeTypes() const override;
    QMimeData* mimeData(const QModelIndexList& indexes) const override;
    Qt::DropActions supportedDragActions() const override { return Qt::CopyAction; }

private:
    QVector<LibraryClip> clips_;
    mutable QHash<QString, QPixmap> thumbnails_;
};

QPixmap sparklinePixmap(const QVector<float>& values, QSize size, const QColor& color);

}  // namespace parley::widgets
