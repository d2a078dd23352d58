#pragma once
// Where Parley's bundled files live: $PARLEY_RESOURCE_DIR if set, else the installed share
// folder next to the executable (../share/parley), else the system install prefix, else the
// source tree (a development build run in place).
#include <QString>

namespace parley::widgets {

QString resourceDir();
QString defaultCheckpointPath();   // resources/models/default.parleymodel, empty if absent
QString defaultSampleAudioPath();  // resources/samples/hello.wav (or the first sample), empty if absent

}  // namespace parley::widgets
