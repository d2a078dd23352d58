#include "parley/base/StreamResampler.h"

#include <samplerate.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <string>

#include "base/PolyphaseResampler.h"
#include "parley/base/Error.h"

namespace parley {

struct StreamResampler::State {
    std::unique_ptr<PolyphaseResampler> polyphase;  // the usual rates: whole numbers, small ratio
    SRC_STATE* src = nullptr;                       // any other
    ~State() {
        if (src) src_delete(src);
    }
};

StreamResampler::StreamResampler(double fromRate, double toRate, Quality quality)
    : state_(std::make_unique<State>()), ratio_(toRate / fromRate) {
    if (!(fromRate > 0) || !(toRate > 0) || !src_is_valid_ratio(ratio_))
        throw Error("cannot resample audio from " + std::to_string(fromRate) + " Hz to " + std::to_string(toRate) +
                    " Hz");
    // One design for both qualities: it costs little enough for the live input, and the
    // microphone then gives the model the features a file does.
    // PARLEY_RESAMPLER=libsamplerate keeps every rate on libsamplerate (the baseline of
    // `parley-cli bench-audio`, and a way to rule the converter out when a result looks wrong).
    const char* engine = std::getenv("PARLEY_RESAMPLER");
    const bool libsamplerateOnly = engine && std::string(engine) == "libsamplerate";
    if (!libsamplerateOnly && PolyphaseResampler::supports(fromRate, toRate)) {
        state_->polyphase = std::make_unique<PolyphaseResampler>(fromRate, toRate, PolyphaseResampler::Design{});
        return;
    }
    int error = 0;
    state_->src = src_new(quality == Quality::Best ? SRC_SINC_BEST_QUALITY : SRC_SINC_MEDIUM_QUALITY, 1, &error);
    if (!state_->src) throw Error(std::string("audio resampler: ") + src_strerror(error));
}

StreamResampler::~StreamResampler() = default;

namespace {

// Input goes in pieces of at most kPiece samples, so the output buffer stays small even when a
// whole file is converted in one call.
constexpr std::size_t kPiece = 1 << 15;

void run(SRC_STATE* src, double ratio, const float* in, std::size_t count, bool last, std::vector<float>& out) {
    std::vector<float> buffer(std::size_t(std::ceil(double(std::min(count, kPiece)) * ratio)) + 256);
    const float none = 0.f;
    for (;;) {
        const std::size_t take = std::min(count, kPiece);
        SRC_DATA data{};
        data.src_ratio = ratio;
        data.end_of_input = last && take == count ? 1 : 0;
        data.data_in = take ? in : &none;
        data.input_frames = long(take);
        data.data_out = buffer.data();
        data.output_frames = long(buffer.size());
        if (const int error = src_process(src, &data))
            throw Error(std::string("audio resampler: ") + src_strerror(error));
        out.insert(out.end(), buffer.begin(), buffer.begin() + data.output_frames_gen);
        in += data.input_frames_used;
        count -= std::size_t(data.input_frames_used);
        // Mid-stream: done once the input is taken. At the end: once the filter has drained.
        if (last ? count == 0 && data.output_frames_gen == 0
                 : count == 0 || (data.input_frames_used == 0 && data.output_frames_gen == 0))
            break;
    }
}

}  // namespace

void StreamResampler::process(const float* in, std::size_t count, std::vector<float>& out) {
    if (count == 0) return;
    if (state_->polyphase) return state_->polyphase->process(in, count, out);
    run(state_->src, ratio_, in, count, false, out);
}

void StreamResampler::flush(std::vector<float>& out) {
    if (state_->polyphase) return state_->polyphase->flush(out);
    run(state_->src, ratio_, nullptr, 0, true, out);
}

}  // namespace parley
