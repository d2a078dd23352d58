#include "parley/model/TrainingRecords.h"

namespace parley::model {

nlohmann::json lossRecord(const LossPoint& p) {
    nlohmann::json r = {{"type", "loss"},          {"step", p.step}, {"epoch", p.epoch}, {"total", p.total},
                        {"rec", p.reconstruction}, {"l1", p.l1},     {"lr", p.lr}};
    if (p.contact != 0) r["contact"] = p.contact;
    return r;
}

nlohmann::json validationRecord(const ValidationPoint& v) {
    return {{"type", "val"},
            {"step", v.step},
            {"epoch", v.epoch},
            {"rec", v.loss},
            {"lip_max", v.lipMax},
            {"lip_mean", v.lipMean},
            {"upper_mean", v.upperMean},
            {"face_mean", v.faceMean},
            {"fdtw", v.fdtw},
            {"lve", v.lve},
            {"fdd", v.fdd}};
}

nlohmann::json rankThroughputRecord(const RankThroughput& t) {
    nlohmann::json steps = nlohmann::json::array(), samples = nlohmann::json::array(),
                   waiting = nlohmann::json::array();
    for (const auto& r : t.ranks) {
        steps.push_back(r.stepsPerSecond);
        samples.push_back(r.samplesPerSecond);
        waiting.push_back(r.waitingFraction);
    }
    return {
        {"type", "ranks"}, {"step", t.step}, {"steps_per_s", steps}, {"samples_per_s", samples}, {"waiting", waiting}};
}

}  // namespace parley::model
