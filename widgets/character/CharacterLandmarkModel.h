#pragma once
// The landmark list of the Character panel: one row per landmark of core's documented catalogue,
// in the order a user is asked to place them, with its status on the document's character
// (placed by the user, guessed by Parley, or missing). The five guess seeds are starred and bold.
// The rows never change; a document edit only changes data (dataChanged, no reset).
#include <QAbstractTableModel>

#include "document/ProjectDocument.h"

namespace parley::widgets {

enum class LandmarkStatus { Missing, Placed, Guessed };

class CharacterLandmarkModel : public QAbstractTableModel {
    Q_OBJECT
public:
    enum Column { NameColumn, StatusColumn, ColumnCount };

    explicit CharacterLandmarkModel(ProjectDocument* document, QObject* parent = nullptr);

    int rowCount(const QModelIndex& parent = {}) const override;
    int columnCount(const QModelIndex& parent = {}) const override;
    QVariant data(const QModelIndex& index, int role = Qt::DisplayRole) const override;
    QVariant headerData(int section, Qt::Orientation orientation, int role = Qt::DisplayRole) const override;

    QString nameAt(int row) const;
    QString descriptionAt(int row) const;
    bool isSeed(int row) const;
    int rowOf(const QString& name) const;  // -1 when not in the catalogue
    LandmarkStatus statusAt(int row) const;
    // The first row after `row` (wrapping) whose landmark is missing; -1 when none is.
    int nextMissing(int row) const;

private:
    ProjectDocument* doc_;
};

}  // namespace parley::widgets
