#pragma once
// The parley-cli binary that came with the GUI, for work the GUI runs as child processes (the
// ranks of a data-parallel training run). Installed, both live in bin/; in a build tree the GUI
// is app/gui/parley and the CLI app/cli/parley-cli.
#include <QString>

namespace parley::widgets {

struct CliProgram {
    QString path;   // empty when not found
    QString error;  // then: where it was looked for
};

CliProgram findCliProgram();

}  // namespace parley::widgets
