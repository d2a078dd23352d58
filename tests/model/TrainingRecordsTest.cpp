// One serialiser for a run's records (TrainingRecords.h): the log.jsonl written during training
// holds exactly the records the events give through it, which is what --progress-json prints.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include <nlohmann/json.hpp>

#include "TrainedModel.h"
#include "parley/model/Trainer.h"
#include "parley/model/TrainingRecords.h"

using namespace parley;
using namespace parley::model;

TEST(TrainingRecords, TheLogHoldsTheRecordsOfTheEvents) {
    const TrainOptions o = test::tinyRun("records", 4);
    std::vector<nlohmann::json> fromEvents;
    TrainEvents events;
    events.onLoss = [&](const LossPoint& p) { fromEvents.push_back(lossRecord(p)); };
    events.onValidation = [&](const ValidationPoint& v) { fromEvents.push_back(validationRecord(v)); };
    events.onRankThroughput = [&](const RankThroughput& t) { fromEvents.push_back(rankThroughputRecord(t)); };
    train(o, events, {});

    std::vector<nlohmann::json> logged;
    std::ifstream log(o.runDir + "/log.jsonl");
    for (std::string line; std::getline(log, line);) {
        auto record = nlohmann::json::parse(line);
        const std::string type = record.value("type", "");
        if (type == "loss" || type == "val" || type == "ranks") logged.push_back(record);
    }
    ASSERT_EQ(logged.size(), fromEvents.size());
    std::size_t validations = 0;
    for (std::size_t i = 0; i < logged.size(); ++i) {
        EXPECT_EQ(logged[i], fromEvents[i]) << i;
        if (logged[i]["type"] == "val") {
            ++validations;
            EXPECT_TRUE(logged[i].contains("fdtw") && logged[i].contains("lve")) << logged[i].dump();
        }
    }
    EXPECT_GT(validations, 0u);
}
