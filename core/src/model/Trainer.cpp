// parley::model::train: the paper's training loop (Adam, cropped batches, target-clip style
// reference, L1 on W) with validation, a JSON-lines log and checkpoints that resume exactly.
#include "parley/model/Trainer.h"

#include <chrono>
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <numeric>
#include <random>
#include <sstream>
#include <thread>

#include <nlohmann/json.hpp>

#include "model/Checkpoint.h"
#include "model/FaceModel.h"
#include "model/Loss.h"
#include "model/Regions.h"
#include "model/StyleStatistics.h"
#include "model/TrainingSet.h"
#include "parley/base/AtomicFile.h"
#include "parley/base/Dataset.h"
#include "parley/base/Error.h"
#include "parley/base/HeapTuning.h"
#include "parley/base/MeshIO.h"
#include "parley/base/Metrics.h"
#include "parley/hubert/WeightsLocation.h"

namespace parley::model {

namespace fs = std::filesystem;

bool configUsesHubert(const std::string& nameOrFile) { return ModelConfig::resolve(nameOrFile).encoder == "hubert"; }

int setComputeThreads(int threads) {
    keepTensorBlocksOnHeap();
    const int hardware = std::max(1, int(std::thread::hardware_concurrency()));
    // More threads than the hardware only adds contention (and 100000 hangs creating them).
    const int n = threads > 0 ? std::min(threads, hardware) : hardware;
    torch::set_num_threads(n);
    return n;
}

std::string runCheckpointPath(const std::string& runDir) { return (fs::path(runDir) / "checkpoint.parleymodel").string(); }

void exportCheckpoint(const std::string& from, const std::string& to, bool fp16, const std::string& templatePath) {
    CheckpointMeta meta;
    FaceModel model = loadModel(from, &meta);
    if (!templatePath.empty()) {
        Mesh templ = readMesh(templatePath);
        if (int64_t(templ.vertexCount()) != meta.vertexCount)
            throw Error(templatePath, "has " + std::to_string(templ.vertexCount()) + " vertices, the checkpoint " +
                                          std::to_string(meta.vertexCount));
        meta.topology = topologyFingerprint(templ);
        meta.templ = std::move(templ);
    }
    saveCheckpoint(to, {&meta, model.get(), nullptr, nullptr, fp16});
}

namespace {

std::string formatDuration(double seconds) {
    const long s = long(std::max(0.0, seconds));
    std::ostringstream o;
    if (s >= 3600) o << s / 3600 << "h";
    if (s >= 60) o << (s / 60) % 60 << "m";
    o << s % 60 << "s";
    return o.str();
}

class TrainingRun {
public:
    TrainingRun(const TrainOptions& o, const TrainEvents& ev, const Progress& p) : opt_(o), events_(ev), progress_(p) {}

    std::string run() {
        threads_ = setComputeThreads(opt_.threads);
        const std::string ckpt = runCheckpointPath(opt_.runDir);
        std::unique_ptr<CheckpointReader> reader;
        if (opt_.resume && fs::exists(ckpt)) reader = std::make_unique<CheckpointReader>(ckpt);
        else if (opt_.resume) throw Error(ckpt, "cannot resume: no checkpoint in the run directory");

        config_ = reader ? reader->meta().config : ModelConfig::resolve(opt_.config);
        if (!reader) {
            if (opt_.noComposite) config_.composite = false;
            if (opt_.noRegional) config_.beta = 0.0;
            if (!opt_.augment.empty()) config_.augment = AugmentationSettings::preset(opt_.augment);
            // The copies are drawn from the run's seed; the checkpoint's config keeps it, so a
            // resume rebuilds them exactly.
            if (config_.augment.enabled()) config_.augment.seed = opt_.seed;
        }
        if (opt_.epochs >= 0) config_.epochs = int(opt_.epochs);
        // Missing HuBERT weights fail here, with the download instructions, before any data is read
        // or a run folder is made; the model is then built from the folder found.
        const std::string hubertWeights =
            config_.encoder == "hubert"
                ? hubert::resolveWeights(opt_.hubertWeights.empty() ? std::nullopt : std::optional(opt_.hubertWeights))
                : opt_.hubertWeights;
        fs::create_directories(opt_.runDir);

        data_ = std::make_unique<Dataset>(Dataset::open(opt_.dataDir));
        if (events_.onWarning)
            for (const std::string& w : data_->warnings()) events_.onWarning(opt_.dataDir + ": " + w);
        torch::manual_seed(opt_.seed);
        rng_.seed(opt_.seed);
        norm_ = reader ? reader->meta().normalisation
                       : TrainingSet::statistics(*data_, Split::Train, progress_.sub(0.0, 0.02));
        if (reader && std::size_t(reader->meta().vertexCount) != data_->vertexCount())
            throw Error(opt_.dataDir, "the dataset has " + std::to_string(data_->vertexCount()) +
                                          " vertices but the checkpoint to resume has " +
                                          std::to_string(reader->meta().vertexCount));
        model_ = FaceModel(config_, int64_t(data_->vertexCount()), hubertWeights);
        optimizer_ = std::make_unique<torch::optim::Adam>(
            model_->parameters(), torch::optim::AdamOptions(config_.lr).weight_decay(0.0));

        // Only the training split is augmented: validation measures the clean clips.
        train_ = std::make_unique<TrainingSet>(*data_, Split::Train, model_->audioEncoder(), norm_,
                                               progress_.sub(0.02, 0.08), 0, config_.augment);
        if (train_->clips().empty()) throw Error(opt_.dataDir, "no usable training clips");
        val_ = std::make_unique<TrainingSet>(*data_, Split::Val, model_->audioEncoder(), norm_,
                                             progress_.sub(0.08, 0.1), 24);
        regions_ = regionsOf(*data_, &regionWarning_);

        if (reader) restore(*reader);
        else writeConfig();
        reader.reset();
        return loop(ckpt);
    }

private:
    void writeConfig() {
        writeFileAtomically((fs::path(opt_.runDir) / "config.json").string(), config_.toJson().dump(2) + "\n");
    }

    void restore(CheckpointReader& reader) {
        reader.loadModel(*model_);
        TrainingState state;
        reader.loadTraining(*optimizer_, state);
        std::istringstream in(state.rng);
        in >> rng_;
        if (state.torchRng.defined()) {
            at::Generator generator = torch::globalContext().defaultGenerator(torch::kCPU);  // shares the global one
            generator.set_state(state.torchRng);
        }
        permutation_ = state.permutation;
        position_ = state.position;
        epoch_ = reader.meta().epoch;
        step_ = reader.meta().step;
    }

    long stepsPerEpoch() const { return long((train_->clips().size() + config_.batch - 1) / config_.batch); }
    long totalSteps() const {
        long t = stepsPerEpoch() * config_.epochs;
        return opt_.maxSteps >= 0 ? std::min(t, opt_.maxSteps) : t;
    }
    // The schedule is a function of the step over the whole preset (not of --steps), so a run cut
    // short follows the same curve as the full one and a resumed run continues it exactly.
    void setLearningRate() {
        double lr = config_.lr;
        if (config_.lrSchedule == "cosine") {
            const double progress = std::min(1.0, double(step_) / std::max(1L, stepsPerEpoch() * config_.epochs));
            lr *= config_.lrFinal + (1 - config_.lrFinal) * 0.5 * (1 + std::cos(M_PI * progress));
        }
        for (auto& group : optimizer_->param_groups()) static_cast<torch::optim::AdamOptions&>(group.options()).lr(lr);
        last_.lr = lr;
    }
    bool finished() const { return epoch_ >= config_.epochs || (opt_.maxSteps >= 0 && step_ >= opt_.maxSteps); }

    std::string loop(const std::string& ckpt) {
        model_->train();
        const auto started = std::chrono::steady_clock::now();
        const long startStep = step_;
        while (!finished()) {
            if (progress_.cancelled()) break;
            if (permutation_.empty()) {
                permutation_.resize(train_->clips().size());
                for (std::size_t i = 0; i < permutation_.size(); ++i) permutation_[i] = int64_t(i);
                std::shuffle(permutation_.begin(), permutation_.end(), rng_);
                position_ = 0;
            }
            if (config_.encoder == "hubert") model_->audioEncoder().setFrozen(epoch_ < config_.hubertFreezeEpochs);
            trainStep();
            if (position_ >= int64_t(permutation_.size())) {
                ++epoch_;
                permutation_.clear();
                position_ = 0;
            }
            const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
            const double rate = (step_ - startStep) / std::max(elapsed, 1e-9);
            std::ostringstream msg;
            msg.precision(4);
            // The epoch in progress, 1-based (epoch_ counts the completed ones).
            msg << "epoch " << std::min<long>(epoch_ + 1, config_.epochs) << "/" << config_.epochs << " step " << step_ << "/" << totalSteps() << " loss "
                << last_.total << " (rec " << last_.reconstruction << ", l1 " << last_.l1 << ") " << rate
                << " steps/s ETA " << formatDuration((totalSteps() - step_) / std::max(rate, 1e-9));
            progress_.report(0.1 + 0.9 * double(step_) / std::max(1L, totalSteps()), msg.str());
            if (step_ % config_.validationInterval == 0) {
                validate();
                save(ckpt);
            }
            if (opt_.keepEvery > 0 && step_ % opt_.keepEvery == 0) {
                if (step_ % config_.validationInterval != 0) save(ckpt);
                const auto snapshot = fs::path(opt_.runDir) / ("checkpoint-step" + std::to_string(step_) + ".parleymodel");
                exportCheckpoint(ckpt, snapshot.string(), false);
            }
        }
        if (!val_->clips().empty() && step_ % config_.validationInterval != 0) validate();
        save(ckpt);
        if (!opt_.shipPath.empty()) exportCheckpoint(ckpt, opt_.shipPath, true);
        return ckpt;
    }

    struct Batch {
        torch::Tensor input, target, style, templ;
        int64_t length = 0;
    };

    // A clip as one step sees it: the clip itself or, with augmentation, one of its copies (the
    // clean clip is one of the copies + 1 choices). The RNG is only drawn from when there are
    // copies, so a run without augmentation draws exactly what it drew before they existed.
    struct ClipView {
        const torch::Tensor* input;
        const torch::Tensor* vertices;   // the clean clip's motion
        const ClipVariant* variant;      // null for the clean clip
        int64_t frames;
        torch::Tensor motion(int64_t start, int64_t length) const {
            return variant ? variant->motion(*vertices, start, length) : vertices->narrow(0, start, length);
        }
    };
    ClipView viewOf(std::size_t i, std::mt19937_64& rng) const {
        const PreparedClip& c = train_->clips()[i];
        if (!c.variants.empty()) {
            const auto k = std::uniform_int_distribution<std::size_t>(0, c.variants.size())(rng);
            if (k > 0) return {&c.variants[k - 1].input, &c.vertices, &c.variants[k - 1], c.variants[k - 1].frames};
        }
        return {&c.input, &c.vertices, nullptr, c.frames};
    }

    // Every sample is cropped to the shortest clip of the batch (random start from `rng`).
    Batch makeBatch(const std::vector<std::size_t>& batch, std::mt19937_64& rng) {
        const auto& clips = train_->clips();
        std::vector<ClipView> views;
        for (auto i : batch) views.push_back(viewOf(i, rng));
        int64_t length = views[0].frames;
        for (const auto& v : views) length = std::min(length, v.frames);
        if (config_.maxCropFrames > 0) length = std::min<int64_t>(length, config_.maxCropFrames);
        std::vector<std::size_t> styleClips(batch);
        if (opt_.styleReference == "same-speaker") {
            for (auto& s : styleClips) {
                const auto& same = train_->clipsOf(clips[s].ref.subject);
                std::vector<std::size_t> others;
                for (auto j : same)
                    if (j != s) others.push_back(j);
                if (!others.empty()) s = others[std::uniform_int_distribution<std::size_t>(0, others.size() - 1)(rng)];
            }
        }
        int64_t styleLength = length;
        for (auto s : styleClips) styleLength = std::min(styleLength, clips[s].frames);

        const double fps = data_->fps();
        std::vector<torch::Tensor> inputs, targets, styles, templates;
        for (std::size_t b = 0; b < batch.size(); ++b) {
            const auto& c = clips[batch[b]];
            const ClipView& view = views[b];
            const int64_t start = std::uniform_int_distribution<int64_t>(0, view.frames - length)(rng);
            targets.push_back(view.motion(start, length));
            inputs.push_back(cropInput(model_->audioEncoder(), *view.input, start / fps, length / fps));
            templates.push_back(train_->templateOf(c.ref.subject));
            if (styleClips[b] == batch[b]) {
                styles.push_back(targets.back());
            } else {
                const auto& sc = clips[styleClips[b]];
                const int64_t s0 = std::uniform_int_distribution<int64_t>(0, sc.frames - styleLength)(rng);
                styles.push_back(sc.vertices.narrow(0, s0, styleLength));
            }
        }
        // With target-clip styles of equal length the stacks line up; other clips were cropped to styleLength.
        for (auto& s : styles) s = s.narrow(0, 0, std::min<int64_t>(s.size(0), styleLength));
        return {torch::stack(inputs), torch::stack(targets), torch::stack(styles), torch::stack(templates), length};
    }

    // BatchNorm's running statistics, left as they are, follow the last ten or so batches of 8
    // (momentum 0.1), so validation and every checkpoint would jump with whichever crops came
    // last. Before the model is used for evaluation they are re-estimated as a plain average
    // over a fixed set of training batches (no gradients, an own RNG: training is unchanged and
    // a resumed run stays exact).
    void recalibrateBatchNorm() {
        if (calibratedAt_ == step_) return;
        calibratedAt_ = step_;
        std::vector<torch::nn::BatchNorm1dImpl*> norms;
        for (const auto& m : model_->modules(false))
            if (auto* bn = dynamic_cast<torch::nn::BatchNorm1dImpl*>(m.get())) norms.push_back(bn);
        if (norms.empty() || train_->clips().empty()) return;
        std::mt19937_64 rng(0x5eed);
        std::vector<std::size_t> order(train_->clips().size());
        std::iota(order.begin(), order.end(), 0);
        std::shuffle(order.begin(), order.end(), rng);
        const std::size_t batches = std::min<std::size_t>(32, (order.size() + config_.batch - 1) / config_.batch);
        std::vector<c10::optional<double>> momenta;
        for (auto* bn : norms) {
            momenta.push_back(bn->options.momentum());
            bn->options.momentum(c10::nullopt);  // cumulative average
            bn->reset_running_stats();
        }
        torch::NoGradGuard guard;
        for (std::size_t b = 0; b < batches; ++b) {
            std::vector<std::size_t> batch;
            for (std::size_t i = b * config_.batch; i < std::min(order.size(), (b + 1) * config_.batch); ++i)
                batch.push_back(order[i]);
            const Batch x = makeBatch(batch, rng);
            model_->forward(x.input, x.length, x.style, x.templ);
        }
        for (std::size_t i = 0; i < norms.size(); ++i) norms[i]->options.momentum(momenta[i]);
    }

    void trainStep() {
        std::vector<std::size_t> indices;
        while (int(indices.size()) < config_.batch && position_ < int64_t(permutation_.size()))
            indices.push_back(std::size_t(permutation_[std::size_t(position_++)]));
        const Batch batch = makeBatch(indices, rng_);
        const int64_t length = batch.length;
        const auto &input = batch.input, &target = batch.target, &style = batch.style, &templ = batch.templ;

        setLearningRate();
        optimizer_->zero_grad();
        auto pred = model_->forward(input, length, style, templ);
        const Loss loss = trainingLoss(*model_, pred, target);
        loss.total.backward();
        optimizer_->step();
        if (config_.l1Proximal > 0 && config_.beta > 0) {
            torch::NoGradGuard guard;
            const auto& W = model_->embedding();
            W.copy_(W.sign() * (W.abs() - last_.lr * config_.l1Proximal).clamp_min(0.0));
        }
        ++step_;

        last_.step = step_;
        last_.epoch = epoch_ + double(position_) / std::max<std::size_t>(1, permutation_.size());
        last_.reconstruction = loss.reconstruction.item<double>();
        last_.l1 = loss.l1.item<double>();
        last_.total = loss.total.item<double>();
        if (events_.onLoss) events_.onLoss(last_);
        appendLog({{"type", "loss"}, {"step", step_}, {"epoch", last_.epoch}, {"total", last_.total},
                   {"rec", last_.reconstruction}, {"l1", last_.l1}, {"lr", last_.lr}});
    }

    void validate() {
        if (val_->clips().empty()) return;
        recalibrateBatchNorm();
        torch::NoGradGuard guard;
        model_->eval();
        MetricAccumulator metrics(regions_);
        double loss = 0;
        for (const auto& c : val_->clips()) {
            const auto& templ = val_->templateOf(c.ref.subject);
            auto pred = model_->forward(c.input.unsqueeze(0), c.frames, c.vertices.unsqueeze(0), templ.unsqueeze(0))[0];
            loss += (pred - c.vertices).pow(2).sum(1).mean().item<double>();
            metrics.add(toSequence(norm_.invert(pred)), toSequence(norm_.invert(c.vertices)),
                        data_->templateOf(c.ref.subject).positions);
        }
        model_->train();
        const MetricRow r = metrics.result();
        ValidationPoint v;
        v.step = step_;
        v.epoch = last_.epoch;
        v.lipMax = r.lipMax;
        v.lipMean = r.lipMean;
        v.upperMean = r.upperMean;
        v.faceMean = r.faceMean;
        v.loss = loss / double(val_->clips().size());
        if (events_.onValidation) events_.onValidation(v);
        appendLog({{"type", "val"}, {"step", step_}, {"epoch", v.epoch}, {"rec", v.loss}, {"lip_max", r.lipMax},
                   {"lip_mean", r.lipMean}, {"upper_mean", r.upperMean}, {"face_mean", r.faceMean},
                   {"fdtw", r.fdtw}, {"lve", r.lve}, {"fdd", r.fdd}});
    }

    VertexSequence toSequence(const torch::Tensor& frames) const {
        auto c = frames.contiguous();
        VertexSequence s(std::size_t(c.size(0)), std::size_t(c.size(1) / 3), data_->fps());
        std::copy(c.data_ptr<float>(), c.data_ptr<float>() + c.numel(), s.data.begin());
        return s;
    }

    void save(const std::string& path) {
        recalibrateBatchNorm();
        CheckpointMeta meta;
        meta.config = config_;
        meta.epoch = epoch_;
        meta.step = step_;
        meta.normalisation = norm_;
        meta.vertexCount = int64_t(data_->vertexCount());
        const std::string& first = train_->clips().front().ref.subject;
        meta.templ = data_->templateOf(first);
        meta.topology = topologyFingerprint(meta.templ);
        meta.fps = data_->fps();
        meta.dataset = fs::absolute(opt_.dataDir).string();
        std::tie(meta.neutralSigma, meta.neutralMu) = neutralStyle(*model_, *train_);
        TrainingState state;
        std::ostringstream rng;
        rng << rng_;
        state.rng = rng.str();
        state.torchRng = torch::globalContext().defaultGenerator(torch::kCPU).get_state();
        state.permutation = permutation_;
        state.position = position_;
        saveCheckpoint(path, {&meta, model_.get(), optimizer_.get(), &state, false});
        if (events_.onCheckpoint) events_.onCheckpoint(path);
    }

    void appendLog(const nlohmann::json& line) {
        if (!log_.is_open()) {
            const auto path = (fs::path(opt_.runDir) / "log.jsonl").string();
            log_.open(path, std::ios::app);
            if (!log_) throw Error(path, "cannot append to the training log");
            if (!regionWarning_.empty()) log_ << nlohmann::json{{"type", "note"}, {"message", regionWarning_}}.dump() << "\n";
            log_ << nlohmann::json{{"type", "start"}, {"step", step_}, {"threads", threads_},
                                   {"config", config_.toJson()}}.dump() << "\n";
        }
        log_ << line.dump() << "\n";
        log_.flush();
    }

    const TrainOptions& opt_;
    const TrainEvents& events_;
    const Progress& progress_;
    ModelConfig config_;
    std::unique_ptr<Dataset> data_;
    Normalisation norm_;
    FaceModel model_{nullptr};
    std::unique_ptr<torch::optim::Adam> optimizer_;
    std::unique_ptr<TrainingSet> train_, val_;
    RegionSet regions_;
    std::string regionWarning_;
    std::mt19937_64 rng_;
    std::vector<int64_t> permutation_;
    int64_t position_ = 0;
    long epoch_ = 0, step_ = 0, calibratedAt_ = -1;
    int threads_ = 1;
    LossPoint last_;
    std::ofstream log_;
};

}  // namespace

std::string train(const TrainOptions& options, const TrainEvents& events, const Progress& progress) {
    if (options.dataDir.empty()) throw Error("train: no dataset folder given");
    if (options.runDir.empty()) throw Error("train: no run folder given");
    if (options.styleReference != "target" && options.styleReference != "same-speaker")
        throw Error("train: style reference must be 'target' or 'same-speaker', not '" + options.styleReference + "'");
    TrainingRun run(options, events, progress);
    return run.run();
}

}  // namespace parley::model
