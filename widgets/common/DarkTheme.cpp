#include "common/DarkTheme.h"

#include <QApplication>
#include <QPalette>
#include <QStyleFactory>

namespace parley::widgets {

void applyDarkTheme(QApplication& app) {
    app.setStyle(QStyleFactory::create(QStringLiteral("Fusion")));
    QPalette p;
    const QColor window(45, 47, 52), base(32, 33, 37), text(220, 222, 228), disabled(120, 123, 130),
        accent(66, 133, 214);
    p.setColor(QPalette::Window, window);
    p.setColor(QPalette::WindowText, text);
    p.setColor(QPalette::Base, base);
    p.setColor(QPalette::AlternateBase, QColor(38, 40, 44));
    p.setColor(QPalette::ToolTipBase, QColor(25, 26, 29));
    p.setColor(QPalette::ToolTipText, text);
    p.setColor(QPalette::PlaceholderText, disabled);
    p.setColor(QPalette::Text, text);
    p.setColor(QPalette::Button, QColor(55, 58, 64));
    p.setColor(QPalette::ButtonText, text);
    p.setColor(QPalette::BrightText, QColor(255, 120, 90));
    p.setColor(QPalette::Highlight, accent);
    p.setColor(QPalette::HighlightedText, Qt::white);
    p.setColor(QPalette::Link, QColor(110, 170, 240));
    p.setColor(QPalette::Light, QColor(70, 73, 80));
    p.setColor(QPalette::Midlight, QColor(60, 63, 70));
    p.setColor(QPalette::Mid, QColor(40, 42, 46));
    p.setColor(QPalette::Dark, QColor(25, 26, 29));
    p.setColor(QPalette::Shadow, QColor(10, 10, 12));
    for (auto role : {QPalette::WindowText, QPalette::Text, QPalette::ButtonText})
        p.setColor(QPalette::Disabled, role, disabled);
    p.setColor(QPalette::Disabled, QPalette::Highlight, QColor(70, 73, 80));
    app.setPalette(p);
    app.setStyleSheet(QStringLiteral(
        "QDockWidget::title { background: #34363c; padding: 5px 8px; border-bottom: 1px solid #222327; }"
        "QDockWidget { titlebar-close-icon: none; }"
        "QToolBar { background: #303237; border-bottom: 1px solid #222327; spacing: 3px; padding: 2px; }"
        "QToolButton { padding: 3px 6px; border-radius: 3px; }"
        "QToolButton:checked { background: #3c5a80; }"
        "QToolButton:hover { background: #454850; }"
        "QStatusBar { background: #2a2c31; color: #a8acb5; }"
        "QTabBar::tab { background: #34363c; padding: 5px 12px; border: 1px solid #26272b; }"
        "QTabBar::tab:selected { background: #45484f; }"
        "QGroupBox { border: 1px solid #3a3d44; border-radius: 5px; margin-top: 12px; padding-top: 6px; }"
        "QGroupBox::title { subcontrol-origin: margin; left: 8px; padding: 0 4px; color: #c8cbd2; }"
        "QSlider::groove:horizontal { height: 4px; background: #25262a; border-radius: 2px; }"
        "QSlider::sub-page:horizontal { background: #4a86d0; border-radius: 2px; }"
        "QSlider::handle:horizontal { background: #d8dbe2; width: 12px; margin: -5px 0; border-radius: 6px; }"));
}

}  // namespace parley::widgets
