#pragma once
// One tiny model trained once per test binary on the tiny corpus, shared by the tests that need
// a real checkpoint.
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

}  // namespace parley::test
