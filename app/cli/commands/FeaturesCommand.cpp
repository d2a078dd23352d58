// `parley-cli features --encoder hubert`: one transformer layer of a pretrained HuBERT /
// wav2vec 2.0 checkpoint as (frames, channels) float32 .npy at 50 Hz, before any projection.
#include <chrono>
#include <cstdio>
#include <iostream>

#include "CommandRegistry.h"
#include "DeviceOption.h"
#include "PrecisionOption.h"
#include "parley/base/Audio.h"
#include "parley/base/Error.h"
#include "parley/base/Npy.h"
#include "parley/hubert/FeatureExtractor.h"
#include "parley/hubert/WeightsLocation.h"
#include "parley/model/Device.h"

namespace parley::cli {
namespace {

int runFeatures(Arguments& args) {
    const auto encoder = args.option("encoder", "hubert");
    auto weights = args.option("weights");
    if (auto alias = args.option("hubert")) {
        if (weights) throw Error("give --weights or --hubert, not both");
        weights = alias;
    }
    const auto audioPath = args.required("audio");
    const auto outPath = args.required("out");
    const int layer = int(args.integer("layer", -1));
    const auto precision = hubert::parsePrecision(args.option("dtype", "fp32"));
    const double window = args.positive("window", 20.0);
    const double overlap = args.number("overlap", 2.0);
    const bool quiet = args.flag("quiet");
    const std::string device = parley::model::resolveDevice(deviceOption(args));
    args.finish();
    // bf16 is CPU autocast (AutocastScope); on a GPU it would silently run in fp32.
    if (precision != hubert::Precision::Float32 && device != "cpu")
        throw Error(std::string("--dtype ") + hubert::precisionName(precision) +
                    " runs on the CPU only (CPU autocast, oneDNN's int8); use --dtype fp32 with --device " + device);
    const auto run = precisionFor(precision, device);
    if (encoder != "hubert" && encoder != "wav2vec2")
        throw Error("unknown --encoder '" + encoder + "' (supported: hubert, which also runs wav2vec2 checkpoints)");
    if (window < 1.0) throw Error("--window must be at least 1 second");
    if (overlap < 0.0 || overlap * 2 > window) throw Error("--overlap must be between 0 and half the window");

    const auto path = hubert::resolveWeights(weights);
    const auto clip = loadAudio(audioPath);
    const auto start = std::chrono::steady_clock::now();
    auto extractor = hubert::FeatureExtractor::load(path, device);
    const auto loaded = std::chrono::steady_clock::now();
    const auto features = extractor.extract(clip.mono16k, layer, run, {}, window, overlap);
    const auto done = std::chrono::steady_clock::now();
    writeNpy(outPath, features.data.data(), {features.frames, features.channels});

    if (!quiet) {
        const auto& c = extractor.config();
        const int shown = layer < 0 ? c.numHiddenLayers + 1 + layer : layer;
        const double seconds = double(clip.mono16k.size()) / kModelSampleRate;
        const double compute = std::chrono::duration<double>(done - loaded).count();
        char buf[512];
        std::snprintf(buf, sizeof buf,
                      "%s: %zu frames x %zu channels at %.0f Hz (layer %d of %d, %s, %s-norm, %s input, %s)\n"
                      "weights %s; load %.2f s, extract %.2f s for %.2f s of audio (%.3f s per second)\n",
                      outPath.c_str(), features.frames, features.channels, features.frameRate, shown, c.numHiddenLayers,
                      hubert::precisionName(run), c.doStableLayerNorm ? "pre" : "post",
                      extractor.doNormalize() ? "normalised" : "raw", device.c_str(), extractor.weightsFile().c_str(),
                      std::chrono::duration<double>(loaded - start).count(), compute, seconds,
                      seconds > 0 ? compute / seconds : 0.0);
        std::cout << buf;
    }
    return 0;
}

const RegisterCommand reg{
    {"features", "write one HuBERT / wav2vec 2.0 layer's features of an audio file as .npy",
     "usage: parley-cli features --encoder hubert [--weights FILE|DIR] --audio AUDIO --out FEATS.npy\n"
     "                           [--layer K] [--dtype fp32|bf16|int8] [--device D] [--window S] [--overlap S]\n"
     "\n"
     "Runs a pretrained HuBERT or wav2vec 2.0 encoder on the audio (any format and rate libsndfile\n"
     "reads; mixed to mono and resampled to 16 kHz) and writes the output of transformer layer K as a\n"
     "float32 (frames, channels) array at 50 frames per second, before any projection. Layer K is what\n"
     "torchaudio's extract_features returns for it: for pre-norm (large) models without the encoder's\n"
     "final layer norm. The waveform is normalised to zero mean and unit variance only when the\n"
     "checkpoint's preprocessor_config.json says do_normalize.\n"
     "\n"
     "Weights (nothing is downloaded): a Hugging Face folder with model.safetensors and config.json\n"
     "(and preprocessor_config.json), e.g. facebook/hubert-large-ll60k or facebook/hubert-base-ls960;\n"
     "a .safetensors file with config.json beside it; or a torch.save() state dict (.pt/.pth, torchaudio\n"
     "or fairseq naming; config.json beside it, else the architecture is read off the tensor shapes).\n"
     "Without --weights the first checkpoint under ~/.local/share/parley/hubert/ is used\n"
     "($PARLEY_HUBERT_DIR or $XDG_DATA_HOME/parley/hubert if set), hubert-large-ll60k first.\n"
     "\n"
     "options:\n"
     "  --encoder NAME   hubert (default; wav2vec2 is accepted as a synonym)\n"
     "  --weights PATH   checkpoint folder or file (--hubert PATH is a synonym)\n"
     "  --audio AUDIO    input audio file\n"
     "  --out FILE       output .npy, shape (frames, channels)\n"
     "  --layer K        1-based transformer layer; negative counts from the end (default -1, the last)\n"
     "  --dtype D        fp32 (default), bf16 (matmuls and convolutions in bfloat16) or int8 (the\n"
     "                   linear layers as dynamically quantised int8 GEMMs); both CPU only\n"
     "  --device D       auto | cpu | cuda | cuda:N (default auto: CUDA when available)\n"
     "  --window S       long audio runs in overlapping windows of S seconds (default 20)\n"
     "  --overlap S      cross-faded overlap between windows in seconds (default 2)\n"
     "  --quiet          print nothing on success\n"
     "\n"
     "example:\n"
     "  parley-cli features --encoder hubert --weights ~/.local/share/parley/hubert/hubert-large-ll60k \\\n"
     "      --audio speech.wav --layer -1 --out speech_hubert.npy",
     runFeatures}};

}  // namespace
}  // namespace parley::cli
