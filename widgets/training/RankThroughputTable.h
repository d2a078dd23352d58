#pragma once
// The training monitor's per-rank table: each process of the run (one row per rank, its pid) and
// its pace over the last steps: steps/s, samples/s and the share of its step time spent waiting
// in collectives for the other ranks (a slow rank shows as the others waiting on it).
#include <QTableWidget>

#include "parley/model/Trainer.h"

namespace parley::widgets {

class RankThroughputTable : public QTableWidget {
    Q_OBJECT
public:
    enum Column { Rank, Process, StepsPerSecond, SamplesPerSecond, Waiting, ColumnCount };

    explicit RankThroughputTable(QWidget* parent = nullptr);

    void clearRanks();
    void setRankStarted(int rank, qint64 pid);
    void setThroughput(const parley::model::RankThroughput& throughput);
    // The text shown for a rank (tests, screenshots); empty when the rank has no row.
    QString text(int rank, Column column) const;

private:
    void ensureRow(int rank);
    void setText(int rank, Column column, const QString& text);
};

}  // namespace parley::widgets
