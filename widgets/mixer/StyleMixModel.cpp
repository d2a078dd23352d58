#include "mixer/StyleMixModel.h"

#include <QMimeData>

#include "library/StyleLibraryModel.h"

namespace parley::widgets {

StyleMixModel::StyleMixModel(ProjectDocument* document, QObject* parent)
    : QAbstractListModel(parent), doc_(document), mix_(document->state().styleMix) {
    connect(doc_, &ProjectDocument::changed, this, &StyleMixModel::onChanged);
}

void StyleMixModel::onChanged(const DocumentChange& change) {
    if (change.kind == DocumentChange::Everything) {
        beginResetModel();
        mix_ = doc_->state().styleMix;
        endResetModel();
    } else if (change.kind == DocumentChange::StyleMix) {
        followMix();
    } else if (change.kind == DocumentChange::StyleWeight && !mix_.isEmpty()) {
        mix_ = doc_->state().styleMix;
        // One weight changes every normalised share.
        emit dataChanged(index(0), index(rowCount() - 1), {WeightRole, NormalizedWeightRole, Qt::DisplayRole});
    }
}

// The document's edits add a run of clips or remove one (and undo that): what lies between the
// unchanged rows at the start and at the end was removed, and what is there now was inserted.
// Clips are told apart by id, which is unique in a mix.
void StyleMixModel::followMix() {
    const QVector<StyleEntry>& now = doc_->state().styleMix;
    const int before = mix_.size(), after = now.size();
    int head = 0;
    while (head < before && head < after && mix_[head].id == now[head].id) ++head;
    int tail = 0;
    while (tail < before - head && tail < after - head && mix_[before - 1 - tail].id == now[after - 1 - tail].id)
        ++tail;
    if (before - tail > head) {
        beginRemoveRows({}, head, before - tail - 1);
        mix_.remove(head, before - tail - head);
        endRemoveRows();
    }
    if (after - tail > head) {
        beginInsertRows({}, head, after - tail - 1);
        for (int i = head; i < after - tail; ++i) mix_.insert(i, now[i]);
        endInsertRows();
    }
    mix_ = now;
    // Every clip's normalised share follows the total weight.
    if (!mix_.isEmpty()) emit dataChanged(index(0), index(rowCount() - 1), {NormalizedWeightRole});
}

int StyleMixModel::rowCount(const QModelIndex& parent) const { return parent.isValid() ? 0 : mix_.size(); }

QVariant StyleMixModel::data(const QModelIndex& index, int role) const {
    const auto& mix = mix_;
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
