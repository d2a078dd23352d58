#include "parley/speech/AcousticModels.h"

#include <algorithm>
#include <cstdlib>
#include <filesystem>

#include "parley/speech/SpeechError.h"

#ifndef PARLEY_POCKETSPHINX_MODELDIR
#define PARLEY_POCKETSPHINX_MODELDIR "/usr/share/pocketsphinx/model"
#endif

namespace parley::speech {

namespace fs = std::filesystem;

std::string acousticModelRoot() {
    if (const char* env = std::getenv("PARLEY_POCKETSPHINX_MODELS"); env && *env) return env;
    return PARLEY_POCKETSPHINX_MODELDIR;
}

std::vector<AcousticModel> installedAcousticModels() {
    std::vector<AcousticModel> models;
    std::error_code ec;
    const fs::path root = acousticModelRoot();
    if (!fs::is_directory(root, ec)) return models;
    for (const auto& entry : fs::directory_iterator(root, ec)) {
        if (!entry.is_directory(ec)) continue;
        const std::string name = entry.path().filename().string();
        const fs::path acoustic = entry.path() / name;
        if (!fs::is_regular_file(acoustic / "mdef", ec)) continue;
        // The dictionary: the first *.dict in sorted order, so the choice never depends on the
        // file system's listing order.
        std::vector<std::string> dicts;
        for (const auto& f : fs::directory_iterator(entry.path(), ec))
            if (f.is_regular_file(ec) && f.path().extension() == ".dict") dicts.push_back(f.path().string());
        if (dicts.empty()) continue;
        std::sort(dicts.begin(), dicts.end());
        AcousticModel m;
        m.name = name;
        m.language = name.substr(0, name.find('-'));
        m.acousticDir = acoustic.string();
        m.dictionary = dicts.front();
        const fs::path phoneLm = entry.path() / (name + "-phone.lm.bin");
        if (fs::is_regular_file(phoneLm, ec)) m.phoneLm = phoneLm.string();
        models.push_back(std::move(m));
    }
    std::sort(models.begin(), models.end(),
              [](const AcousticModel& a, const AcousticModel& b) { return a.name < b.name; });
    return models;
}

std::vector<std::string> supportedLanguages() {
    std::vector<std::string> languages;
    for (const auto& m : installedAcousticModels()) languages.push_back(m.language);
    std::sort(languages.begin(), languages.end());
    languages.erase(std::unique(languages.begin(), languages.end()), languages.end());
    return languages;
}

AcousticModel acousticModelFor(const std::string& language) {
    const auto models = installedAcousticModels();
    for (const auto& m : models)
        if (m.name == language) return m;
    for (const auto& m : models)
        if (m.language == language) return m;
    std::string installed;
    for (const auto& m : models) installed += (installed.empty() ? "" : ", ") + m.language + " (" + m.name + ")";
    throw SpeechError(SpeechError::Reason::UnsupportedLanguage, {},
                      "no PocketSphinx acoustic model for language '" + language + "' in " + acousticModelRoot() +
                          "; installed: " + (installed.empty() ? "none (install pocketsphinx-en-us)" : installed));
}

}  // namespace parley::speech
