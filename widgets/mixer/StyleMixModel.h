#pragma once
// The document's style mix as an item model: the mixer's list and the drop target for clips
// dragged from the library (kStyleClipsMimeType). A drop becomes one undoable edit. Clips added
// or removed (and undone) arrive as row inserts and removes, not resets, so a view keeps its
// selection and scroll position; only a whole new document resets the model.
#include <QAbstractListModel>

#include "document/ProjectDocument.h"

namespace parley::widgets {

class StyleMixModel : public QAbstractListModel {
    Q_OBJECT
public:
    enum Role { WeightRole = Qt::UserRole + 1, IdRole, NormalizedWeightRole };

    explicit StyleMixModel(ProjectDocument* document, QObject* parent = nullptr);

    int rowCount(const QModelIndex& parent = {}) const override;
    QVariant data(const QModelIndex& index, int role) const override;
    bool setData(const QModelIndex& index, const QVariant& value, int role) override;
    Qt::ItemFlags flags(const QModelIndex& index) const override;
    QStringList mimeTypes() const override;
    Qt::DropActions supportedDropActions() const override { return Qt::CopyAction | Qt::MoveAction; }
    bool canDropMimeData(const QMimeData* data, Qt::DropAction action, int row, int column,
                         const QModelIndex& parent) const override;
    bool dropMimeData(const QMimeData* data, Qt::DropAction action, int row, int column,
                      const QModelIndex& parent) override;

private:
    void onChanged(const DocumentChange& change);
    void followMix();  // from mix_ to the document's, as removed and inserted rows
    ProjectDocument* doc_;
    // What the rows show. The document changes before it says so; the rows change only between
    // the begin/end calls that tell views.
    QVector<StyleEntry> mix_;
};

}  // namespace parley::widgets
