#pragma once
// The per-frame blend-shape weights as a table, for engines that drive their own shape keys and
// for editing outside Parley: CSV (header "time,e0_lips,e1,...", one row per frame) or JSON
// ({"fps", "audio", "time": [...], "elements": [{"name", "weights": [...]}, ...]}), by extension.
#include <string>

#include "parley/base/BlendShapes.h"

namespace parley {

bool isWeightsTablePath(const std::string& path);  // .csv or .json

// Atomic. `audio`: the clip's file name, kept in the JSON form.
void writeWeightsTable(const std::string& path, const BlendShapeWeights& weights, const std::string& audio = {});
// The fps comes from the JSON's "fps", or from the CSV's time column (`fallbackFps` for a single
// row or where times are not evenly spaced). Throws parley::Error naming file and line.
BlendShapeWeights readWeightsTable(const std::string& path, double fallbackFps = 30.0);

// Reorders an imported table's columns into `names`' order: a column matches by exact name or by
// its "e<index>" prefix (so renamed regions still match). Elements without a column get weight 0
// and are listed in `missing`; a column that matches nothing is an Error.
BlendShapeWeights matchWeightColumns(const BlendShapeWeights& table, const std::vector<std::string>& names,
                                     std::vector<std::string>* missing = nullptr);

}  // namespace parley
