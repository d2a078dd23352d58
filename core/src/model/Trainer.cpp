// parley::model::train: the paper's training loop (Adam, cropped batches, target-clip style
// reference, L1 on W) with validation, a JSON-lines log and checkpoints that resume exactly.
#include "parley/model/Trainer.h"
#include "parley/model/BlasThreads.h"
#include "parley/model/TrainingRecords.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <numeric>
#include <optional>
#include <random>
#include <sstream>
#include <thread>

#include <nlohmann/json.hpp>

#include "model/BatchMaker.h"
#include "model/Checkpoint.h"
#include "model/FaceModel.h"
#include "model/LipContact.h"
#include "model/LocalityShrinkage.h"
#include "model/Loss.h"
#include "model/Regions.h"
#include "model/StyleStatistics.h"
#include "model/TrainingSet.h"
#include "model/distributed/DataParallel.h"
#include "model/distributed/RankShare.h"
#include "parley/base/AtomicFile.h"
#include "parley/base/Dataset.h"
#include "parley/base/Error.h"
#include "parley/base/HeapTuning.h"
#include "parley/base/MeshIO.h"
#include "parley/base/Metrics.h"
#include "parley/hubert/WeightsLocation.h"
#include "parley/model/Device.h"
#include "parley/speech/CorpusPhones.h"
#include "parley/speech/LipGeometry.h"
#include "parley/speech/PhoneClass.h"

namespace parley::model {

namespace fs = std::filesystem;

bool configUsesHubert(const std::string& nameOrFile) { return ModelConfig::resolve(nameOrFile).encoder == "hubert"; }

int setComputeThreads(int threads) {
    keepTensorBlocksOnHeap();
    const int hardware = std::max(1, int(std::thread::hardware_concurrency()));
    // More threads than the hardware only adds contention (and 100000 hangs creating them).
    const int n = threads > 0 ? std::min(threads, hardware) : hardware;
    torch::set_num_threads(n);
    setBlasThreads(n);
    return n;
}

std::string runCheckpointPath(const std::string& runDir) {
    return (fs::path(runDir) / "checkpoint.parleymodel").string();
}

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

// Adam's moments to the parameters' device: a checkpoint's tensors are read onto the CPU (so one
// written on a GPU opens anywhere) and the optimizer state comes back there.
void moveOptimizerState(torch::optim::Adam& optimizer, const torch::Device& device) {
    if (device.is_cpu()) return;
    for (auto& entry : optimizer.state()) {
        auto& s = static_cast<torch::optim::AdamParamState&>(*entry.second);
        s.exp_avg(s.exp_avg().to(device));
        s.exp_avg_sq(s.exp_avg_sq().to(device));
        if (s.max_exp_avg_sq().defined()) s.max_exp_avg_sq(s.max_exp_avg_sq().to(device));
    }
}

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
        device_ = torch::Device(resolveDevice(opt_.device, opt_.distributed.localRank));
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
        // Per rank, as in PyTorch: N ranks train on global batches of N x batch.
        if (opt_.batch > 0) config_.batch = int(opt_.batch);
        // Missing HuBERT weights fail here, with the download instructions, before any data is read
        // or a run folder is made; the model is then built from the folder found.
        const std::string hubertWeights =
            config_.encoder == "hubert"
                ? hubert::resolveWeights(opt_.hubertWeights.empty() ? std::nullopt : std::optional(opt_.hubertWeights))
                : opt_.hubertWeights;
        // The ranks meet before the data is read: a wrong address or port fails fast.
        if (opt_.distributed.active()) {
            dp_ = std::make_unique<DataParallel>(opt_.distributed, opt_.syncBatchNorm, device_.is_cuda());
            hosts_ = dp_->communicator().hosts();
        }
        if (isRoot()) fs::create_directories(opt_.runDir);

        data_ = std::make_unique<Dataset>(Dataset::open(opt_.dataDir));
        if (events_.onWarning && isRoot())
            for (const std::string& w : data_->warnings()) events_.onWarning(opt_.dataDir + ": " + w);
        if (config_.lipContact > 0) checkLipContactPairs(reader ? ckpt : opt_.config);
        torch::manual_seed(opt_.seed);
        rng_.seed(opt_.seed);
        norm_ = reader ? reader->meta().normalisation
                       : TrainingSet::statistics(*data_, Split::Train, progress_.sub(0.0, 0.02));
        if (reader && std::size_t(reader->meta().vertexCount) != data_->vertexCount())
            throw Error(opt_.dataDir, "the dataset has " + std::to_string(data_->vertexCount()) +
                                          " vertices but the checkpoint to resume has " +
                                          std::to_string(reader->meta().vertexCount));
        model_ = FaceModel(config_, int64_t(data_->vertexCount()), hubertWeights);
        model_->setFps(data_->fps());
        model_->to(device_);
        if (opt_.precision == hubert::Precision::Int8)
            throw Error("int8 is an inference precision (HuBERT's linear layers); train in fp32 or bf16");
        if (opt_.precision == hubert::Precision::BFloat16 && !device_.is_cpu())
            throw Error("bf16 training runs under CPU autocast; on " + device_.str() + " train in fp32");
        model_->setReducedPrecision(opt_.precision == hubert::Precision::BFloat16);
        optimizer_ = std::make_unique<torch::optim::Adam>(model_->parameters(),
                                                          torch::optim::AdamOptions(config_.lr).weight_decay(0.0));

        // Only the training split is augmented: validation measures the clean clips.
        train_ = std::make_unique<TrainingSet>(*data_, Split::Train, model_->audioEncoder(), norm_,
                                               progress_.sub(0.02, 0.08), 0, config_.augment);
        if (train_->clips().empty()) throw Error(opt_.dataDir, "no usable training clips");
        val_ = std::make_unique<TrainingSet>(*data_, Split::Val, model_->audioEncoder(), norm_,
                                             progress_.sub(0.08, 0.1), 24);
        regions_ = regionsOf(*data_, &regionWarning_);
        if (config_.localityStrength > 0)
            locality_ = std::make_unique<LocalityShrinkage>(train_->meanTemplate(), config_.localityRadius);
        if (config_.lipContact > 0) setUpLipContact();
        batches_ = std::make_unique<BatchMaker>(*train_, model_->audioEncoder(), config_.maxCropFrames,
                                                opt_.styleReference == "same-speaker", data_->fps(), config_.augment);

        if (reader) restore(*reader);
        else if (isRoot()) writeConfig();
        reader.reset();
        // Rank 0's weights everywhere: one random initialisation, or the checkpoint as it read it.
        if (dp_) dp_->broadcast(*model_);
        return loop(ckpt);
    }

private:
    bool isRoot() const { return !dp_ || dp_->rank() == 0; }
    int worldSize() const { return dp_ ? dp_->size() : 1; }
    std::size_t globalBatch() const { return std::size_t(config_.batch) * std::size_t(worldSize()); }

    // Pairs named in the config are checked against the dataset's vertex count before any clip is
    // read, and refused against the file they came from (the config, or the checkpoint resumed).
    void checkLipContactPairs(const std::string& source) const {
        if (config_.lipContactPairs.empty()) return;
        const std::vector<LipPair> pairs(config_.lipContactPairs.begin(), config_.lipContactPairs.end());
        try {
            checkLipPairs(pairs, data_->vertexCount());
        } catch (const Error& e) {
            throw Error(source, std::string(e.what()) + " of the dataset " + opt_.dataDir);
        }
    }

    // The lip contact term needs the corpus' phone timings and the topology's lip pairs; a
    // dataset without either trains without it and says so (VOCASET-style data has no timings).
    void setUpLipContact() {
        auto skip = [&](const std::string& why) {
            contactNote_ = "lip contact term off: " + why;
            if (events_.onWarning && isRoot()) events_.onWarning(opt_.dataDir + ": " + contactNote_);
        };
        std::vector<LipPair> pairs(config_.lipContactPairs.begin(), config_.lipContactPairs.end());
        if (pairs.empty()) {
            // The lip geometry already knows the procedural head's vertex count; the head is built once.
            if (data_->vertexCount() != speech::proceduralHeadLipGeometry().vertexCount)
                return skip("the dataset's topology is not the procedural head's; name its lips in lip_contact_pairs");
            pairs = proceduralHeadLipPairs();
        }
        std::map<std::string, speech::CorpusClipPhones> phones;
        try {
            phones = speech::readCorpusPhones(opt_.dataDir);
        } catch (const Error& e) {
            return skip(std::string("no phone timings (") + e.what() + ")");
        }
        contact_ =
            std::make_unique<LipContact>(config_.lipContact, pairs, data_->vertexCount(), config_.lipContactElsewhere);
        auto spansOf = [&](const ClipRef& ref) {
            std::vector<std::pair<double, double>> spans;
            const auto it = phones.find(ref.subject + "_" + ref.sentence);
            if (it == phones.end()) return spans;
            for (const auto& p : it->second.phones)
                if (speech::phoneClassOf(p.phone) == speech::PhoneClass::Bilabial) spans.emplace_back(p.start, p.end);
            return spans;
        };
        train_->markContactFrames(spansOf, data_->fps());
    }

    void writeConfig() {
        writeFileAtomically((fs::path(opt_.runDir) / "config.json").string(), config_.toJson().dump(2) + "\n");
    }

    void restore(CheckpointReader& reader) {
        reader.loadModel(*model_);
        TrainingState state;
        reader.loadTraining(*optimizer_, state);
        moveOptimizerState(*optimizer_, device_);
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

    long stepsPerEpoch() const { return long((train_->clips().size() + globalBatch() - 1) / globalBatch()); }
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
            // With several ranks every one stops after the same step, whichever was asked to.
            if (dp_ ? dp_->anyStop(progress_.cancelled()) : progress_.cancelled()) break;
            if (permutation_.empty()) {
                permutation_.resize(train_->clips().size());
                for (std::size_t i = 0; i < permutation_.size(); ++i) permutation_[i] = int64_t(i);
                std::shuffle(permutation_.begin(), permutation_.end(), rng_);
                position_ = 0;
            }
            if (config_.encoder == "hubert") model_->audioEncoder().setFrozen(epoch_ < config_.hubertFreezeEpochs);
            timeStep();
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
            msg << "epoch " << std::min<long>(epoch_ + 1, config_.epochs) << "/" << config_.epochs << " step " << step_
                << "/" << totalSteps() << " loss " << last_.total << " (rec " << last_.reconstruction << ", l1 "
                << last_.l1;
            if (contact_) msg << ", contact " << last_.contact;
            msg << ") " << rate << " steps/s ETA " << formatDuration((totalSteps() - step_) / std::max(rate, 1e-9));
            progress_.report(0.1 + 0.9 * double(step_) / std::max(1L, totalSteps()), msg.str());
            if (step_ % config_.validationInterval == 0) {
                validate();
                save(ckpt);
            }
            if (opt_.keepEvery > 0 && step_ % opt_.keepEvery == 0) {
                if (step_ % config_.validationInterval != 0) save(ckpt);
                const auto snapshot =
                    fs::path(opt_.runDir) / ("checkpoint-step" + std::to_string(step_) + ".parleymodel");
                if (isRoot()) exportCheckpoint(ckpt, snapshot.string(), false);
            }
        }
        if (!val_->clips().empty() && step_ % config_.validationInterval != 0) validate();
        save(ckpt);
        // Stopped early: the checkpoint is written (resume continues from it), then the cancel
        // is reported the one way core reports it.
        if (!finished()) throw Cancelled();
        if (!opt_.shipPath.empty() && isRoot()) exportCheckpoint(ckpt, opt_.shipPath, true);
        return ckpt;
    }

    // This rank's share of a planned global batch, on the device. A rank whose share is empty
    // (a last batch smaller than the world) still runs the step on a stand-in sample of weight 0:
    // every rank must join every collective.
    struct Share {
        Batch batch;
        double weight = 1;  // the share's fraction of the global batch
        bool hasSamples = true;
        std::size_t samples = 0;  // this rank's clips (0 for the stand-in)
    };
    Share shareOf(const BatchMaker::Plan& plan) const {
        const std::size_t n = plan.samples.size();
        auto [begin, end] = dp_ ? rankShare(n, dp_->size(), dp_->rank()) : std::pair<std::size_t, std::size_t>{0, n};
        const bool hasSamples = end > begin;
        if (!hasSamples) std::tie(begin, end) = std::pair<std::size_t, std::size_t>{0, 1};
        return {batches_->build(plan, begin, end).to(device_), hasSamples ? double(end - begin) / double(n) : 0.0,
                hasSamples, hasSamples ? end - begin : 0};
    }
    std::optional<SyncBatchNormScope> batchNormScope(bool hasSamples) {
        return dp_ ? dp_->batchNormScope(hasSamples) : std::optional<SyncBatchNormScope>();
    }

    // BatchNorm's running statistics, left as they are, follow the last ten or so batches of 8
    // (momentum 0.1), so validation and every checkpoint would jump with whichever crops came
    // last. Before the model is used for evaluation they are re-estimated as a plain average
    // over a fixed set of training batches (no gradients, an own RNG: training is unchanged and
    // a resumed run stays exact). With several ranks the batches are global ones, shared out and
    // normalised over all ranks, so every rank (and a single process of the global batch size)
    // ends with the same statistics.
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
        const std::size_t global = globalBatch();
        const std::size_t batches = std::min<std::size_t>(32, (order.size() + global - 1) / global);
        std::vector<c10::optional<double>> momenta;
        for (auto* bn : norms) {
            momenta.push_back(bn->options.momentum());
            bn->options.momentum(c10::nullopt);  // cumulative average
            bn->reset_running_stats();
        }
        torch::NoGradGuard guard;
        for (std::size_t b = 0; b < batches; ++b) {
            std::vector<std::size_t> batch;
            for (std::size_t i = b * global; i < std::min(order.size(), (b + 1) * global); ++i)
                batch.push_back(order[i]);
            const Share s = shareOf(batches_->plan(batch, rng));
            const auto scope = batchNormScope(s.hasSamples);
            model_->forward(s.batch.input, s.batch.length, s.batch.style, s.batch.templ);
        }
        for (std::size_t i = 0; i < norms.size(); ++i) norms[i]->options.momentum(momenta[i]);
    }

    // One step, timed for the ranks' throughput; every kRankThroughputInterval steps the ranks
    // swap their paces (a collective: every rank reaches the same step) and rank 0 reports them.
    void timeStep() {
        const double blockedBefore = dp_ ? dp_->communicator().blockingSeconds() : 0;
        const auto started = std::chrono::steady_clock::now();
        pace_.samples += double(trainStep());
        pace_.seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
        if (dp_) pace_.blocked += dp_->communicator().blockingSeconds() - blockedBefore;
        pace_.steps += 1;
        if (step_ % kRankThroughputInterval != 0) return;
        const double s = std::max(pace_.seconds, 1e-9);
        const std::vector<double> mine{pace_.steps / s, pace_.samples / s, pace_.blocked / s};
        pace_ = {};
        const auto all = dp_ ? dp_->gather(mine) : std::vector<std::vector<double>>{mine};
        if (!isRoot()) return;
        RankThroughput t;
        t.step = step_;
        for (const auto& r : all) t.ranks.push_back({r[0], r[1], r[2]});
        if (events_.onRankThroughput) events_.onRankThroughput(t);
        appendLog(rankThroughputRecord(t));
    }

    // Returns this rank's number of clips in the step.
    std::size_t trainStep() {
        std::vector<std::size_t> indices;
        while (indices.size() < globalBatch() && position_ < int64_t(permutation_.size()))
            indices.push_back(std::size_t(permutation_[std::size_t(position_++)]));
        const Share share = shareOf(batches_->plan(indices, rng_));
        const Batch& batch = share.batch;

        setLearningRate();
        optimizer_->zero_grad();
        Loss loss;
        {
            const auto scope = batchNormScope(share.hasSamples);
            GradientReducer* reducer = dp_ ? &dp_->reducer(*model_, !config_.composite) : nullptr;
            if (reducer) reducer->beforeForward();
            const auto motion = model_->forwardMotion(batch.input, batch.length, batch.style, batch.templ);
            const LipContact* contact = contact_.get();
            loss = opt_.vertexSpaceLoss
                       ? trainingLoss(*model_, model_->toVertices(motion, batch.templ), batch.target, contact,
                                      batch.contact)
                       : trainingLossOfMotion(*model_, motion, batch.templ, batch.target, contact, batch.contact);
            if (reducer) {
                // Each rank's loss weighted by its share, summed by the reducer: the global batch's
                // mean loss and gradient, even for uneven shares.
                const auto weighted = loss.total * share.weight;
                reducer->beforeBackward(weighted);
                try {
                    weighted.backward();
                } catch (const DistributedError&) {
                    throw;
                } catch (const std::exception& e) {
                    throw dp_->communicator().failure("all-reducing the gradients", e);
                }
                reducer->afterBackward();
            } else {
                loss.total.backward();
            }
        }
        optimizer_->step();
        if (config_.l1Proximal > 0 && config_.beta > 0) {
            torch::NoGradGuard guard;
            const auto& W = model_->embedding();
            W.copy_(W.sign() * (W.abs() - last_.lr * config_.l1Proximal).clamp_min(0.0));
        }
        if (locality_) {
            const double done = double(step_) / double(std::max(1L, totalSteps()));
            const double ramp = config_.localityRamp > 0 ? std::min(1.0, done / config_.localityRamp) : 1.0;
            locality_->apply(model_->embedding(), last_.lr * config_.localityStrength * ramp);
        }
        ++step_;

        last_.step = step_;
        last_.epoch = epoch_ + double(position_) / std::max<std::size_t>(1, permutation_.size());
        last_.reconstruction = loss.reconstruction.item<double>();
        last_.l1 = loss.l1.item<double>();
        last_.total = loss.total.item<double>();
        last_.contact = loss.contact.item<double>();
        if (dp_) {
            const auto w = share.weight;
            const auto global = dp_->sum({last_.reconstruction * w, last_.l1 * w, last_.total * w, last_.contact * w});
            std::tie(last_.reconstruction, last_.l1, last_.total, last_.contact) =
                std::tie(global[0], global[1], global[2], global[3]);
        }
        if (events_.onLoss && isRoot()) events_.onLoss(last_);
        appendLog(lossRecord(last_));
        return share.samples;
    }

    void validate() {
        if (val_->clips().empty()) return;
        recalibrateBatchNorm();
        // Eval mode has no collectives: rank 0 validates alone, the others wait at the next step.
        if (!isRoot()) return;
        torch::NoGradGuard guard;
        model_->eval();
        MetricAccumulator metrics(regions_);
        double loss = 0;
        for (const auto& c : val_->clips()) {
            const auto& templ = val_->templateOf(c.ref.subject);
            auto pred = model_
                            ->forward(c.input.unsqueeze(0).to(device_), c.frames, c.vertices.unsqueeze(0).to(device_),
                                      templ.unsqueeze(0).to(device_))[0]
                            .to(torch::kCPU);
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
        v.fdtw = r.fdtw;
        v.lve = r.lve;
        v.fdd = r.fdd;
        v.loss = loss / double(val_->clips().size());
        if (events_.onValidation) events_.onValidation(v);
        appendLog(validationRecord(v));
    }

    VertexSequence toSequence(const torch::Tensor& frames) const {
        auto c = frames.contiguous();
        VertexSequence s(std::size_t(c.size(0)), std::size_t(c.size(1) / 3), data_->fps());
        std::copy(c.data_ptr<float>(), c.data_ptr<float>() + c.numel(), s.data.begin());
        return s;
    }

    void save(const std::string& path) {
        recalibrateBatchNorm();  // on every rank: it is a collective
        if (!isRoot()) return;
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
        if (!isRoot()) return;
        if (!log_.is_open()) {
            const auto path = (fs::path(opt_.runDir) / "log.jsonl").string();
            log_.open(path, std::ios::app);
            if (!log_) throw Error(path, "cannot append to the training log");
            for (const std::string* note : {&regionWarning_, &contactNote_})
                if (!note->empty()) log_ << nlohmann::json{{"type", "note"}, {"message", *note}}.dump() << "\n";
            nlohmann::json start{{"type", "start"},
                                 {"step", step_},
                                 {"threads", threads_},
                                 {"device", device_.str()},
                                 {"world_size", worldSize()},
                                 {"batch_per_rank", config_.batch},
                                 {"global_batch", globalBatch()},
                                 {"config", config_.toJson()}};
            if (dp_) start["hosts"] = hosts_;
            log_ << start.dump() << "\n";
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
    struct Pace {
        double steps = 0, samples = 0, seconds = 0, blocked = 0;
    } pace_;  // since the last throughput report
    std::ofstream log_;
    torch::Device device_{torch::kCPU};
    std::unique_ptr<DataParallel> dp_;
    std::vector<std::string> hosts_;  // every rank's, for the log's start record
    std::unique_ptr<BatchMaker> batches_;
    std::unique_ptr<LocalityShrinkage> locality_;  // null unless locality_strength > 0
    std::unique_ptr<LipContact> contact_;          // null unless lip_contact > 0 and the data allow it
    std::string contactNote_;                      // why the contact term is off, for the log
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
