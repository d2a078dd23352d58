#pragma once
// The elements of one checkpoint's W as a grid model: a heat-map thumbnail and the sparsity
// figure per element, in the chosen order.
#include <QAbstractListModel>
#include <QHash>
#include <QImage>

#include "inspector/ElementStats.h"

namespace parley::widgets {

class ElementGridModel : public QAbstractListModel {
    Q_OBJECT
public:
    enum Role { ElementRole = Qt::UserRole + 1, ConcentrationRole };
    explicit ElementGridModel(QObject* parent = nullptr);

    void setStatistics(std::vector<ElementStat> stats);
    void setOrder(ElementOrder order);
    void setThumbnail(int element, const QImage& image);
    int elementAt(int row) const { return order_.at(std::size_t(row)); }
    int rowOf(int element) const;
    const std::vector<ElementStat>& statistics() const { return stats_; }

    int rowCount(const QModelIndex& parent = {}) const override;
    QVariant data(const QModelIndex& index, int role) const override;

private:
    std::vector<ElementStat> stats_;
    std::vector<int> order_;
    ElementOrder orderKind_ = ElementOrder::Locality;
    QHash<int, QImage> thumbnails_;
};

}  // namespace parley::widgets
