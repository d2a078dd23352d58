#pragma once
// The outcome of a character fit: a one-line summary (landmark error, iterations, time) and the
// per-region residual table, distances in the character's own units and as a share of its face
// size, since a character may be in metres, centimetres or anything else.
#include <QWidget>

#include "parley/character/CharacterBinding.h"

class QLabel;
class QTableWidget;

namespace parley::widgets {

class FitReportView : public QWidget {
    Q_OBJECT
public:
    explicit FitReportView(QWidget* parent = nullptr);
    void setReport(const parley::character::FitReport* report);  // null clears
    QTableWidget* table() const { return table_; }
    QString summary() const;

private:
    QLabel* summary_;
    QTableWidget* table_;
};

}  // namespace parley::widgets
