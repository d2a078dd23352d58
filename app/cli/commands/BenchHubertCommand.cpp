// `parley-cli bench-hubert`: seconds of compute per second of audio for the HuBERT encoder
// (fp32 and bf16) against torchaudio fp32 on the same machine in the same run.
#include <sys/wait.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <random>
#include <thread>

#include "CommandRegistry.h"
#include "parley/base/Error.h"
#include "parley/hubert/Benchmark.h"
#include "parley/hubert/Precision.h"

namespace parley::cli {
namespace {

constexpr const char* kPython = "/usr/bin/python3";

// Same shape, random weights, same clip length, thread count and repeats as ours; whole clip at
// once (torchaudio has no windowing). Prints one "seconds_per_second=X" line.
constexpr const char* kTorchaudioScript = R"PY(
import sys, time
import torch, torchaudio
seconds, threads, large, repeats = float(sys.argv[1]), int(sys.argv[2]), sys.argv[3] == "large", int(sys.argv[4])
torch.set_num_threads(threads)
torch.manual_seed(0)
model = (torchaudio.models.hubert_large() if large else torchaudio.models.hubert_base()).eval()
wave = torch.randn(1, int(seconds * 16000)) * 0.1
with torch.inference_mode():
    model.extract_features(wave[:, :16000])
    elapsed = float("inf")
    for _ in range(max(1, repeats)):  # fastest of the repeats, as for Parley's figure
        start = time.perf_counter()
        model.extract_features(wave)
        elapsed = min(elapsed, time.perf_counter() - start)
print("torch=%s torchaudio=%s threads=%d" % (torch.__version__, torchaudio.__version__, torch.get_num_threads()))
print("seconds_per_second=%.6f" % (elapsed / seconds))
)PY";

struct PythonRun {
    bool ran = false;
    double perSecond = 0.0;
    std::string output;
};

// glibc's settings that Parley makes in-process (parley/base/HeapTuning.h), as environment
// variables, for a like-for-like second torchaudio run.
constexpr const char* kHeapTuningEnv = "MALLOC_MMAP_THRESHOLD_=536870912 MALLOC_TRIM_THRESHOLD_=1073741824 ";

PythonRun runTorchaudio(double seconds, int threads, bool large, int repeats, bool heapTuned) {
    PythonRun run;
    if (!std::filesystem::exists(kPython)) {
        run.output = std::string(kPython) + " not found";
        return run;
    }
    std::random_device rd;
    const auto script =
        std::filesystem::temp_directory_path() / ("parley-bench-hubert-" + std::to_string(rd()) + ".py");
    std::ofstream(script) << kTorchaudioScript;
    const std::string command = std::string(heapTuned ? kHeapTuningEnv : "") + kPython + " '" + script.string() + "' " +
                                std::to_string(seconds) + " " + std::to_string(threads) +
                                (large ? " large " : " base ") + std::to_string(repeats) + " 2>&1";
    if (FILE* pipe = popen(command.c_str(), "r")) {
        char buffer[4096];
        std::size_t n;
        while ((n = fread(buffer, 1, sizeof buffer, pipe)) > 0) run.output.append(buffer, n);
        const int status = pclose(pipe);
        const auto at = run.output.find("seconds_per_second=");
        if (WIFEXITED(status) && WEXITSTATUS(status) == 0 && at != std::string::npos) {
            run.perSecond = std::stod(run.output.substr(at + 19));
            run.ran = true;
        }
    }
    std::filesystem::remove(script);
    return run;
}

int runBenchHubert(Arguments& args) {
    hubert::HubertBenchOptions o;
    const auto shape = args.option("shape", "large");
    o.seconds = args.positive("seconds", 10.0);
    o.repeats = int(args.atLeast("repeats", 1, 1));
    o.weights = args.option("weights", "");
    o.windowSeconds = args.positive("window", 20.0);
    o.overlapSeconds = args.number("overlap", 2.0);
    const bool skipTorchaudio = args.flag("no-torchaudio");
    o.bf16 = !args.flag("no-bf16");
    o.int8 = !args.flag("no-int8");
    args.finish();
    if (shape == "large") o.config = hubert::HubertConfig::large();
    else if (shape == "base") o.config = hubert::HubertConfig::base();
    else throw Error("--shape must be large or base");
    if (o.seconds < 1.0 || o.seconds > 600.0) throw Error("--seconds must be between 1 and 600");

    std::cout << "HuBERT-" << shape << (o.weights.empty() ? " (random weights)" : " (" + o.weights + ")") << ", "
              << o.seconds << " s of audio, " << std::thread::hardware_concurrency() << " hardware threads\n"
              << std::flush;
    const auto r = hubert::benchmarkHubert(o);
    char buf[1024];
    std::snprintf(buf, sizeof buf,
                  "parley fp32: %.3f s per second of audio (%d threads, %.1fM parameters, %.0f s windows)\n",
                  r.fp32PerSecond, r.threads, double(r.parameters) / 1e6, o.windowSeconds);
    std::cout << buf;
    if (o.bf16) {
        std::snprintf(buf, sizeof buf,
                      "parley bf16: %.3f s per second of audio (%.2fx fp32; oneDNN %s%s)\n"
                      "bf16 error vs fp32, last layer: max %.4g, mean %.4g (max |fp32| %.3g)\n",
                      r.bf16PerSecond, r.fp32PerSecond / r.bf16PerSecond, r.mkldnnBf16 ? "on" : "off",
                      hubert::cpuHasNativeBf16() ? "" : "; this CPU has no bf16 instructions: emulated",
                      r.bf16MaxAbsError, r.bf16MeanAbsError, r.fp32MaxAbs);
        std::cout << buf << "bf16 max error per layer:";
        for (double e : r.bf16LayerMaxAbsError) std::snprintf(buf, sizeof buf, " %.3g", e), std::cout << buf;
        std::cout << "\n";
    }
    if (o.int8 && r.int8PerSecond == 0.0) std::cout << "parley int8: not run (this libtorch has no oneDNN int8)\n";
    if (r.int8PerSecond > 0.0) {
        std::snprintf(buf, sizeof buf,
                      "parley int8: %.3f s per second of audio (%.2fx fp32; linear layers int8 on oneDNN)\n"
                      "int8 error vs fp32, last layer: max %.4g, mean %.4g (max |fp32| %.3g)\n",
                      r.int8PerSecond, r.fp32PerSecond / r.int8PerSecond, r.int8MaxAbsError, r.int8MeanAbsError,
                      r.fp32MaxAbs);
        std::cout << buf << "int8 max error per layer:";
        for (double e : r.int8LayerMaxAbsError) std::snprintf(buf, sizeof buf, " %.3g", e), std::cout << buf;
        std::cout << "\n";
    }
    if (skipTorchaudio) return 0;
    std::cout << "running torchaudio fp32 (" << kPython << ") on the same shape...\n" << std::flush;
    const auto ta = runTorchaudio(o.seconds, r.threads, shape == "large", o.repeats, false);
    if (!ta.ran) {
        std::cout << "torchaudio: not measured (" << kPython
                  << " with torch and torchaudio is needed): " << ta.output.substr(0, 400) << "\n";
        return 0;
    }
    const auto tuned = runTorchaudio(o.seconds, r.threads, shape == "large", o.repeats, true);
    std::snprintf(buf, sizeof buf, "torchaudio fp32: %.3f s per second of audio (default allocator)\n", ta.perSecond);
    std::cout << buf;
    if (tuned.ran) {
        std::snprintf(buf, sizeof buf,
                      "torchaudio fp32: %.3f s per second of audio (with Parley's allocator settings)\n",
                      tuned.perSecond);
        std::cout << buf;
    }
    auto ratios = [&](const char* label, double reference) {
        std::snprintf(buf, sizeof buf, "speed-up vs torchaudio (%s): fp32 %.2fx", label, reference / r.fp32PerSecond);
        std::cout << buf;
        if (o.bf16) std::snprintf(buf, sizeof buf, ", bf16 %.2fx", reference / r.bf16PerSecond), std::cout << buf;
        if (r.int8PerSecond > 0.0)
            std::snprintf(buf, sizeof buf, ", int8 %.2fx", reference / r.int8PerSecond), std::cout << buf;
        std::cout << "\n";
    };
    ratios("default allocator", ta.perSecond);
    if (tuned.ran) ratios("same allocator settings", tuned.perSecond);
    return 0;
}

const RegisterCommand reg{
    {"bench-hubert", "time the HuBERT encoder (fp32, bf16, int8) against torchaudio on this CPU",
     "usage: parley-cli bench-hubert [--shape large|base] [--seconds S] [--weights PATH] [options]\n"
     "\n"
     "Runs the HuBERT encoder with random weights of the given shape (default large: 24 layers, 1024\n"
     "channels; random weights cost what real ones do) on S seconds (default 10) of audio, all layers\n"
     "out, and prints compute seconds per second of audio for fp32, bf16 and int8 (the linear layers\n"
     "as oneDNN's dynamically quantised int8 GEMMs), the error of each against fp32 (max and mean\n"
     "absolute difference of the last layer, and the max per layer), then the same\n"
     "timing for torchaudio's fp32 model of the same shape, run by /usr/bin/python3 in this run with\n"
     "the same thread count: once as it comes, once with the glibc allocator settings Parley makes\n"
     "(parley/base/HeapTuning.h). Without python3/torchaudio it says so and prints only Parley's\n"
     "numbers.\n"
     "Threads come from the hardware (PARLEY_THREADS overrides).\n"
     "\n"
     "options:\n"
     "  --shape NAME     large (default) or base\n"
     "  --seconds S      clip length (default 10)\n"
     "  --weights PATH   time a real checkpoint instead of random weights\n"
     "  --repeats N      timed runs per precision, fastest reported (default 1)\n"
     "  --window S       window length for long audio (default 20)\n"
     "  --overlap S      window overlap (default 2)\n"
     "  --no-bf16        skip bf16\n"
     "  --no-int8        skip int8\n"
     "  --no-torchaudio  skip the torchaudio comparison",
     runBenchHubert}};

}  // namespace
}  // namespace parley::cli
