#include "library/StyleLibraryModel.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QMimeData>
#include <QPainter>
#include <QPainterPath>

namespace parley::widgets {

QMimeData* encodeStyleEntries(const QVector<StyleEntry>& entries) {
    QJsonArray list;
    for (const StyleEntry& e : entries) {
        QJsonObject o;
        o[QStringLiteral("id")] = e.id;
        o[QStringLiteral("name")] = e.name;
        o[QStringLiteral("path")] = e.path;
        o[QStringLiteral("fps")] = e.fps;
        o[QStringLiteral("stride")] = e.stride;
        o[QStringLiteral("weight")] = e.weight;
        list.append(o);
    }
    auto* mime = new QMimeData;
    mime->setData(QString::fromLatin1(kStyleClipsMimeType), QJsonDocument(list).toJson(QJsonDocument::Compact));
    QStringList names;
    for (const StyleEntry& e : entries) names << e.name;
    mime->setText(names.join(QLatin1Char('\n')));
    return mime;
}

QVector<StyleEntry> decodeStyleEntries(const QMimeData* data) {
    QVector<StyleEntry> out;
    if (!data || !data->hasFormat(QString::fromLatin1(kStyleClipsMimeType))) return out;
    const QJsonDocument doc = QJsonDocument::fromJson(data->data(QString::fromLatin1(kStyleClipsMimeType)));
    for (const QJsonValue& v : doc.array()) {
        const QJsonObject o = v.toObject();
        StyleEntry e;
        e.id = o.value(QStringLiteral("id")).toString();
        e.name = o.value(QStringLiteral("name")).toString();
        e.path = o.value(QStringLiteral("path")).toString();
        e.fps = o.value(QStringLiteral("fps")).toDouble(30.0);
        e.stride = std::max(1, o.value(QStringLiteral("stride")).toInt(1));
        e.weight = std::max(0.0, o.value(QStringLiteral("weight")).toDouble(1.0));
        if (!e.id.isEmpty() && !e.path.isEmpty()) out.append(e);
    }
    return out;
}

QPixmap sparklinePixmap(const QVector<float>& values, QSize size, const QColor& color) {
    QPixmap pm(size);
    pm.fill(QColor(24, 25, 29));
    QPainter p(&pm);
    p.setRenderHint(QPainter::Antialiasing);
    p.setPen(QColor(44, 46, 52));
    p.drawRect(QRectF(0.5, 0.5, size.width() - 1, size.height() - 1));
    if (values.size() >= 2) {
        QPainterPath line, area;
        const double w = size.width() - 6, h = size.height() - 8;
        for (int i = 0; i < values.size(); ++i) {
            const QPointF pt(3 + w * i / (values.size() - 1), 4 + h * (1.0 - values[i]));
            if (i == 0) {
                line.moveTo(pt);
                area.moveTo(pt.x(), 4 + h);
                area.lineTo(pt);
            } else {
                line.lineTo(pt);
                area.lineTo(pt);
            }
        }
        area.lineTo(3 + w, 4 + h);
        area.closeSubpath();
        QColor fill = color;
        fill.setAlpha(70);
        p.fillPath(area, fill);
        p.setPen(QPen(color, 1.4));
        p.drawPath(line);
    }
    return pm;
}

StyleLibraryModel::StyleLibraryModel(QObject* parent) : QAbstractListModel(parent) {}

void StyleLibraryModel::setClips(const QVector<LibraryClip>& clips) {
    beginResetModel();
    clips_ = clips;
    thumbnails_.clear();
    endResetModel();
}

void StyleLibraryModel::addClips(const QVector<LibraryClip>& clips) {
    QVector<LibraryClip> fresh;
    for (const LibraryClip& c : clips) {
        const int row = rowOf(c.id);
        if (row >= 0) {
            clips_[row] = c;
            thumbnails_.remove(c.id);
            emit dataChanged(index(row), index(row));
        } else {
            fresh.append(c);
        }
    }
    if (fresh.isEmpty()) return;
    beginInsertRows({}, clips_.size(), clips_.size() + fresh.size() - 1);
    clips_ += fresh;
    endInsertRows();
}

void StyleLibraryModel::clear() { setClips({}); }

void StyleLibraryModel::removeGroup(const QString& group) {
    for (int row = clips_.size() - 1; row >= 0; --row) {
        if (clips_[row].group != group) continue;
        beginRemoveRows({}, row, row);
        thumbnails_.remove(clips_[row].id);
        clips_.removeAt(row);
        endRemoveRows();
    }
}

int StyleLibraryModel::rowOf(const QString& id) const {
    for (int i = 0; i < clips_.size(); ++i)
        if (clips_[i].id == id) return i;
    return -1;
}

int StyleLibraryModel::rowCount(const QModelIndex& parent) const { return parent.isValid() ? 0 : clips_.size(); }

QVariant StyleLibraryModel::data(const QModelIndex& index, int role) const {
    if (!index.isValid() || index.row() >= clips_.size()) return {};
    const LibraryClip& c = clips_[index.row()];
    switch (role) {
        case Qt::DisplayRole: return c.name;
        case Qt::ToolTipRole:
            return tr("%1\n%2 frames at %3 fps (%4 s), %5 vertices\n%6")
                .arg(c.name)
                .arg(c.frames)
                .arg(c.fps / c.stride, 0, 'g', 4)
                .arg(c.duration, 0, 'f', 2)
                .arg(c.vertices)
                .arg(c.path);
        case Qt::DecorationRole: {
            auto it = thumbnails_.find(c.id);
            if (it == thumbnails_.end())
                it = thumbnails_.insert(c.id, sparklinePixmap(c.sparkline, {72, 36}, QColor(110, 190, 160)));
            return *it;
        }
        case IdRole: return c.id;
        case PathRole: return c.path;
        case DurationRole: return c.duration;
        case FramesRole: return c.frames;
        case SparklineRole: return QVariant::fromValue(c.sparkline);
        case GroupRole: return c.group;
        case AudioRole: return c.audioPath;
        default: return {};
    }
}

Qt::ItemFlags StyleLibraryModel::flags(const QModelIndex& index) const {
    return index.isValid() ? Qt::ItemIsEnabled | Qt::ItemIsSelectable | Qt::ItemIsDragEnabled : Qt::NoItemFlags;
}

QStringList StyleLibraryModel::mimeTypes() const { return {QString::fromLatin1(kStyleClipsMimeType)}; }

QMimeData* StyleLibraryModel::mimeData(const QModelIndexList& indexes) const {
    QVector<StyleEntry> entries;
    for (const QModelIndex& i : indexes)
        if (i.isValid() && i.row() < clips_.size()) entries.append(clips_[i.row()].toStyleEntry());
    return entries.isEmpty() ? nullptr : encodeStyleEntries(entries);
}

}  // namespace parley::widgets
