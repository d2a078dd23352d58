#include "character/FitReportView.h"

#include <QHeaderView>
#include <QLabel>
#include <QTableWidget>
#include <QVBoxLayout>

namespace parley::widgets {
namespace {
QTableWidgetItem* numberItem(const QString& text) {
    auto* item = new QTableWidgetItem(text);
    item->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
    return item;
}
}  // namespace

FitReportView::FitReportView(QWidget* parent) : QWidget(parent) {
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    summary_ = new QLabel;
    summary_->setWordWrap(true);
    table_ = new QTableWidget(0, 5);
    table_->setHorizontalHeaderLabels({tr("Region"), tr("RMS"), tr("Max"), tr("RMS % face"), tr("Vertices")});
    table_->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    table_->horizontalHeader()->setStretchLastSection(true);
    table_->verticalHeader()->hide();
    table_->verticalHeader()->setDefaultSectionSize(table_->fontMetrics().height() + 6);
    table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
    table_->setSelectionMode(QAbstractItemView::NoSelection);
    layout->addWidget(summary_);
    layout->addWidget(table_, 1);
    setReport(nullptr);
}

QString FitReportView::summary() const { return summary_->text(); }

void FitReportView::setReport(const parley::character::FitReport* report) {
    table_->setRowCount(0);
    if (!report) {
        summary_->setText(tr("No fit yet: place the landmarks, then Fit."));
        return;
    }
    const double size = report->headSize > 0 ? report->headSize : 1.0;
    summary_->setText(tr("Fitted in %1 s (%2 iterations). Landmarks within %3 RMS (%4% of the face size %5).")
                          .arg(report->seconds, 0, 'f', 1)
                          .arg(report->iterations)
                          .arg(report->landmarkRms, 0, 'g', 3)
                          .arg(100.0 * report->landmarkRms / size, 0, 'f', 2)
                          .arg(report->headSize, 0, 'g', 3));
    table_->setRowCount(int(report->regions.size()));
    for (int r = 0; r < int(report->regions.size()); ++r) {
        const auto& region = report->regions[std::size_t(r)];
        table_->setItem(r, 0, new QTableWidgetItem(QString::fromStdString(region.region)));
        table_->setItem(r, 1, numberItem(QString::number(region.rms, 'g', 3)));
        table_->setItem(r, 2, numberItem(QString::number(region.max, 'g', 3)));
        table_->setItem(r, 3, numberItem(QString::number(100.0 * region.rms / size, 'f', 2)));
        table_->setItem(r, 4, numberItem(QString::number(qulonglong(region.vertices))));
    }
}

}  // namespace parley::widgets
