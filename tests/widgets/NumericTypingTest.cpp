// Typing a number into a field at normal speed must give that number: "1.5" is x1.50, not the
// first keystroke's x1.00 with the rest swallowed. Every numeric field of the panels and dialogs
// commits when the value is complete (Enter, focus out, a step), never per keystroke.
#include <QAbstractSpinBox>
#include <QDoubleSpinBox>
#include <QSpinBox>
#include <QTableWidget>
#include <QTest>
#include <gtest/gtest.h>

#include "QtTestEnvironment.h"
#include "export/ExportDialog.h"
#include "inspector/InspectorPanel.h"
#include "training/CorpusGeneratorDialog.h"
#include "training/TrainingMonitor.h"

using namespace parley::widgets;

namespace {
void typeInto(QAbstractSpinBox* box, const QString& text) {
    box->setFocus();
    box->selectAll();
    QTest::keyClicks(box, text, Qt::NoModifier, 20);  // 20 ms a key: a person typing
    QTest::keyClick(box, Qt::Key_Return);
}

QDoubleSpinBox* regionGainBox(InspectorPanel& panel) {
    for (auto* table : panel.findChildren<QTableWidget*>())
        if (table->rowCount() > 0)
            if (auto* spin = qobject_cast<QDoubleSpinBox*>(table->cellWidget(0, 2))) return spin;
    return nullptr;
}
}  // namespace

TEST(NumericTyping, RegionGainTakesTheWholeTypedNumber) {
    ProjectDocument doc;
    InspectorPanel panel(&doc);
    RegionAdjustment r;
    r.name = QStringLiteral("brows");
    r.elements = {1, 2};
    r.gain = 2.0;  // not 1: the first keystroke of "1.5" must change the value to show the bug
    doc.addRegion(r);
    QDoubleSpinBox* spin = regionGainBox(panel);
    ASSERT_NE(spin, nullptr);
    typeInto(spin, QStringLiteral("1.5"));
    EXPECT_DOUBLE_EQ(doc.state().regions[0].gain, 1.5);
    typeInto(regionGainBox(panel), QStringLiteral("0.5"));
    EXPECT_DOUBLE_EQ(doc.state().regions[0].gain, 0.5);
}

TEST(NumericTyping, EveryNumericFieldCommitsOnlyWhenComplete) {
    ProjectDocument doc;
    RegionAdjustment r;
    r.elements = {0};
    doc.addRegion(r);
    InspectorPanel inspector(&doc);
    auto seq = std::make_shared<parley::VertexSequence>(20, 1, 30.0);
    ExportDialog exportDialog(&doc, seq, nullptr);
    TrainingMonitor monitor;
    CorpusGeneratorDialog* corpus = monitor.openCorpusGenerator();
    ASSERT_NE(corpus, nullptr);
    int checked = 0;
    for (QWidget* w : std::initializer_list<QWidget*>{&inspector, &exportDialog, &monitor, corpus})
        for (QAbstractSpinBox* box : w->findChildren<QAbstractSpinBox*>()) {
            EXPECT_FALSE(box->keyboardTracking())
                << qPrintable(w->metaObject()->className()) << " " << qPrintable(box->objectName());
            ++checked;
        }
    EXPECT_GE(checked, 9);
    corpus->close();
}

TEST(NumericTyping, ExportFrameRateAcceptsTypedDigits) {
    ProjectDocument doc;
    auto seq = std::make_shared<parley::VertexSequence>(20, 1, 30.0);
    ExportDialog dialog(&doc, seq, nullptr);
    QDoubleSpinBox* fps = dialog.findChild<QDoubleSpinBox*>();
    ASSERT_NE(fps, nullptr);
    typeInto(fps, QStringLiteral("60"));
    EXPECT_DOUBLE_EQ(dialog.settings().fps, 60.0);
}
