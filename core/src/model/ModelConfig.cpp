#include "model/ModelConfig.h"

#include <fstream>

#include "model/AugmentationConfig.h"
#include "parley/base/Error.h"

namespace parley::model {

bool ModelConfig::isPresetName(const std::string& name) {
    return name == "paper" || name == "paper-hubert" || name == "default" || name == "tiny";
}

ModelConfig ModelConfig::fromPreset(const std::string& name) {
    ModelConfig c;
    c.preset = name;
    if (name == "paper") return c;  // the defaults above are the paper's / reference impl.'s sizes
    if (name == "paper-hubert") {
        // The paper's whole method: its sizes with the pretrained HuBERT (last layer, frozen for
        // the first epochs). Needs weights the user downloads; `paper` runs without them.
        c.encoder = "hubert";
        return c;
    }
    if (name == "default") {
        // Sized to train on the synthetic corpus (36 speakers x 20 composed sentences) on 2 CPU
        // cores in about 20 minutes.
        c.channels = 64;
        c.styleChannels = 64;
        c.decoderBlocks = 4;
        c.melChannels = 96;
        c.melBlocks = 3;
        c.epochs = 100;
        c.lr = 1e-3;
        c.lrSchedule = "cosine";
        c.validationInterval = 250;
        c.maxCropFrames = 60;
        // W learns from motion only (docs/model-evaluation.md#w-locality): the template's
        // gradient spread every element over the neck and cost lip accuracy.
        c.templateGrad = false;
        // W's elements regional by support maps (docs/model-evaluation.md#regional-w-support-maps-2026-12-17):
        // a median element on 3.7% of the vertices instead of 15.7%, at the same accuracy.
        c.localityStrength = 1.0;
        c.localityRadius = {0.06, 0.15};
        c.lrNote =
            "lr 1e-3 instead of the paper's 1e-4: a small corpus and a 20-minute CPU budget "
            "(about 5k steps) need the larger step; Adam stays stable at this size. Crops capped "
            "at 60 frames (2 s) to bound the cost of a step. Cosine decay to 5% so the last "
            "epochs settle instead of hopping between minima at the large step. 100 epochs: "
            "the small upper-face motion is only learned after about 2k steps (docs/model-evaluation.md).";
        return c;
    }
    if (name == "tiny") {
        c.channels = 16;
        c.styleChannels = 16;
        c.styleBlocks = 2;
        c.decoderBlocks = 2;
        c.melBins = 20;
        c.melChannels = 16;
        c.melBlocks = 1;
        c.batch = 4;
        c.epochs = 10;
        c.lr = 3e-3;
        c.validationInterval = 20;
        c.maxCropFrames = 40;
        c.lrNote = "tests: a large lr so a few dozen steps show the loss falling";
        return c;
    }
    throw Error("unknown model preset '" + name + "' (expected paper, paper-hubert, default, tiny or a .json file)");
}

ModelConfig ModelConfig::resolve(const std::string& nameOrFile) {
    if (isPresetName(nameOrFile)) return fromPreset(nameOrFile);
    std::ifstream in(nameOrFile);
    if (!in) throw Error(nameOrFile, "cannot open model config (not a preset name either)");
    nlohmann::json j;
    try {
        in >> j;
    } catch (const std::exception& e) {
        throw Error(nameOrFile, std::string("invalid JSON: ") + e.what());
    }
    try {
        ModelConfig c = fromJson(j);
        if (!j.contains("preset")) c.preset = nameOrFile;
        c.validate();
        return c;
    } catch (const Error& e) {
        throw Error(nameOrFile, e.what());
    }
}

nlohmann::json ModelConfig::toJson() const {
    nlohmann::json j = {{"preset", preset},
                        {"channels", channels},
                        {"style_channels", styleChannels},
                        {"style_blocks", styleBlocks},
                        {"style_diff_std", styleDiffStd},
                        {"decoder_blocks", decoderBlocks},
                        {"alpha", alpha},
                        {"beta", beta},
                        {"l1_proximal", l1Proximal},
                        {"locality_strength", localityStrength},
                        {"locality_radius", localityRadius},
                        {"locality_ramp", localityRamp},
                        {"composite", composite},
                        {"modulation", modulation == Modulation::AdaIN ? "adain" : "reference"},
                        {"style_mean", styleMean == StyleMean::Clip ? "clip" : "template"},
                        {"adain_eps", adainEps},
                        {"template_grad", templateGrad},
                        {"lip_contact", lipContact},
                        {"lip_contact_pairs", lipContactPairs},
                        {"lip_contact_elsewhere", lipContactElsewhere},
                        {"encoder", encoder},
                        {"mel_bins", melBins},
                        {"mel_channels", melChannels},
                        {"mel_blocks", melBlocks},
                        {"mel_normalisation", melNormalisation},
                        {"hubert_layer", hubertLayer},
                        {"hubert_weighted_sum", hubertWeightedSum},
                        {"hubert_freeze_epochs", hubertFreezeEpochs},
                        {"lr", lr},
                        {"lr_schedule", lrSchedule},
                        {"lr_final", lrFinal},
                        {"batch", batch},
                        {"epochs", epochs},
                        {"validation_interval", validationInterval},
                        {"max_crop_frames", maxCropFrames},
                        {"lr_note", lrNote}};
    if (augment.enabled()) j["augment"] = augmentationToJson(augment);
    return j;
}

ModelConfig ModelConfig::fromJson(const nlohmann::json& j) {
    if (!j.is_object()) throw Error("model config must be a JSON object");
    // A file may start from a preset and override some keys.
    ModelConfig c = j.contains("preset") && j["preset"].is_string() && isPresetName(j["preset"].get<std::string>())
                        ? fromPreset(j["preset"].get<std::string>())
                        : ModelConfig{};
    static const char* known[] = {"preset",
                                  "channels",
                                  "style_channels",
                                  "style_blocks",
                                  "style_diff_std",
                                  "decoder_blocks",
                                  "alpha",
                                  "beta",
                                  "l1_proximal",
                                  "locality_strength",
                                  "locality_radius",
                                  "locality_ramp",
                                  "composite",
                                  "modulation",
                                  "style_mean",
                                  "adain_eps",
                                  "template_grad",
                                  "lip_contact",
                                  "lip_contact_pairs",
                                  "lip_contact_elsewhere",
                                  "encoder",
                                  "mel_bins",
                                  "mel_channels",
                                  "mel_blocks",
                                  "mel_normalisation",
                                  "hubert_layer",
                                  "hubert_weighted_sum",
                                  "hubert_freeze_epochs",
                                  "lr",
                                  "lr_schedule",
                                  "lr_final",
                                  "batch",
                                  "epochs",
                                  "validation_interval",
                                  "max_crop_frames",
                                  "lr_note",
                                  "augment"};
    for (auto it = j.begin(); it != j.end(); ++it) {
        bool ok = false;
        for (const char* k : known) ok = ok || it.key() == k;
        if (!ok) throw Error("unknown model config key '" + it.key() + "'");
    }
    try {
        auto get = [&](const char* key, auto& field) {
            if (j.contains(key)) field = j[key].get<std::decay_t<decltype(field)>>();
        };
        get("preset", c.preset);
        get("channels", c.channels);
        get("style_channels", c.styleChannels);
        get("style_blocks", c.styleBlocks);
        get("style_diff_std", c.styleDiffStd);
        get("decoder_blocks", c.decoderBlocks);
        get("alpha", c.alpha);
        get("beta", c.beta);
        get("l1_proximal", c.l1Proximal);
        get("locality_strength", c.localityStrength);
        // Exactly [near, far]: a longer list would otherwise be read by its first two numbers.
        if (j.contains("locality_radius") && !(j["locality_radius"].is_array() && j["locality_radius"].size() == 2))
            throw Error("locality_radius must be [near, far]");
        get("locality_radius", c.localityRadius);
        get("locality_ramp", c.localityRamp);
        get("composite", c.composite);
        if (j.contains("modulation")) {
            const auto m = j["modulation"].get<std::string>();
            if (m != "adain" && m != "reference") throw Error("modulation must be 'adain' or 'reference'");
            c.modulation = m == "adain" ? Modulation::AdaIN : Modulation::Reference;
        }
        if (j.contains("style_mean")) {
            const auto m = j["style_mean"].get<std::string>();
            if (m != "clip" && m != "template") throw Error("style_mean must be 'clip' or 'template'");
            c.styleMean = m == "clip" ? StyleMean::Clip : StyleMean::Template;
        }
        get("adain_eps", c.adainEps);
        get("template_grad", c.templateGrad);
        get("lip_contact", c.lipContact);
        get("lip_contact_pairs", c.lipContactPairs);
        get("lip_contact_elsewhere", c.lipContactElsewhere);
        get("encoder", c.encoder);
        get("mel_bins", c.melBins);
        get("mel_channels", c.melChannels);
        get("mel_blocks", c.melBlocks);
        get("mel_normalisation", c.melNormalisation);
        get("hubert_layer", c.hubertLayer);
        get("hubert_weighted_sum", c.hubertWeightedSum);
        get("hubert_freeze_epochs", c.hubertFreezeEpochs);
        get("lr", c.lr);
        get("lr_schedule", c.lrSchedule);
        get("lr_final", c.lrFinal);
        get("batch", c.batch);
        get("epochs", c.epochs);
        get("validation_interval", c.validationInterval);
        get("max_crop_frames", c.maxCropFrames);
        get("lr_note", c.lrNote);
        if (j.contains("augment")) c.augment = augmentationFromJson(j["augment"]);
        // A config written by toJson (which always writes lr_note) before a key existed was
        // trained without that key's feature, whatever the preset says now.
        if (j.contains("lr_note")) {
            if (!j.contains("template_grad")) c.templateGrad = true;
            if (!j.contains("l1_proximal")) c.l1Proximal = 0.0;
            if (!j.contains("locality_strength")) c.localityStrength = 0.0;
            if (!j.contains("mel_normalisation")) c.melNormalisation = "none";
            if (!j.contains("lip_contact")) c.lipContact = 0.0;
        }
    } catch (const nlohmann::json::exception& e) {
        throw Error(std::string("model config: wrong type: ") + e.what());
    }
    c.validate();
    return c;
}

void ModelConfig::validate() const {
    auto need = [](bool ok, const std::string& what) {
        if (!ok) throw Error("model config: " + what);
    };
    need(channels > 0 && styleChannels > 0 && melChannels > 0 && melBins > 0, "channel counts must be positive");
    need(styleBlocks >= 1 && decoderBlocks >= 1 && melBlocks >= 0, "block counts out of range");
    // Upper bounds too: a checkpoint's config is read before its weights, and a corrupt one asking
    // for a billion channels would otherwise allocate the network before anything can object.
    need(channels <= 8192 && styleChannels <= 8192 && melChannels <= 8192 && melBins <= 1024,
         "channel counts above 8192 (or mel bins above 1024) are not a model Parley can build");
    need(styleBlocks <= 256 && decoderBlocks <= 256 && melBlocks <= 256, "block counts above 256");
    need(melNormalisation == "none" || melNormalisation == "utterance",
         "mel_normalisation must be 'none' or 'utterance'");
    need(alpha > 0, "alpha must be positive");
    need(beta >= 0, "beta must be >= 0");
    need(l1Proximal >= 0 && l1Proximal < 1, "l1_proximal must be in [0, 1)");
    need(localityStrength >= 0 && localityStrength <= 100, "locality_strength must be in [0, 100]");
    need(localityRadius[0] >= 0 && localityRadius[0] < localityRadius[1] && localityRadius[1] <= 2,
         "locality_radius must be [near, far] with 0 <= near < far <= 2 (fractions of the template's diagonal)");
    need(localityRamp >= 0 && localityRamp <= 1, "locality_ramp must be in [0, 1]");
    need(lipContact >= 0 && lipContact <= 1000, "lip_contact must be in [0, 1000]");
    need(lipContactElsewhere >= 0 && lipContactElsewhere <= 1, "lip_contact_elsewhere must be in [0, 1]");
    for (const auto& p : lipContactPairs)
        need(p[0] != p[1], "lip_contact_pairs: [" + std::to_string(p[0]) + ", " + std::to_string(p[1]) +
                               "] names one vertex twice (an upper and a lower lip vertex are needed)");
    need(!augment.spectralEffects() || encoder == "mel",
         "augment: colour and mask act on log-mel features, and the hubert encoder reads raw samples");
    need(encoder == "mel" || encoder == "hubert", "encoder must be 'mel' or 'hubert'");
    need(lr > 0 && batch >= 1 && epochs >= 0 && validationInterval >= 1, "training settings out of range");
    need(lrSchedule == "constant" || lrSchedule == "cosine", "lr_schedule must be 'constant' or 'cosine'");
    need(lrFinal > 0 && lrFinal <= 1, "lr_final must be in (0, 1]");
    need(adainEps > 0, "adain_eps must be positive");
}

}  // namespace parley::model
