#include "character/CharacterLandmarkModel.h"

#include <QColor>
#include <QFont>

#include "parley/character/Landmarks.h"

namespace parley::widgets {
namespace {
const std::vector<parley::character::LandmarkDefinition>& catalogue() { return parley::character::landmarkCatalogue(); }
}  // namespace

CharacterLandmarkModel::CharacterLandmarkModel(ProjectDocument* document, QObject* parent)
    : QAbstractTableModel(parent), doc_(document) {
    connect(doc_, &ProjectDocument::changed, this, [this](const DocumentChange& c) {
        if (c.kind == DocumentChange::CharacterLandmarks || c.kind == DocumentChange::Character ||
            c.kind == DocumentChange::Everything)
            if (rowCount() > 0) emit dataChanged(index(0, 0), index(rowCount() - 1, ColumnCount - 1));
    });
}

int CharacterLandmarkModel::rowCount(const QModelIndex& parent) const {
    return parent.isValid() ? 0 : int(catalogue().size());
}

int CharacterLandmarkModel::columnCount(const QModelIndex& parent) const { return parent.isValid() ? 0 : ColumnCount; }

QString CharacterLandmarkModel::nameAt(int row) const {
    return row >= 0 && row < rowCount() ? QString::fromUtf8(catalogue()[std::size_t(row)].name) : QString();
}

QString CharacterLandmarkModel::descriptionAt(int row) const {
    return row >= 0 && row < rowCount() ? QString::fromUtf8(catalogue()[std::size_t(row)].description) : QString();
}

bool CharacterLandmarkModel::isSeed(int row) const {
    return row >= 0 && row < rowCount() && catalogue()[std::size_t(row)].guessSeed;
}

int CharacterLandmarkModel::rowOf(const QString& name) const {
    for (int r = 0; r < rowCount(); ++r)
        if (nameAt(r) == name) return r;
    return -1;
}

LandmarkStatus CharacterLandmarkModel::statusAt(int row) const {
    const QString name = nameAt(row);
    for (const CharacterLandmark& l : doc_->state().character.landmarks)
        if (l.name == name) return l.guessed ? LandmarkStatus::Guessed : LandmarkStatus::Placed;
    return LandmarkStatus::Missing;
}

int CharacterLandmarkModel::nextMissing(int row) const {
    const int n = rowCount();
    for (int k = 1; k <= n; ++k) {
        const int r = ((row < 0 ? -1 : row) + k) % n;
        if (statusAt(r) == LandmarkStatus::Missing) return r;
    }
    return -1;
}

QVariant CharacterLandmarkModel::data(const QModelIndex& index, int role) const {
    if (!index.isValid()) return {};
    const int row = index.row();
    const LandmarkStatus status = statusAt(row);
    if (role == Qt::DisplayRole) {
        if (index.column() == NameColumn)
            return (isSeed(row) ? QStringLiteral("★ ") : QStringLiteral("   ")) + nameAt(row);
        switch (status) {
            case LandmarkStatus::Placed: return tr("placed");
            case LandmarkStatus::Guessed: return tr("guessed");
            case LandmarkStatus::Missing: break;
        }
        return tr("missing");
    }
    if (role == Qt::ToolTipRole) {
        const QString seed =
            isSeed(row) ? tr("<br><i>One of the five to place first: then Parley can guess the rest.</i>") : QString();
        return QStringLiteral("<b>%1</b><br>%2%3").arg(nameAt(row), descriptionAt(row), seed);
    }
    if (role == Qt::FontRole && index.column() == NameColumn && isSeed(row)) {
        QFont f;
        f.setBold(true);
        return f;
    }
    if (role == Qt::ForegroundRole && index.column() == StatusColumn) {
        switch (status) {
            case LandmarkStatus::Placed: return QColor(110, 210, 140);
            case LandmarkStatus::Guessed: return QColor(245, 175, 70);
            case LandmarkStatus::Missing: break;
        }
        return QColor(150, 154, 162);
    }
    return {};
}

QVariant CharacterLandmarkModel::headerData(int section, Qt::Orientation orientation, int role) const {
    if (orientation != Qt::Horizontal || role != Qt::DisplayRole) return {};
    return section == NameColumn ? tr("Landmark") : tr("Status");
}

}  // namespace parley::widgets
