#include "engine/AnimationEngine.h"

#include <QFileInfo>
#include <algorithm>
#include <cmath>
#include <map>

#include "common/CoreJob.h"
#include "engine/RegionalGains.h"
#include "engine/StyleMixing.h"
#include "parley/base/Error.h"
#include "parley/base/MeshFaces.h"
#include "parley/base/MeshIO.h"
#include "parley/hubert/WeightsLocation.h"
#include "parley/model/Animator.h"
#include "parley/model/SilenceGate.h"

namespace parley::widgets {

using parley::model::Animator;
using parley::model::AudioFeatures;
using parley::model::StyleStats;

// What the passes currently have, so each redoes only what changed.
struct AnimationEngine::Worker {
    EngineInputs have;
    int hubertGeneration = 0;
    bool first = true;
    std::shared_ptr<Animator> animator;
    std::shared_ptr<parley::Mesh> templ;
    std::shared_ptr<parley::AudioClip> audio;
    std::shared_ptr<AudioFeatures> features;
    bool featuresPending = false;  // the last audio encode was cancelled: encode again
    std::shared_ptr<std::vector<float>> magnitudes;
    std::map<QString, StyleStats> styles;  // by clip id, for the current model
};

AnimationEngine::AnimationEngine(QObject* parent)
    : QObject(parent), job_(new CoreJob(this)), worker_(std::make_unique<Worker>()) {
    clock_.start();
    connect(job_, &CoreJob::progressChanged, this, &AnimationEngine::progressChanged);
    // A pass that ends without being superseded leaves nothing to do. It reports its own
    // failures as it goes; failed() here is only what escaped it.
    connect(job_, &CoreJob::finished, this, &AnimationEngine::goIdle);
    connect(job_, &CoreJob::failed, this, [this](const QString& message) {
        emit failed(message);
        goIdle();
    });
}

AnimationEngine::~AnimationEngine() {
    stopping_ = true;
    delete job_;  // cancels and waits: the pass uses this object's members
}

void AnimationEngine::reportFailure(const QString& message) {
    job_->deliver([this, message] { emit failed(message); });
}

void AnimationEngine::setInputs(const EngineInputs& inputs) {
    bool supersede;
    {
        QMutexLocker lock(&mutex_);
        // Another audio file or model makes a running encode worthless.
        supersede = inputs.audio != wanted_.audio || inputs.checkpoint != wanted_.checkpoint;
        wanted_ = inputs;
        if (requestedAtNs_ < 0) requestedAtNs_ = clock_.nsecsElapsed();
    }
    schedule(supersede);
}

#define PARLEY_ENGINE_SETTER(Name, field, Type)     \
    void AnimationEngine::Name(const Type& value) { \
        EngineInputs in;                            \
        {                                           \
            QMutexLocker lock(&mutex_);             \
            in = wanted_;                           \
        }                                           \
        in.field = value;                           \
        setInputs(in);                              \
    }
PARLEY_ENGINE_SETTER(setCheckpoint, checkpoint, QString)
PARLEY_ENGINE_SETTER(setTemplate, templ, QString)
PARLEY_ENGINE_SETTER(setAudio, audio, QString)
PARLEY_ENGINE_SETTER(setStyleMix, styleMix, QVector<StyleEntry>)
PARLEY_ENGINE_SETTER(setRegions, regions, QVector<RegionAdjustment>)
#undef PARLEY_ENGINE_SETTER

void AnimationEngine::setHubertWeights(const QString& path) {
    {
        QMutexLocker lock(&mutex_);
        if (path == hubertWeights_) return;
        hubertWeights_ = path;
        ++hubertGeneration_;
        if (requestedAtNs_ < 0) requestedAtNs_ = clock_.nsecsElapsed();
    }
    schedule(true);
}

void AnimationEngine::schedule(bool supersede) {
    {
        QMutexLocker lock(&mutex_);
        if (scheduled_ && !supersede) return;
        scheduled_ = true;
    }
    if (!busy_) {
        busy_ = true;
        emit busyChanged(true);
    }
    job_->supersede([this](const parley::Progress& progress) -> CoreJob::Delivery {
        run(progress);
        return {};  // everything went out as deliveries on the way
    });
}

void AnimationEngine::goIdle() {
    busy_ = false;
    emit busyChanged(false);
    emit idle();
}

bool AnimationEngine::waitForIdle(int timeoutMs) { return job_->wait(timeoutMs); }

void AnimationEngine::run(const parley::Progress& progress) {
    Worker& w = *worker_;
    try {
        for (;;) {
            EngineInputs in;
            qint64 requestedAt;
            QString hubertWeights;
            int hubertGeneration;
            {
                QMutexLocker lock(&mutex_);
                progress.checkCancelled();  // superseded: the pass that replaces it reads wanted_
                if (!w.first && hubertGeneration_ == w.hubertGeneration && wanted_.checkpoint == w.have.checkpoint &&
                    wanted_.templ == w.have.templ && wanted_.audio == w.have.audio &&
                    wanted_.styleMix == w.have.styleMix && wanted_.regions == w.have.regions && !w.featuresPending) {
                    scheduled_ = false;
                    requestedAtNs_ = -1;
                    return;
                }
                if (stopping_) {
                    scheduled_ = false;
                    return;
                }
                in = wanted_;
                hubertWeights = hubertWeights_;
                hubertGeneration = hubertGeneration_;
                requestedAt = requestedAtNs_;
                requestedAtNs_ = -1;  // requests from now on are timed from their own moment
            }
            const bool needModel =
                w.first || in.checkpoint != w.have.checkpoint || hubertGeneration != w.hubertGeneration;
            w.hubertGeneration = hubertGeneration;
            const bool needTemplate = needModel || in.templ != w.have.templ;
            const bool needAudio = needModel || in.audio != w.have.audio || w.featuresPending;
            w.first = false;
            if (needModel) loadModel(in, hubertWeights, progress);
            if (needTemplate) loadTemplate(in);
            if (needAudio && !loadAudio(in, progress)) {
                w.have = in;
                throw parley::Cancelled();  // a newer request superseded this one
            }
            decode(in, requestedAt);
            w.have = in;
        }
    } catch (const parley::Cancelled&) {
        throw;  // superseded: scheduled_ belongs to the pass that replaces this one
    } catch (...) {
        QMutexLocker lock(&mutex_);
        scheduled_ = false;
        throw;
    }
}

void AnimationEngine::loadModel(const EngineInputs& in, const QString& hubertWeights,
                                const parley::Progress& progress) {
    Worker& w = *worker_;
    w.animator.reset();
    w.magnitudes.reset();
    w.features.reset();
    w.styles.clear();
    if (!in.checkpoint.isEmpty()) {
        try {
            progress.report(0.0, "Loading model " + QFileInfo(in.checkpoint).fileName().toStdString());
            w.animator = std::make_shared<Animator>(in.checkpoint.toStdString(), hubertWeights.toStdString());
            w.magnitudes = std::make_shared<std::vector<float>>(w.animator->elementMagnitudes());
        } catch (const parley::hubert::WeightsNotFound& e) {  // the checkpoint wants HuBERT
            const QString msg = QString::fromUtf8(e.what());
            job_->deliver([this, msg, checkpoint = in.checkpoint] {
                emit failed(msg);
                emit hubertWeightsMissing(checkpoint, msg);
            });
        } catch (const std::exception& e) {
            reportFailure(QString::fromUtf8(e.what()));
        }
    }
    std::shared_ptr<const Animator> a = w.animator;
    std::shared_ptr<const std::vector<float>> m = w.magnitudes;
    job_->deliver([this, a, m] {
        animator_ = a;
        magnitudes_ = m;
        emit modelChanged();
    });
}

void AnimationEngine::loadTemplate(const EngineInputs& in) {
    Worker& w = *worker_;
    w.templ.reset();
    try {
        if (!in.templ.isEmpty()) w.templ = std::make_shared<parley::Mesh>(parley::readMesh(in.templ.toStdString()));
        else if (w.animator) w.templ = std::make_shared<parley::Mesh>(w.animator->defaultTemplate());
        else if (fallback_) w.templ = std::make_shared<parley::Mesh>(fallback_());
        // A checkpoint may carry the template's positions only, or faces that cannot be drawn:
        // then the fallback (procedural) head lends its faces when it has the same vertex count,
        // else nothing is drawn.
        if (w.templ && w.templ->faceCount() > 0 && !parley::hasDrawableFaces(*w.templ)) {
            reportFailure(
                tr("%1: the template's faces are unusable; drawing the procedural head's faces").arg(in.checkpoint));
            parley::clearFaces(*w.templ);
        }
        if (w.templ && w.templ->faceCount() == 0 && fallback_) parley::borrowFaces(*w.templ, fallback_());
        if (w.templ && w.animator) w.animator->checkTopology(*w.templ);
    } catch (const std::exception& e) {
        reportFailure(QString::fromUtf8(e.what()));
    }
    std::shared_ptr<const parley::Mesh> t = w.templ;
    job_->deliver([this, t] {
        template_ = t;
        emit templateChanged();
    });
}

bool AnimationEngine::loadAudio(const EngineInputs& in, const parley::Progress& progress) {
    Worker& w = *worker_;
    if (in.audio != w.have.audio || !w.audio) {
        w.audio.reset();
        if (!in.audio.isEmpty()) {
            try {
                progress.report(0.0, "Reading " + QFileInfo(in.audio).fileName().toStdString());
                w.audio = std::make_shared<parley::AudioClip>(parley::loadAudio(in.audio.toStdString()));
            } catch (const std::exception& e) {
                reportFailure(QString::fromUtf8(e.what()));
            }
        }
        std::shared_ptr<const parley::AudioClip> a = w.audio;
        job_->deliver([this, a] {
            audio_ = a;
            emit audioChanged();
        });
    }
    w.features.reset();
    w.featuresPending = false;
    if (w.animator && w.audio) {
        try {
            w.features = std::make_shared<AudioFeatures>(w.animator->encodeAudio(*w.audio, progress.sub(0.0, 0.95)));
        } catch (const parley::Cancelled&) {
            w.featuresPending = true;
            return false;
        } catch (const std::exception& e) {
            reportFailure(QString::fromUtf8(e.what()));
        }
    }
    return true;
}

// Cheap, done for every change.
void AnimationEngine::decode(const EngineInputs& in, qint64 requestedAt) {
    Worker& w = *worker_;
    std::shared_ptr<const parley::VertexSequence> result;
    std::shared_ptr<const DecodeInputs> inputs;
    if (w.animator && w.features && w.templ) {
        try {
            const std::size_t n = w.animator->info().vertexCount;
            auto lookup = [&](const StyleEntry& e) {
                auto it = w.styles.find(e.id);
                if (it != w.styles.end()) return it->second;
                StyleStats s = w.animator->styleOf(loadStyleClip(e, n));
                w.styles.emplace(e.id, s);
                return s;
            };
            std::vector<parley::model::WeightedStyle> styles;
            for (const StyleEntry& e : in.styleMix) {
                if (!(e.weight > 0)) continue;
                try {
                    styles.push_back({lookup(e), float(e.weight)});
                } catch (const std::exception& ex) {
                    reportFailure(QString::fromUtf8(ex.what()));
                }
            }
            const StyleStats style = styles.empty() ? w.animator->neutralStyle() : Animator::mix(styles);
            std::vector<float> gains;
            if (!in.regions.isEmpty() && w.magnitudes)
                gains = elementGainsFor(in.regions, *w.magnitudes, w.animator->info().channels, n);
            auto decoded =
                std::make_shared<parley::VertexSequence>(w.animator->decode(*w.features, style, *w.templ, gains));
            // A broken checkpoint shows as non-finite vertices: say so rather than draw nothing.
            const auto bad =
                std::count_if(decoded->data.begin(), decoded->data.end(), [](float v) { return !std::isfinite(v); });
            if (bad > 0)
                throw parley::Error(in.checkpoint.toStdString(),
                                    "the model produced " + std::to_string(bad) + " non-finite vertex coordinates");
            // The mouth rests where the audio is silent, as animate() does (SilenceGate.h).
            if (w.audio) parley::model::restInSilence(*decoded, *w.templ, *w.audio);
            result = decoded;
            inputs = std::make_shared<const DecodeInputs>(
                DecodeInputs{w.animator, w.features, w.audio, w.templ, style, gains});
        } catch (const std::exception& e) {
            reportFailure(QString::fromUtf8(e.what()));
        }
    }
    const double latency = requestedAt >= 0 ? (clock_.nsecsElapsed() - requestedAt) / 1e6 : 0.0;
    job_->deliver([this, result, inputs, latency] {
        animation_ = result;
        decodeInputs_ = inputs;
        lastLatencyMs_ = latency;
        emit animationChanged(latency);
    });
}

}  // namespace parley::widgets
