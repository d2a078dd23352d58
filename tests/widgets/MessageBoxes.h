#pragma once
// The visible message box a refused input opened, and closing it, for the tests that check
// that a bad file is refused with a dialog naming it.
#include <QApplication>
#include <QMessageBox>
#include <QWidget>

namespace parley::widgets::testing {

inline QMessageBox* shownMessageBox() {
    for (QWidget* w : QApplication::topLevelWidgets())
        if (auto* box = qobject_cast<QMessageBox*>(w); box && box->isVisible()) return box;
    return nullptr;
}

inline void closeMessageBoxes() {
    while (QMessageBox* box = shownMessageBox()) box->close();
    QCoreApplication::processEvents();
}

}  // namespace parley::widgets::testing
