#pragma once
// The JSON records of a training run, from one serialiser for both places they appear: the run's
// log.jsonl and parley-cli train --progress-json (which the training monitor reads), so the two
// always carry the same keys.
#include <nlohmann/json.hpp>

#include "parley/model/Trainer.h"

namespace parley::model {

nlohmann::json lossRecord(const LossPoint& point);                // "type": "loss"
nlohmann::json validationRecord(const ValidationPoint& point);    // "type": "val"
nlohmann::json rankThroughputRecord(const RankThroughput& pace);  // "type": "ranks", one array per measure

}  // namespace parley::model
