#include "inspector/ElementGridModel.h"

#include <QColor>

namespace parley::widgets {

ElementGridModel::ElementGridModel(QObject* parent) : QAbstractListModel(parent) {}

void ElementGridModel::setStatistics(std::vector<ElementStat> stats) {
    beginResetModel();
    stats_ = std::move(stats);
    order_ = orderElements(stats_, orderKind_);
    thumbnails_.clear();
    endResetModel();
}

void ElementGridModel::setOrder(ElementOrder order) {
    beginResetModel();
    orderKind_ = order;
    order_ = orderElements(stats_, orderKind_);
    endResetModel();
}

void ElementGridModel::setThumbnail(int element, const QImage& image) {
    thumbnails_.insert(element, image);
    const int row = rowOf(element);
    if (row >= 0) emit dataChanged(index(row), index(row), {Qt::DecorationRole});
}

int ElementGridModel::rowOf(int element) const {
    for (std::size_t i = 0; i < order_.size(); ++i)
        if (order_[i] == element) return int(i);
    return -1;
}

int ElementGridModel::rowCount(const QModelIndex& parent) const { return parent.isValid() ? 0 : int(order_.size()); }

QVariant ElementGridModel::data(const QModelIndex& index, int role) const {
    if (!index.isValid() || std::size_t(index.row()) >= order_.size()) return {};
    const int e = order_[std::size_t(index.row())];
    const ElementStat& s = stats_[std::size_t(e)];
    switch (role) {
        case Qt::DisplayRole:  // short enough for the grid cell: "#105 7.8%", "#3 41%"
            return QStringLiteral("#%1 %2%").arg(e).arg(s.concentration * 100.0, 0, 'f',
                                                        s.concentration < 0.1f ? 1 : 0);
        case Qt::ToolTipRole:
            return tr("Element %1\n%2% of the vertices hold 90% of its magnitude\npeak %3")
                .arg(e)
                .arg(s.concentration * 100.0, 0, 'f', 1)
                .arg(s.peak, 0, 'g', 3);
        case Qt::DecorationRole: {
            auto it = thumbnails_.find(e);
            if (it != thumbnails_.end()) return *it;
            QImage placeholder(64, 64, QImage::Format_RGB32);
            placeholder.fill(QColor(30, 31, 35));
            return placeholder;
        }
        case ElementRole: return e;
        case ConcentrationRole: return s.concentration;
        default: return {};
    }
}

}  // namespace parley::widgets
