#include "mixer/StyleMixModel.h"

#include <QMimeData>

#include "library/StyleLibraryModel.h"

namespace parley::widgets {

StyleMixModel::StyleMixModel(ProjectDocument* document, QObject* parent) : QAbstractListModel(parent), doc_(document) {
    connect(doc_, &ProjectDocument::changed, this, &StyleMixModel::onChanged);
}

void StyleMixModel::onChanged(const DocumentChange& change) {
    if (change.kind == DocumentChange::StyleMix || change.kind == DocumentChange::Everything) {
        beginResetModel();
        endResetModel();
    } else if (change.kind == DocumentChange::StyleWeight && rowCount() > 0) {
        // One weight changes every normalised share.
        emit dataChanged(index(0), index(rowCount() - 1), {WeightRole, NormalizedWeightRole, Qt::DisplayRole});
    }
}

int StyleMixModel::rowCount(const QModelIndex& parent) const { return parent.isValid() ? 0 : doc_->state().styleMix.size(); }

QVariant StyleMixModel::data(const QModelIndex& index, int role) const {
    const auto& mix = doc_->state().styleMix;
    if (!index.isValid() || index.row() >= mix.size()) return {};
    const StyleEntry& e = mix[index.row()];
    switch (role) {
    case Qt::DisplayRole: return e.name;
    case Qt::ToolTipRole: return e.path;
    case WeightRole: return e.weight;
    case IdRole: return e.id;
    case NormalizedWeightRole: {
        double total = 0;
        for (const StyleEntry& o : mix) total += o.weight;
        return total > 0 ? e.weight / total : 0.0;
    }
    default: return {};
    }
}

bool StyleMixModel::setData(const QModelIndex& index, const QVariant& value, int role) {
    if (!index.isValid() || role != WeightRole) return false;
    bool ok = false;
    const double w = value.toDouble(&ok);
    if (!ok || w < 0) return false;
    doc_->setStyleWeight(index.row(), w);
    return true;
}

Qt::ItemFlags StyleMixModel::flags(const QModelIndex& index) const {
    if (!index.isValid()) return Qt::ItemIsDropEnabled;
    return Qt::ItemIsEnabled | Qt::ItemIsSelectable | Qt::ItemIsEditable;
}

QStringList StyleMixModel::mimeTypes() const { return {QString::fromLatin1(kStyleClipsMimeType)}; }

bool StyleMixModel::canDropMimeData(const QMimeData* data, Qt::DropAction action, int, int, const QModelIndex&) const {
    return (action == Qt::CopyAction || action == Qt::MoveAction) && !decodeStyleEntries(data).isEmpty();
}

bool StyleMixModel::dropMimeData(const QMimeData* data, Qt::DropAction action, int row, int column,
                                 const QModelIndex& parent) {
    if (!canDropMimeData(data, action, row, column, parent)) return false;
    // Dropped on an item: insert before it; on empty space: append.
    const int at = row >= 0 ? row : parent.isValid() ? parent.row() : -1;
    const int before = rowCount();
    doc_->addStyleClips(decodeStyleEntries(data), at);
    return rowCount() > before;
}

}  // namespace parley::widgets
