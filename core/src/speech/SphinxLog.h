#pragma once
// PocketSphinx (sphinxbase) logs through one process-wide hook and prints pages of INFO lines to
// stderr by default. Parley installs its own hook once: everything is dropped except error
// lines, which are kept (the last few) so a failure can quote them; $PARLEY_POCKETSPHINX_LOG
// names a file that receives the full log, for debugging a model.
#include <string>

namespace parley::speech::detail {

void installSphinxLog();
// The error lines logged since the last call, joined by "; " (empty when there were none).
std::string takeSphinxErrors();

}  // namespace parley::speech::detail
