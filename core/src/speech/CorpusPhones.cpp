#include "parley/speech/CorpusPhones.h"

#include <filesystem>
#include <fstream>

#include <nlohmann/json.hpp>

#include "parley/base/Error.h"
#include "parley/speech/PhoneClass.h"

namespace parley::speech {

std::map<std::string, CorpusClipPhones> readCorpusPhones(const std::string& corpusDir) {
    const std::string path = (std::filesystem::path(corpusDir) / "parley-corpus.json").string();
    std::ifstream in(path);
    if (!in) throw Error(path, "cannot open (phone timings come from a corpus made by `parley-cli synth`)");
    nlohmann::json manifest;
    try {
        in >> manifest;
    } catch (const std::exception& e) {
        throw Error(path, std::string("not valid JSON: ") + e.what());
    }
    std::map<std::string, CorpusClipPhones> out;
    try {
        const double rate = manifest.at("sampleRate").get<double>();
        if (!(rate > 0)) throw Error(path, "sampleRate must be positive");
        for (const auto& clip : manifest.at("clips")) {
            const std::string key =
                clip.at("subject").get<std::string>() + "_" + clip.at("sentence").get<std::string>();
            if (!clip.contains("phonemes"))
                throw Error(path, "clip " + key + " has no phoneme timings (regenerate the corpus with this version)");
            CorpusClipPhones c;
            c.text = clip.value("text", std::string());
            for (const auto& e : clip.at("phonemes")) {
                const double start = e.at("startSample").get<double>() / rate,
                             end = e.at("endSample").get<double>() / rate;
                // A multi-part phoneme (a diphthong espeak-ng names as one) splits by its parts'
                // shares, as the synthetic face was animated.
                double t = start;
                for (const auto& part : arpabetOfIpa(e.at("phoneme").get<std::string>())) {
                    const double next = t + part.share * (end - start);
                    if (next > t) {
                        if (part.phone == "sil" && !c.phones.empty() && c.phones.back().phone == "sil")
                            c.phones.back().end = next;
                        else c.phones.push_back({part.phone, t, next});
                    }
                    t = next;
                }
            }
            out.emplace(key, std::move(c));
        }
    } catch (const nlohmann::json::exception& e) {
        throw Error(path, std::string("unexpected manifest layout: ") + e.what());
    }
    return out;
}

}  // namespace parley::speech
