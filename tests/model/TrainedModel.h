#pragma once
// One tiny model trained once per test binary on the tiny corpus, shared by the tests that need
// a real checkpoint.
#include <fstream>
#include <string>
#include <vector>

#include "TinyCorpus.h"
#include "parley/model/Trainer.h"

namespace parley::test {

struct TrainedModel {
    std::string corpus, run, checkpoint;
    std::vector<double> losses;
};

inline const TrainedModel& trainedModel() {
    static const TrainedModel model = [] {
        TrainedModel m;
        m.corpus = writeTinyCorpus(tempDir("corpus"));
        m.run = tempDir("run-shared");
        std::filesystem::remove_all(m.run);
        model::TrainOptions o;
        o.dataDir = m.corpus;
        o.runDir = m.run;
        o.config = "tiny";
        o.maxSteps = 60;
        o.epochs = 100;
        o.threads = 1;
        model::TrainEvents ev;
        ev.onLoss = [&m](const model::LossPoint& p) { m.losses.push_back(p.reconstruction); };
        m.checkpoint = model::train(o, ev, {});
        return m;
    }();
    return model;
}

// Options for a fresh tiny run on the shared corpus in its own folder (emptied first): one
// thread, the given epochs and seed; tests set the rest.
inline model::TrainOptions tinyRun(const std::string& name, long epochs = 50, unsigned seed = 5) {
    const std::string dir = tempDir(name);
    std::filesystem::remove_all(dir);
    model::TrainOptions o;
    o.dataDir = trainedModel().corpus;
    o.runDir = dir + "/run";
    o.config = "tiny";
    o.epochs = epochs;
    o.threads = 1;
    o.seed = seed;
    return o;
}

// tinyRun with a config file `json` written beside the run (its epochs count, not tinyRun's).
inline model::TrainOptions tinyRunWithConfig(const std::string& name, const std::string& json, unsigned seed) {
    model::TrainOptions o = tinyRun(name, -1, seed);
    std::filesystem::create_directories(tempDir(name));
    o.config = tempDir(name) + "/config.json";
    std::ofstream(o.config) << json;
    return o;
}

}  // namespace parley::test
