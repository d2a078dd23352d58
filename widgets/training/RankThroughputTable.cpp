#include "training/RankThroughputTable.h"

#include <QHeaderView>

namespace parley::widgets {

RankThroughputTable::RankThroughputTable(QWidget* parent) : QTableWidget(0, ColumnCount, parent) {
    setHorizontalHeaderLabels({tr("Rank"), tr("PID"), tr("steps/s"), tr("samples/s"), tr("waiting")});
    horizontalHeaderItem(Waiting)->setToolTip(
        tr("Share of the rank's step time spent in collectives, waiting for the other ranks"));
    horizontalHeaderItem(Process)->setToolTip(tr("The rank's process id"));
    verticalHeader()->hide();
    // Every column shares the table's width: the whole row stays visible, with no scroll bar.
    horizontalHeader()->setSectionResizeMode(QHeaderView::Stretch);
    horizontalHeader()->setMinimumSectionSize(40);
    setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
    setEditTriggers(QAbstractItemView::NoEditTriggers);
    setSelectionMode(QAbstractItemView::NoSelection);
    setFocusPolicy(Qt::NoFocus);
    setToolTip(
        tr("Each training process and its pace, updated every %1 steps").arg(parley::model::kRankThroughputInterval));
}

void RankThroughputTable::clearRanks() { setRowCount(0); }

void RankThroughputTable::ensureRow(int rank) {
    if (rank < rowCount()) return;
    const int from = rowCount();
    setRowCount(rank + 1);
    for (int r = from; r <= rank; ++r) {
        setText(r, Rank, QString::number(r));
        for (int c = Process; c < ColumnCount; ++c) setText(r, Column(c), QStringLiteral("—"));
    }
}

void RankThroughputTable::setText(int rank, Column column, const QString& text) {
    auto* cell = item(rank, column);
    if (!cell) {
        cell = new QTableWidgetItem;
        cell->setTextAlignment(column == Process || column == Rank ? Qt::AlignLeft | Qt::AlignVCenter
                                                                   : Qt::AlignRight | Qt::AlignVCenter);
        setItem(rank, column, cell);
    }
    cell->setText(text);
}

void RankThroughputTable::setRankStarted(int rank, qint64 pid) {
    if (rank < 0) return;
    ensureRow(rank);
    setText(rank, Process, QString::number(pid));
}

void RankThroughputTable::setThroughput(const parley::model::RankThroughput& t) {
    for (int r = 0; r < int(t.ranks.size()); ++r) {
        ensureRow(r);
        const auto& rank = t.ranks[std::size_t(r)];
        setText(r, StepsPerSecond, QString::number(rank.stepsPerSecond, 'f', 2));
        setText(r, SamplesPerSecond, QString::number(rank.samplesPerSecond, 'f', 1));
        setText(r, Waiting, QStringLiteral("%1%").arg(rank.waitingFraction * 100, 0, 'f', 0));
    }
}

QString RankThroughputTable::text(int rank, Column column) const {
    const auto* cell = rank >= 0 && rank < rowCount() ? item(rank, column) : nullptr;
    return cell ? cell->text() : QString();
}

}  // namespace parley::widgets
