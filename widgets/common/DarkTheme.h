#pragma once
// A dark, low-glare theme in the manner of DCC tools: Fusion with a neutral grey palette and a
// blue accent, so the viewport's colours read true.
class QApplication;

namespace parley::widgets {
void applyDarkTheme(QApplication& app);
}
