#pragma once
// The network's and the training's configuration as data: presets (paper, default, tiny) or a
// JSON file, saved verbatim in every checkpoint so a checkpoint alone rebuilds its network.
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "parley/base/AudioAugmentation.h"

namespace parley::model {

enum class Modulation { AdaIN, Reference };  // paper Eq. 2 | Z*sigma + mu on batch-normed Z
enum class StyleMean { Clip, Template };     // paper Eq. 1 | the reference implementation

struct ModelConfig {
    std::string preset = "default";
    // Network.
    int channels = 256;         // C: motion-feature channels, rows of W
    int styleChannels = 512;    // C_face of the style encoder
    int styleBlocks = 4;        // residual units in the style encoder (units 1 and 3 stride 2)
    bool styleDiffStd = false;  // reference impl.: also the std of the first difference
    int decoderBlocks = 8;
    double alpha = 0.1;
    double beta = 1e-4;  // L1 weight on W; 0 = "w/o Regional"
    // 0 (the paper): the L1 term's subgradient goes through Adam, which scales every entry's step
    // to about lr, so an entry the motion does not need oscillates around zero instead of
    // reaching it, and those entries spread every element over the whole mesh. > 0: the L1 acts
    // as a proximal step after each Adam step instead (decoupled, as AdamW decouples weight decay),
    // W <- sign(W) max(|W| - lr * l1Proximal, 0): unused entries become exactly zero. beta still
    // names the term's weight in the logged loss.
    double l1Proximal = 0.0;
    // > 0: W's elements are kept regional by support maps, as in sparse localised deformation
    // components (Neumann et al. 2013). After each Adam step every vertex of an element is shrunk
    // towards zero (its x, y, z together) by lr * strength * lambda, where lambda rises from 0 at
    // locality_radius[0] to 1 at [1] of the distance from the element's peak vertex on the mean
    // training template, both as fractions of its bounding-box diagonal. Unlike a uniform L1,
    // an element's own region is not shrunk at all, so small, precise elements (the lips) keep
    // their magnitude while the far ends of every element are cut. The strength rises from 0
    // over the first locality_ramp of training, so the elements find their regions first.
    double localityStrength = 0.0;
    std::array<double, 2> localityRadius{0.06, 0.15};
    double localityRamp = 0.25;
    bool composite = true;  // false = "w/o Composite" (sigma 1, mu 0)
    Modulation modulation = Modulation::AdaIN;
    StyleMean styleMean = StyleMean::Clip;
    double adainEps = 1e-5;
    // Whether the template embedding W x template trains W (the paper's and reference
    // implementation's tied form: yes). The template is non-zero on every vertex, neck and scalp
    // included, so its gradient reaches every column of W and spreads the elements that the L1
    // keeps local; false uses the same W in the forward pass but lets only motion shape it.
    bool templateGrad = true;
    // > 0: the lip contact term (LipContact.h) at the frames of bilabial phones, read from the
    // corpus' phone timings (parley-corpus.json); 1 weighs the lip pairs' error per coordinate
    // like the whole face's. Datasets without timings train without it, with a warning.
    double lipContact = 0.0;
    // The same term's weight at all other frames, as a fraction of lip_contact: without it the
    // term only asks the lips to close, and lips that close where the target's are apart cost
    // nothing more than the reconstruction.
    double lipContactElsewhere = 0.0;
    // [upper, lower] vertex pairs of the lips; empty: the procedural head's lip rows.
    std::vector<std::array<std::uint32_t, 2>> lipContactPairs;
    // Audio encoder.
    std::string encoder = "mel";  // "mel" | "hubert"
    int melBins = 80;
    int melChannels = 256;  // width of the learned conv encoder over log-mel frames
    int melBlocks = 4;
    // "none" | "utterance": subtract each mel bin's mean over the clip's speech frames
    // (utteranceNormalised in MelSpectrogram.h), against microphone and room colouring.
    std::string melNormalisation = "none";
    int hubertLayer = -1;  // -1 = last transformer layer
    bool hubertWeightedSum = false;
    int hubertFreezeEpochs = 10;
    // Training.
    double lr = 1e-4;
    std::string lrSchedule = "constant";  // or "cosine": decays to lr * lrFinal over all epochs
    double lrFinal = 0.05;
    int batch = 8;
    int epochs = 120;
    int validationInterval = 200;  // steps
    int maxCropFrames = 0;         // 0 = no cap beyond the shortest clip of the batch
    std::string lrNote;            // why a preset deviates from the paper's lr
    // Training-time augmentation of the training split's audio ("augment"; off by default, and
    // then absent from the JSON so configs and checkpoints without it stay as they were).
    AugmentationSettings augment;

    static ModelConfig fromPreset(const std::string& name);  // throws for unknown names
    static bool isPresetName(const std::string& name);       // paper, paper-hubert, default, tiny
    // A preset name or a JSON file (which may name a "preset" to start from).
    static ModelConfig resolve(const std::string& nameOrFile);
    nlohmann::json toJson() const;
    static ModelConfig fromJson(const nlohmann::json& j);  // missing keys keep defaults
    void validate() const;                                 // throws parley::Error on nonsense
};

}  // namespace parley::model
