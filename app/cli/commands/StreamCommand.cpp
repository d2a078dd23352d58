// parley-cli stream: a file through the live path (LiveAnimator), chunk by chunk, as fast as
// possible or at real time, with the latency and the per-chunk compute it took.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <ctime>
#include <iomanip>
#include <iostream>
#include <thread>

#include "CommandRegistry.h"
#include "ResourcePaths.h"
#include "StyleOptions.h"
#include "parley/base/Audio.h"
#include "parley/base/Error.h"
#include "parley/base/RankPercentile.h"
#include "parley/base/SequenceStream.h"
#include "parley/model/Animator.h"
#include "parley/model/LiveAnimator.h"
#include "parley/model/Trainer.h"

namespace {

using Clock = std::chrono::steady_clock;

double cpuSeconds() {
    timespec t{};
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
    return double(t.tv_sec) + 1e-9 * double(t.tv_nsec);
}

int runStream(parley::cli::Arguments& args) {
    const std::string audioPath = args.required("audio");
    const std::string outPath = args.option("out", "");
    const std::string modelPath = args.option("model", "");
    const auto styles = args.repeated("style");
    const std::string gainsPath = args.option("gains", "");
    const double chunkMs = args.positive("chunk-ms", 20.0);
    const double lookaheadMs = args.number("lookahead-ms", 100.0);
    const bool exact = args.flag("exact");
    const bool realtime = args.flag("realtime");
    const bool clipStatistics = args.flag("clip-statistics");
    const bool compare = args.flag("compare");
    const bool keepSilenceMotion = args.flag("keep-silence-motion");
    const int threads = args.threads();
    args.finish();
    if (!(lookaheadMs >= 0 && lookaheadMs <= 60000)) throw parley::Error("--lookahead-ms must be 0 to 60000");
    if (chunkMs > 60000) throw parley::Error("--chunk-ms must be at most 60000 (a minute per push)");

    // One compute thread by default: a live stream's convolutions are a few dozen frames wide,
    // too small to share, and the rest of the machine (the GUI, the audio device) needs cores.
    parley::model::setComputeThreads(threads == 0 ? 1 : threads);
    const std::string checkpoint = modelPath.empty() ? parley::cli::defaultModelPath() : modelPath;
    // The CPU: a live stream's per-frame work is far too small to pay for a GPU round trip.
    const parley::model::Animator animator(checkpoint, {}, "cpu");
    const parley::Mesh templ = animator.defaultTemplate();
    const auto style = parley::cli::styleMix(animator, styles, templ);
    const auto gains =
        gainsPath.empty() ? parley::model::ElementGains{} : parley::cli::readGains(gainsPath, animator.info().channels);
    const parley::AudioClip audio = parley::loadAudio(audioPath);
    const auto& samples = audio.mono16k;
    const double fps = animator.info().fps;
    const auto frames = std::size_t(std::lround(double(samples.size()) / parley::kModelSampleRate * fps));
    if (frames < 1) throw parley::Error(audioPath, "audio too short to animate (under one frame)");

    parley::model::LiveOptions options;
    options.lookaheadSeconds = lookaheadMs / 1000.0;
    options.exact = exact;
    options.restInSilence = !keepSilenceMotion;
    parley::model::LiveAnimator live(animator, templ, style, options);
    live.setGains(gains);
    if (clipStatistics) live.useClipStatistics(audio, animator.encodeAudio(audio));

    std::unique_ptr<parley::SequenceStream> out;
    if (!outPath.empty())
        out = std::make_unique<parley::SequenceStream>(outPath, frames, templ.vertexCount(), fps, &templ);
    parley::VertexSequence kept(0, templ.vertexCount(), fps);

    const auto chunk = std::max<std::size_t>(1, std::size_t(std::lround(chunkMs / 1000.0 * parley::kModelSampleRate)));
    std::vector<double> compute, latency;
    Clock::time_point start, pushStart;
    double chunkEnd = 0;  // audio time (s) at the end of the chunk being pushed
    auto sink = [&](const float* rows, std::size_t first, std::size_t count) {
        const double now = std::chrono::duration<double>(Clock::now() - start).count();
        const double inPush = std::chrono::duration<double>(Clock::now() - pushStart).count();
        for (std::size_t j = first; j < first + count; ++j) {
            // From the moment the sound of frame j is made to the frame: in real time measured;
            // as fast as possible, the chunk's arrival (its end in audio time) plus the compute.
            const double spoken = double(j) / fps;
            latency.push_back(realtime ? now - spoken : chunkEnd + inPush - spoken);
        }
        if (out) out->append(rows, count);
        if (compare) {
            kept.data.insert(kept.data.end(), rows, rows + count * templ.positions.size());
            kept.frames += count;
        }
    };
    const double cpu0 = cpuSeconds();
    start = Clock::now();
    for (std::size_t at = 0; at < samples.size(); at += chunk) {
        const std::size_t n = std::min(chunk, samples.size() - at);
        chunkEnd = double(at + n) / parley::kModelSampleRate;
        if (realtime)
            std::this_thread::sleep_until(
                start + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(chunkEnd)));
        pushStart = Clock::now();
        live.push(samples.data() + at, n, sink);
        compute.push_back(std::chrono::duration<double>(Clock::now() - pushStart).count());
    }
    pushStart = Clock::now();
    live.finish(sink);
    const double wall = std::chrono::duration<double>(Clock::now() - start).count();
    const double cpu = cpuSeconds() - cpu0;
    if (out) out->commit();

    const double seconds = double(samples.size()) / parley::kModelSampleRate;
    // The end of the clip has no audio after it: its last frames come out when the stream ends,
    // not a look-ahead later, so they are left out of the latency figures.
    latency.resize(std::min(latency.size(), std::size_t(std::max(0.0, (seconds - live.lookaheadSeconds()) * fps))));
    std::cout << std::fixed << std::setprecision(1);
    std::cout << "streamed " << audioPath << ": " << live.framesOut() << " frames at " << fps << " fps from " << seconds
              << " s of audio in chunks of " << chunkMs << " ms (" << chunk << " samples), "
              << (realtime ? "at real time" : "as fast as possible") << "\n";
    std::cout << "latency " << std::lround(1000 * parley::rankPercentile(latency, 0.5))
              << " ms (median; 99th percentile " << 1000 * parley::rankPercentile(latency, 0.99) << " ms, max "
              << 1000 * parley::rankPercentile(latency, 1.0) << " ms): look-ahead " << 1000 * live.lookaheadSeconds()
              << " ms" << (exact ? " (the network's whole look-ahead)" : "") << " + up to one chunk " << chunkMs
              << " ms + compute\n";
    std::cout << std::setprecision(2) << "chunk compute: median " << 1000 * parley::rankPercentile(compute, 0.5)
              << " ms, 99th percentile " << 1000 * parley::rankPercentile(compute, 0.99) << " ms, max "
              << 1000 * parley::rankPercentile(compute, 1.0) << " ms\n";
    std::cout << std::setprecision(1) << "cpu: " << cpu << " s for " << seconds
              << " s of audio = " << 100 * cpu / seconds << "% of one core (" << (threads == 0 ? 1 : threads)
              << " compute thread" << (threads > 1 ? "s" : "") << "); wall " << wall << " s\n";
    if (compare) {
        const auto offline = animator.animate(audio, style, templ, gains);
        double maxErr = 0, sumErr = 0, maxMotion = 0;
        const std::size_t n = std::min(offline.data.size(), kept.data.size());
        for (std::size_t i = 0; i < n; ++i) {
            const double e = std::abs(double(kept.data[i]) - offline.data[i]);
            maxErr = std::max(maxErr, e);
            sumErr += e;
            maxMotion =
                std::max(maxMotion, std::abs(double(offline.data[i]) - templ.positions[i % templ.positions.size()]));
        }
        std::cout << std::scientific << std::setprecision(2) << "against offline animate: max difference " << maxErr
                  << ", mean " << sumErr / double(std::max<std::size_t>(1, n)) << " (largest offline motion "
                  << maxMotion << ")\n";
    }
    if (out) std::cout << "wrote " << outPath << "\n";
    return 0;
}

const parley::cli::RegisterCommand reg{
    {"stream", "run a file through the live (streaming) path and report its latency",
     "usage: parley-cli stream --audio FILE [--chunk-ms 20] [--out face.npy] [options]\n"
     "\n"
     "Feeds the audio to the live animator in chunks, as a microphone would, and prints the latency\n"
     "(from the sound of a frame to the frame), the compute per chunk and the CPU it used. Each frame\n"
     "is made from the audio up to its own time + the look-ahead, so the chunk size does not change\n"
     "the frames. With --exact (or a look-ahead of the network's whole receptive field) and\n"
     "--clip-statistics the frames equal `animate`'s.\n"
     "\n"
     "options:\n"
     "  --audio FILE          speech (required; any format and rate libsndfile reads)\n"
     "  --out FILE            also write the frames (.npy, .pc2, .mdd or an OBJ folder)\n"
     "  --model CKPT          checkpoint with the mel encoder (default: the bundled model)\n"
     "  --style CLIP[:W]      reference clip(s) for the talking style, as for animate\n"
     "  --gains FILE          one gain per motion element\n"
     "  --chunk-ms MS         audio per push (default 20)\n"
     "  --lookahead-ms MS     how far behind the audio frames are made (default 100; at least one frame)\n"
     "  --exact               wait for the network's whole look-ahead instead\n"
     "  --realtime            push each chunk when its audio would have arrived (default: as fast as possible)\n"
     "  --clip-statistics     use the whole file's modulation statistics and speech level (what a\n"
     "                        live stream cannot know) instead of running estimates\n"
     "  --compare             also run animate on the file and print the difference\n"
     "  --keep-silence-motion no rest pose in silence\n"
     "  --threads N           compute threads (default 1)\n",
     runStream}};

}  // namespace
