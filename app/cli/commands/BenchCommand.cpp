// parley-cli bench: seconds of compute per second of 30 fps animation on this CPU, against the
// paper's 0.007 s on an RTX 3090, plus training speed.
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>

#include "CommandRegistry.h"
#include "DeviceOption.h"
#include "LocalRanks.h"
#include <nlohmann/json.hpp>

#include "parley/base/Error.h"
#include "parley/hubert/Precision.h"
#include "parley/model/Benchmark.h"
#include "parley/model/Device.h"
#include "parley/model/Distributed.h"

namespace {

constexpr double kPaperSecondsPerSecond = 0.007;  // RTX 3090, the paper's figure

using parley::model::DataParallelBenchResult;

// A rank's result, as rank 0 hands it to the --nproc process: "name value" lines.
void writeReport(const std::string& path, const DataParallelBenchResult& r) {
    std::ofstream out(path);
    out.precision(17);
    out << "world " << r.worldSize << "\nthreads " << r.threads << "\nsteps_per_second " << r.stepsPerSecond
        << "\nsamples_per_second " << r.samplesPerSecond << "\nstep " << r.stepSeconds << "\nbusy "
        << r.allReduceBusySeconds << "\nexposed " << r.allReduceExposedSeconds << "\ncollectives "
        << r.stepCollectiveSeconds << "\nbuckets " << r.buckets << "\nmegabytes " << r.gradientMegabytes << "\n";
    if (!out) throw parley::Error(path, "cannot write the benchmark report");
}

// The Python twin (../shared/bench/pytorch_twin.py) with the same preset, clip, mesh, threads
// and training steps, in this process's environment (so the same OpenMP wait policy); its
// one JSON line parsed. Throws naming the script when it cannot run, says nothing usable or
// runs past `timeoutSeconds` (coreutils' timeout ends it: TERM, then KILL 10 s later).
nlohmann::json runTwin(const std::string& python, const std::string& script, const parley::model::BenchOptions& o,
                       double timeoutSeconds) {
    if (!std::filesystem::is_regular_file(script)) throw parley::Error(script, "no such twin script");
    auto quote = [](const std::string& text) {
        std::string q = "'";
        for (char c : text) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
        return q + "'";
    };
    char limit[32];
    std::snprintf(limit, sizeof limit, "%.3f", timeoutSeconds);
    const std::string command = "timeout -k 10 " + std::string(limit) + " " + quote(python) + " " + quote(script) +
                                " --json --preset " + quote(o.preset) + " --seconds " + std::to_string(o.seconds) +
                                " --vertices " + std::to_string(o.vertices) + " --train-steps " +
                                std::to_string(o.trainSteps) +
                                (o.threads > 0 ? " --threads " + std::to_string(o.threads) : std::string()) + " 2>&1";
    FILE* pipe = ::popen(command.c_str(), "r");
    if (!pipe) throw parley::Error(script, "cannot start " + python);
    std::string output;
    char chunk[4096];
    while (std::size_t n = std::fread(chunk, 1, sizeof chunk, pipe)) output.append(chunk, n);
    const int status = ::pclose(pipe);
    if (WIFEXITED(status) && (WEXITSTATUS(status) == 124 || WEXITSTATUS(status) == 137))
        throw parley::Error(script, "the twin did not finish within " + std::string(limit) +
                                        " s (--twin-timeout) and was stopped");
    std::size_t start = output.rfind("\n{");
    start = start == std::string::npos ? (output.rfind('{', 0) == 0 ? 0 : std::string::npos) : start + 1;
    nlohmann::json j;
    if (status == 0 && start != std::string::npos) j = nlohmann::json::parse(output.substr(start), nullptr, false);
    if (status != 0 || j.is_discarded() || !j.contains("decoder_per_second") || !j.contains("train_steps_per_second"))
        throw parley::Error(script, "the twin failed (exit " + std::to_string(status) +
                                        "): " + output.substr(output.size() > 400 ? output.size() - 400 : 0));
    return j;
}

DataParallelBenchResult readReport(const std::string& path) {
    std::ifstream in(path);
    if (!in) throw parley::Error(path, "rank 0 wrote no benchmark report");
    DataParallelBenchResult r;
    std::string key;
    double value;
    while (in >> key >> value) {
        if (key == "world") r.worldSize = int(value);
        else if (key == "threads") r.threads = int(value);
        else if (key == "steps_per_second") r.stepsPerSecond = value;
        else if (key == "samples_per_second") r.samplesPerSecond = value;
        else if (key == "step") r.stepSeconds = value;
        else if (key == "busy") r.allReduceBusySeconds = value;
        else if (key == "exposed") r.allReduceExposedSeconds = value;
        else if (key == "collectives") r.stepCollectiveSeconds = value;
        else if (key == "buckets") r.buckets = long(value);
        else if (key == "megabytes") r.gradientMegabytes = value;
    }
    return r;
}

// bench --nproc N: one process with every core, then N ranks sharing them, on the same preset.
void benchDataParallel(const parley::model::BenchOptions& o, int nproc) {
    const DataParallelBenchResult one = parley::model::benchmarkDataParallel(o, {});
    const std::string report =
        (std::filesystem::temp_directory_path() / ("parley-bench-" + std::to_string(::getpid()) + ".txt")).string();
    std::vector<std::string> rankArgs{"--preset",      o.preset,
                                      "--train-steps", std::to_string(o.trainSteps),
                                      "--vertices",    std::to_string(o.vertices),
                                      "--device",      o.device,
                                      "--report",      report};
    if (o.threads > 0) rankArgs.insert(rankArgs.end(), {"--threads", std::to_string(o.threads)});
    parley::cli::runLocalRanks("bench", rankArgs, nproc);
    const DataParallelBenchResult n = readReport(report);
    std::filesystem::remove(report);
    // On the CPU the ideal scales with the compute threads (N ranks of T/N threads: the single
    // process's throughput; N ranks of T threads on N x T cores: N times it); with a device per
    // rank it is N times the single process's.
    const bool cpu = parley::model::resolveDevice(o.device) == "cpu";
    const double ideal = one.samplesPerSecond * (cpu ? double(nproc * n.threads) / one.threads : double(nproc));
    char buf[1400];
    std::snprintf(buf, sizeof buf,
                  "preset %s, data-parallel training (c10d: Gloo, Reducer buckets, synchronised BatchNorm):\n"
                  "  1 process  x %d threads: %.2f steps/s, %.1f samples/s (batch %d)\n"
                  "  %d processes x %d threads: %.2f steps/s, %.1f samples/s (batch %d per rank, %d global)\n"
                  "  scaling efficiency: %.0f%% (%.1f of %.1f ideal samples/s; %s)\n"
                  "  gradient all-reduce: %.2f ms per step (%.1f%% of a %.1f ms step; %ld buckets, %.2f MB),\n"
                  "                       %.2f ms of it after backward ended (not hidden)\n"
                  "  step collectives (BatchNorm statistics, loss, stop flag): %.2f ms per step (%.1f%%)\n",
                  o.preset.c_str(), one.threads, one.stepsPerSecond, one.samplesPerSecond, one.batchPerRank, nproc,
                  n.threads, n.stepsPerSecond, n.samplesPerSecond, one.batchPerRank, one.batchPerRank * nproc,
                  100 * n.samplesPerSecond / ideal, n.samplesPerSecond, ideal,
                  cpu ? "CPU: the ideal is 1 process's throughput per compute thread, times the ranks' threads"
                      : "one device per rank: the ideal is N x 1 process's throughput",
                  1e3 * n.allReduceBusySeconds, 100 * n.allReduceBusySeconds / n.stepSeconds, 1e3 * n.stepSeconds,
                  n.buckets, n.gradientMegabytes, 1e3 * n.allReduceExposedSeconds, 1e3 * n.stepCollectiveSeconds,
                  100 * n.stepCollectiveSeconds / n.stepSeconds);
    std::cout << buf << std::flush;
}

int runBench(parley::cli::Arguments& args) {
    auto presets = args.repeated("preset");
    parley::model::BenchOptions o;
    o.seconds = args.positive("seconds", 10.0);
    o.vertices = std::size_t(args.atLeast("vertices", 5023, 1));
    o.threads = args.threads();
    o.trainSteps = int(args.atLeast("train-steps", 4, 1));
    o.device = parley::cli::deviceOption(args);
    const long nproc = args.atLeast("nproc", 1, 1);
    const auto report = args.option("report");  // a rank of --nproc: where rank 0 writes its result
    const auto twin = args.option("twin");
    const std::string python = args.option("python", "/usr/bin/python3");
    const double twinTimeout = args.positive("twin-timeout", 1800.0);
    const auto distributed = parley::model::distributedFromEnvironment();
    args.finish();
    if (presets.empty()) presets = {"default", "paper"};
    if (o.seconds <= 0.5) throw parley::Error("--seconds must be above 0.5");
    if (distributed.active()) {
        if (presets.size() != 1) throw parley::Error("a rank of bench runs one --preset");
        o.preset = presets.front();
        o.threads = parley::cli::threadsForRank(o.threads);
        const auto r = parley::model::benchmarkDataParallel(o, distributed);
        if (distributed.rank == 0 && report) writeReport(*report, r);
        else if (distributed.rank == 0)
            std::cout << "rank 0 of " << r.worldSize << ": " << r.stepsPerSecond << " steps/s, all-reduce "
                      << 1e3 * r.allReduceBusySeconds << " ms per step\n";
        return 0;
    }
    if (nproc > 1) {
        std::cout << "CPU: " << parley::model::cpuModel() << "\n";
        for (const auto& preset : presets) {
            o.preset = preset;
            benchDataParallel(o, int(nproc));
        }
        return 0;
    }

    std::cout << "CPU: " << parley::model::cpuModel()
              << (parley::hubert::cpuHasNativeBf16()
                      ? ""
                      : " (no bf16 instructions: the bf16 figures are libtorch's emulation)")
              << "\n";
    for (const auto& preset : presets) {
        o.preset = preset;
        const auto r = parley::model::benchmark(o);
        char buf[1024];
        std::snprintf(
            buf, sizeof buf,
            "preset %s: %s, %d threads, %zu vertices, %ld parameters, %.1f s clip\n"
            "  decoder alone: %.5f s per second of 30 fps animation (%.2fx the paper's 0.007 s on an RTX 3090: %s)\n"
            "  decoder bf16:  %.5f s per second (%.2fx fp32's speed; largest difference %.2g of the largest motion)\n"
            "  end to end:    %.5f s per second (audio encoder + decoder; %.2fx the paper's figure; bf16 %.5f)\n"
            "  training:      %.2f steps/s (batch %d x %ld frames); bf16 %.2f steps/s (%.2fx fp32); loss through\n"
            "                 the vertices (--vertex-loss) %.2f steps/s (the motion form is %.2fx faster)\n",
            preset.c_str(), r.device.c_str(), r.threads, r.vertices, r.parameters, r.seconds, r.decoderPerSecond,
            r.decoderPerSecond / kPaperSecondsPerSecond,
            r.decoderPerSecond < kPaperSecondsPerSecond ? "faster" : "slower", r.decoderBf16PerSecond,
            r.decoderPerSecond / std::max(1e-12, r.decoderBf16PerSecond), r.bf16RelativeError, r.endToEndPerSecond,
            r.endToEndPerSecond / kPaperSecondsPerSecond, r.endToEndBf16PerSecond, r.trainStepsPerSecond, r.batch,
            r.cropFrames, r.trainBf16StepsPerSecond, r.trainBf16StepsPerSecond / std::max(1e-12, r.trainStepsPerSecond),
            r.trainVertexLossStepsPerSecond, r.trainStepsPerSecond / std::max(1e-12, r.trainVertexLossStepsPerSecond));
        std::cout << buf << std::flush;
        if (!twin) continue;
        const auto t = runTwin(python, *twin, o, twinTimeout);
        const double dec = t["decoder_per_second"].get<double>(), all = t["end_to_end_per_second"].get<double>(),
                     train = t["train_steps_per_second"].get<double>();
        const char* policy = std::getenv("OMP_WAIT_POLICY");
        std::snprintf(buf, sizeof buf,
                      "  python twin:   decoder %.5f, end to end %.5f s per second, training %.2f steps/s "
                      "(same threads, OMP_WAIT_POLICY=%s)\n"
                      "  parley/twin:   decoder %.2fx, end to end %.2fx, training %.2fx faster (bf16 training %.2fx "
                      "the twin's fp32)\n",
                      dec, all, train, policy ? policy : "unset", dec / std::max(1e-12, r.decoderPerSecond),
                      all / std::max(1e-12, r.endToEndPerSecond), r.trainStepsPerSecond / std::max(1e-12, train),
                      r.trainBf16StepsPerSecond / std::max(1e-12, train));
        std::cout << buf << std::flush;
    }
    return 0;
}

const parley::cli::RegisterCommand reg{
    {"bench", "measure inference and training speed of the network on this CPU",
     "usage: parley-cli bench [--preset default|paper ...] [--seconds S] [options]\n"
     "\n"
     "Times a randomly initialised network of each preset (default: both default and paper) on a\n"
     "synthetic clip of S seconds (default 10), best of repeated runs after a warm-up: compute seconds per second of "
     "30 fps animation for the\n"
     "decoder alone (modulation, residual decoder and the W^T output layer, from audio features) and end\n"
     "to end (16 kHz audio to vertices with the mel encoder), and training steps per second at the\n"
     "preset's batch size. Ratios are against the paper's 0.007 s per second on an RTX 3090\n"
     "(below 1 = faster). The thread count and the CPU model are printed.\n"
     "\n"
     "options:\n"
     "  --preset NAME      default | paper | tiny (repeatable)\n"
     "  --seconds S        clip length (default 10)\n"
     "  --vertices N       mesh size (default 5023, FLAME/VOCASET)\n"
     "  --train-steps K    timed training steps (default 4)\n"
     "  --threads N        compute threads (default: all cores)\n"
     "  --device D         auto | cpu | cuda | cuda:N (default auto)\n"
     "  --twin FILE        also run Python's twin of the network (../shared/bench/pytorch_twin.py)\n"
     "                     with the same settings after each preset and print Parley's speed-ups\n"
     "  --python EXE       the Python that runs it (default /usr/bin/python3, Debian's python3-torch)\n"
     "  --twin-timeout S   stop a twin that runs longer than S seconds, as an error (default 1800)\n"
     "  --nproc N          data-parallel training speed: 1 process, then N ranks on this machine\n"
     "                     (c10d Gloo): steps/s, scaling efficiency, the all-reduce's share of a step\n",
     runBench}};

}  // namespace
