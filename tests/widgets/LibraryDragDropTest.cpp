// Drag and drop from the style library to the mixer, through the models' MIME data (no real
// drag needed): the dropped clips land in the document as one undoable edit.
#include <QListView>
#include <QMimeData>
#include <QSignalSpy>
#include <gtest/gtest.h>
#include <memory>

#include "document/ProjectDocument.h"
#include "library/StyleLibraryModel.h"
#include "mixer/StyleMixModel.h"

using namespace parley::widgets;

namespace {
LibraryClip makeClip(const QString& name, int frames) {
    LibraryClip c;
    c.id = QStringLiteral("/data/") + name + QStringLiteral(".npy#S/") + name;
    c.name = name;
    c.group = QStringLiteral("S");
    c.path = QStringLiteral("/data/") + name + QStringLiteral(".npy");
    c.fps = 60;
    c.stride = 2;
    c.frames = frames;
    c.duration = frames / 30.0;
    c.sparkline = {0.f, 0.5f, 1.f};
    return c;
}
}  // namespace

TEST(StyleLibraryModel, ListsClipsWithRoles) {
    StyleLibraryModel model;
    model.setClips({makeClip(QStringLiteral("one"), 30), makeClip(QStringLiteral("two"), 90)});
    ASSERT_EQ(model.rowCount(), 2);
    const QModelIndex i = model.index(1);
    EXPECT_EQ(i.data(Qt::DisplayRole).toString(), QStringLiteral("two"));
    EXPECT_DOUBLE_EQ(i.data(StyleLibraryModel::DurationRole).toDouble(), 3.0);
    EXPECT_EQ(i.data(StyleLibraryModel::FramesRole).toInt(), 90);
    EXPECT_FALSE(i.data(Qt::DecorationRole).value<QPixmap>().isNull());
    EXPECT_TRUE(model.flags(i) & Qt::ItemIsDragEnabled);
    // Re-adding a clip with the same id replaces it rather than duplicating.
    model.addClips({makeClip(QStringLiteral("two"), 120), makeClip(QStringLiteral("three"), 10)});
    EXPECT_EQ(model.rowCount(), 3);
    EXPECT_EQ(model.index(1).data(StyleLibraryModel::FramesRole).toInt(), 120);
}

TEST(StyleLibraryModel, MimeDataCarriesStyleEntries) {
    StyleLibraryModel model;
    model.setClips({makeClip(QStringLiteral("one"), 30), makeClip(QStringLiteral("two"), 90)});
    std::unique_ptr<QMimeData> mime(model.mimeData({model.index(0), model.index(1)}));
    ASSERT_TRUE(mime);
    EXPECT_TRUE(mime->hasFormat(QString::fromLatin1(kStyleClipsMimeType)));
    const QVector<StyleEntry> entries = decodeStyleEntries(mime.get());
    ASSERT_EQ(entries.size(), 2);
    EXPECT_EQ(entries[0].id, model.clip(0).id);
    EXPECT_EQ(entries[1].path, QStringLiteral("/data/two.npy"));
    EXPECT_EQ(entries[1].stride, 2);
    EXPECT_DOUBLE_EQ(entries[1].fps, 60.0);
    EXPECT_DOUBLE_EQ(entries[1].weight, 1.0);
}

TEST(StyleMixModel, DropAddsClipsToTheDocument) {
    ProjectDocument doc;
    StyleMixModel mix(&doc);
    StyleLibraryModel library;
    library.setClips({makeClip(QStringLiteral("one"), 30), makeClip(QStringLiteral("two"), 90),
                      makeClip(QStringLiteral("three"), 9)});

    std::unique_ptr<QMimeData> first(library.mimeData({library.index(0), library.index(2)}));
    EXPECT_TRUE(mix.canDropMimeData(first.get(), Qt::CopyAction, -1, 0, {}));
    EXPECT_TRUE(mix.dropMimeData(first.get(), Qt::CopyAction, -1, 0, {}));
    ASSERT_EQ(mix.rowCount(), 2);
    EXPECT_EQ(mix.index(1).data(Qt::DisplayRole).toString(), QStringLiteral("three"));

    // Dropped onto row 1: inserted before it.
    std::unique_ptr<QMimeData> second(library.mimeData({library.index(1)}));
    EXPECT_TRUE(mix.dropMimeData(second.get(), Qt::CopyAction, 1, 0, {}));
    EXPECT_EQ(doc.state().styleMix[1].name, QStringLiteral("two"));
    EXPECT_EQ(doc.undoStack()->count(), 2);

    // The same clip again adds nothing; the drop reports it.
    EXPECT_FALSE(mix.dropMimeData(second.get(), Qt::CopyAction, -1, 0, {}));
    doc.undoStack()->undo();
    EXPECT_EQ(mix.rowCount(), 2);
}

TEST(StyleMixModel, RejectsForeignData) {
    ProjectDocument doc;
    StyleMixModel mix(&doc);
    QMimeData text;
    text.setText(QStringLiteral("/data/one.npy"));
    EXPECT_FALSE(mix.canDropMimeData(&text, Qt::CopyAction, -1, 0, {}));
    EXPECT_FALSE(mix.dropMimeData(&text, Qt::CopyAction, -1, 0, {}));
    QMimeData garbage;
    garbage.setData(QString::fromLatin1(kStyleClipsMimeType), "{broken");
    EXPECT_FALSE(mix.dropMimeData(&garbage, Qt::CopyAction, -1, 0, {}));
    EXPECT_EQ(doc.undoStack()->count(), 0);
}

TEST(StyleMixModel, WeightsAndShares) {
    ProjectDocument doc;
    StyleMixModel mix(&doc);
    StyleLibraryModel library;
    library.setClips({makeClip(QStringLiteral("one"), 30), makeClip(QStringLiteral("two"), 90)});
    std::unique_ptr<QMimeData> mime(library.mimeData({library.index(0), library.index(1)}));
    mix.dropMimeData(mime.get(), Qt::CopyAction, -1, 0, {});
    EXPECT_TRUE(mix.setData(mix.index(0), 3.0, StyleMixModel::WeightRole));
    EXPECT_DOUBLE_EQ(doc.state().styleMix[0].weight, 3.0);
    EXPECT_DOUBLE_EQ(mix.index(0).data(StyleMixModel::NormalizedWeightRole).toDouble(), 0.75);
    EXPECT_FALSE(mix.setData(mix.index(0), -1.0, StyleMixModel::WeightRole));
}

namespace {
StyleEntry mixEntry(const QString& name) { return makeClip(name, 30).toStyleEntry(); }
// (first, last) of each rowsInserted / rowsRemoved the spy saw.
QVector<QPair<int, int>> rowsOf(const QSignalSpy& spy) {
    QVector<QPair<int, int>> rows;
    for (const auto& args : spy) rows.append({args.at(1).toInt(), args.at(2).toInt()});
    return rows;
}
}  // namespace

// Adding, removing and undoing are row inserts and removes of exactly the rows concerned, never a
// reset, so a view's selection stays on the clip it was on.
TEST(StyleMixModel, EditsAreRowInsertsAndRemovesThatKeepTheSelection) {
    ProjectDocument doc;
    StyleMixModel mix(&doc);
    QListView view;
    view.setModel(&mix);
    QSignalSpy inserted(&mix, &QAbstractItemModel::rowsInserted);
    QSignalSpy removed(&mix, &QAbstractItemModel::rowsRemoved);
    QSignalSpy resets(&mix, &QAbstractItemModel::modelReset);
    doc.addStyleClips({mixEntry(QStringLiteral("a")), mixEntry(QStringLiteral("b"))});
    EXPECT_EQ(rowsOf(inserted), (QVector<QPair<int, int>>{{0, 1}}));
    view.setCurrentIndex(mix.index(1));  // "b"
    view.selectionModel()->select(mix.index(1), QItemSelectionModel::ClearAndSelect);

    doc.addStyleClips({mixEntry(QStringLiteral("x")), mixEntry(QStringLiteral("y"))}, 1);  // before "b"
    EXPECT_EQ(rowsOf(inserted).last(), (QPair<int, int>{1, 2}));
    ASSERT_EQ(view.selectionModel()->selectedIndexes().size(), 1);
    EXPECT_EQ(view.selectionModel()->selectedIndexes().first().data().toString(), QStringLiteral("b"));
    EXPECT_EQ(view.currentIndex().row(), 3);

    doc.removeStyleClip(0);  // "a"
    EXPECT_EQ(rowsOf(removed), (QVector<QPair<int, int>>{{0, 0}}));
    EXPECT_EQ(view.selectionModel()->selectedIndexes().first().data().toString(), QStringLiteral("b"));

    doc.undoStack()->undo();  // "a" is back at row 0
    EXPECT_EQ(rowsOf(inserted).last(), (QPair<int, int>{0, 0}));
    doc.undoStack()->undo();  // "x" and "y" go
    EXPECT_EQ(rowsOf(removed).last(), (QPair<int, int>{1, 2}));
    EXPECT_EQ(view.selectionModel()->selectedIndexes().first().data().toString(), QStringLiteral("b"));
    EXPECT_EQ(view.currentIndex().row(), 1);
    EXPECT_EQ(resets.count(), 0);
    ASSERT_EQ(mix.rowCount(), 2);
    EXPECT_EQ(mix.index(0).data().toString(), QStringLiteral("a"));

    ProjectState fresh;  // a new document is a reset
    doc.reset(fresh);
    EXPECT_EQ(resets.count(), 1);
    EXPECT_EQ(mix.rowCount(), 0);
}
