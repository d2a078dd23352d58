#include "model/AugmentationConfig.h"

#include <functional>

#include "parley/base/Error.h"

namespace parley::model {

namespace {

using Json = nlohmann::json;

Json range(const std::array<double, 2>& r) { return Json::array({r[0], r[1]}); }

std::array<double, 2> readRange(const Json& j, const std::string& what) {
    if (!j.is_array() || j.size() != 2 || !j[0].is_number() || !j[1].is_number())
        throw Error("augment: " + what + " must be [low, high]");
    return {j[0].get<double>(), j[1].get<double>()};
}

double readProbability(const Json& j, const std::string& what) {
    if (!j.is_number()) throw Error("augment: " + what + " must be a probability in [0, 1]");
    return j.get<double>();
}

// One effect: a number (its probability), a [low, high] range (probability 1) or an object with
// "p" and the named range keys.
void readEffect(const Json& j, const std::string& name, double& p,
                std::initializer_list<std::pair<const char*, std::array<double, 2>*>> ranges,
                const std::function<void(const Json&)>& extra = {}) {
    if (j.is_number()) {
        p = readProbability(j, name);
        return;
    }
    if (j.is_array()) {
        if (ranges.size() == 0) throw Error("augment: " + name + " takes a probability, not a range");
        *ranges.begin()->second = readRange(j, name);
        p = 1.0;
        return;
    }
    if (!j.is_object()) throw Error("augment: " + name + " must be a number, a range or an object");
    for (auto it = j.begin(); it != j.end(); ++it) {
        bool known = it.key() == "p" || (extra && it.key() == "kinds");
        for (const auto& r : ranges) known = known || it.key() == r.first;
        if (!known) throw Error("augment: unknown key '" + it.key() + "' in " + name);
    }
    p = j.contains("p") ? readProbability(j["p"], name + ".p") : 1.0;
    for (const auto& r : ranges)
        if (j.contains(r.first)) *r.second = readRange(j[r.first], name + "." + r.first);
    if (extra) extra(j);
}

}  // namespace

Json augmentationToJson(const AugmentationSettings& s) {
    Json kinds = Json::array();
    for (NoiseKind k : s.noiseKinds) kinds.push_back(noiseKindName(k));
    return {{"copies", s.copies},
            {"seed", s.seed},
            {"gain", {{"p", s.gainProbability}, {"db", range(s.gainDb)}}},
            {"noise", {{"p", s.noiseProbability}, {"snr_db", range(s.noiseSnrDb)}, {"kinds", kinds}}},
            {"reverb", {{"p", s.reverbProbability}, {"rt60", range(s.rt60)}, {"drr_db", range(s.drrDb)}}},
            {"telephone", {{"p", s.telephoneProbability}}},
            {"speed", {{"p", s.speedProbability}, {"range", range(s.speed)}}},
            {"vtlp", {{"p", s.vtlpProbability}, {"range", range(s.vtlp)}}},
            {"colour", {{"p", s.colourProbability}, {"db", range(s.colourDb)}, {"tilt_db", range(s.tiltDbPerOctave)}}},
            {"mask", {{"p", s.maskProbability}, {"bins", range(s.maskBins)}}}};
}

AugmentationSettings augmentationFromJson(const Json& j) {
    if (j.is_string()) return AugmentationSettings::preset(j.get<std::string>());
    if (!j.is_object()) throw Error("augment: must be a preset name or an object");
    AugmentationSettings s;
    if (j.contains("preset")) {
        if (!j["preset"].is_string()) throw Error("augment: preset must be a name");
        s = AugmentationSettings::preset(j["preset"].get<std::string>());
    }
    for (auto it = j.begin(); it != j.end(); ++it) {
        const std::string& key = it.key();
        const Json& v = it.value();
        if (key == "preset") continue;
        if (key == "copies") {
            if (!v.is_number_integer()) throw Error("augment: copies must be a whole number");
            s.copies = v.get<int>();
        } else if (key == "seed") {
            if (!v.is_number_unsigned() && !(v.is_number_integer() && v.get<long long>() >= 0))
                throw Error("augment: seed must be a whole number >= 0");
            s.seed = v.get<std::uint64_t>();
        } else if (key == "gain") {
            readEffect(v, key, s.gainProbability, {{"db", &s.gainDb}});
        } else if (key == "noise") {
            readEffect(v, key, s.noiseProbability, {{"snr_db", &s.noiseSnrDb}}, [&](const Json& o) {
                if (!o.contains("kinds")) return;
                if (!o["kinds"].is_array()) throw Error("augment: noise.kinds must be a list of names");
                s.noiseKinds.clear();
                for (const auto& k : o["kinds"]) {
                    if (!k.is_string()) throw Error("augment: noise.kinds must be a list of names");
                    s.noiseKinds.push_back(noiseKindFromName(k.get<std::string>()));
                }
            });
        } else if (key == "reverb") {
            readEffect(v, key, s.reverbProbability, {{"rt60", &s.rt60}, {"drr_db", &s.drrDb}});
        } else if (key == "telephone") {
            readEffect(v, key, s.telephoneProbability, {});
        } else if (key == "speed") {
            readEffect(v, key, s.speedProbability, {{"range", &s.speed}});
        } else if (key == "vtlp") {
            readEffect(v, key, s.vtlpProbability, {{"range", &s.vtlp}});
        } else if (key == "colour") {
            readEffect(v, key, s.colourProbability, {{"db", &s.colourDb}, {"tilt_db", &s.tiltDbPerOctave}});
        } else if (key == "mask") {
            readEffect(v, key, s.maskProbability, {{"bins", &s.maskBins}});
        } else {
            throw Error("augment: unknown key '" + key + "'");
        }
    }
    s.validate();
    return s;
}

}  // namespace parley::model
