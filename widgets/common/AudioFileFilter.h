#pragma once
// Core's list of audio suffixes in the forms Qt wants: name patterns for QDir, a file-dialog
// filter, and a check for dropped or typed names.
#include <QString>
#include <QStringList>

namespace parley::widgets {

QStringList audioNamePatterns();                // "*.wav", "*.flac", ...
QString audioFileDialogFilter();                // "Audio (*.wav ...);;All files (*)", translated
bool isAudioFileName(const QString& fileName);  // by suffix, any case

}  // namespace parley::widgets
