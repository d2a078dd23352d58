#include "engine/AnimationEngine.h"

#include <QCoreApplication>
#include <QFileInfo>
#include <QMetaObject>
#include <algorithm>
#include <cmath>
#include <map>

#include "engine/RegionalGains.h"
#include "parley/model/SilenceGate.h"
#include "engine/StyleMixing.h"
#include "parley/base/Error.h"
#include "parley/base/MeshIO.h"
#include "parley/hubert/WeightsLocation.h"
#include "parley/model/Animator.h"

namespace parley::widgets {

using parley::model::Animator;
using parley::model::AudioFeatures;
using parley::model::StyleStats;

// What the worker currently has, so it redoes only what changed.
struct AnimationEngine::Worker {
    EngineInputs have;
    int hubertGeneration = 0;
    bool first = true;
    std::shared_ptr<Animator> animator;
    std::shared_ptr<parley::Mesh> templ;
    std::shared_ptr<parley::AudioClip> audio;
    std::shared_ptr<AudioFeatures> features;
    bool featuresPending = false;   // the last audio encode was cancelled: encode again
    std::shared_ptr<std::vector<float>> magnitudes;
    std::map<QString, StyleStats> styles;   // by clip id, for the current model
};

AnimationEngine::AnimationEngine(QObject* parent) : QObject(parent), worker_(std::make_unique<Worker>()) {
    pool_.setMaxThreadCount(1);
    clock_.start();
}

AnimationEngine::~AnimationEngine() {
    stopping_ = true;
    cancel_ = true;
    pool_.waitForDone();
}

void AnimationEngine::post(std::function<void()> fn) {
    QMetaObject::invokeMethod(this, std::move(fn), Qt::QueuedConnection);
}

void AnimationEngine::setInputs(const EngineInputs& inputs) {
    {
        QMutexLocker lock(&mutex_);
        if (inputs.audio != wanted_.audio || inputs.checkpoint != wanted_.checkpoint) cancel_ = true;
        wanted_ = inputs;
        if (requestedAtNs_ < 0) requestedAtNs_ = clock_.nsecsElapsed();
    }
    schedule();
}

#define PARLEY_ENGINE_SETTER(Name, field, Type)            \
    void AnimationEngine::Name(const Type& value) {        \
        EngineInputs in;                                   \
        {                                                  \
            QMutexLocker lock(&mutex_);                    \
            in = wanted_;                                  \
        }                                                  \
        in.field = value;                                  \
        setInputs(in);                                     \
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
        cancel_ = true;
        if (requestedAtNs_ < 0) requestedAtNs_ = clock_.nsecsElapsed();
    }
    schedule();
}

void AnimationEngine::cancel() { cancel_ = true; }

void AnimationEngine::schedule() {
    {
        QMutexLocker lock(&mutex_);
        if (scheduled_) return;
        scheduled_ = true;
    }
    if (!busy_) {
        busy_ = true;
        emit busyChanged(true);
    }
    pool_.start([this] { run(); });
}

bool AnimationEngine::waitForIdle(int timeoutMs) {
    QElapsedTimer t;
    t.start();
    while (true) {
        if (!pool_.waitForDone(timeoutMs < 0 ? -1 : std::max<qint64>(1, timeoutMs - t.elapsed()))) return false;
        QCoreApplication::sendPostedEvents(this);   // deliver the published results
        QMutexLocker lock(&mutex_);
        if (!scheduled_) return true;
        if (timeoutMs >= 0 && t.elapsed() >= timeoutMs) return false;
    }
}

void AnimationEngine::run() {
    Worker& w = *worker_;
    for (;;) {
        EngineInputs in;
        qint64 requestedAt;
        QString hubertWeights;
        int hubertGeneration;
        {
            QMutexLocker lock(&mutex_);
            if (!w.first && hubertGeneration_ == w.hubertGeneration && wanted_.checkpoint == w.have.checkpoint && wanted_.templ == w.have.templ &&
                wanted_.audio == w.have.audio && wanted_.styleMix == w.have.styleMix && wanted_.regions == w.have.regions &&
                !w.featuresPending) {
                scheduled_ = false;
                requestedAtNs_ = -1;
                break;
            }
            if (stopping_) {
                scheduled_ = false;
                break;
            }
            in = wanted_;
            hubertWeights = hubertWeights_;
            hubertGeneration = hubertGeneration_;
            requestedAt = requestedAtNs_;
            requestedAtNs_ = -1;   // requests from now on are timed from their own moment
            cancel_ = false;
        }
        const bool needModel = w.first || in.checkpoint != w.have.checkpoint || hubertGeneration != w.hubertGeneration;
        w.hubertGeneration = hubertGeneration;
        const bool needTemplate = needModel || in.templ != w.have.templ;
        const bool needAudio = needModel || in.audio != w.have.audio || w.featuresPending;
        w.first = false;
        const parley::Progress progress(
            [this](double f, const std::string& m) {
                const QString message = QString::fromStdString(m);
                post([this, f, message] { emit progressChanged(f, message); });
            },
            &cancel_);

        if (needModel) {
            w.animator.reset();
            w.magnitudes.reset();
            w.features.reset();
            w.styles.clear();
            if (!in.checkpoint.isEmpty()) {
                try {
                    progress.report(0.0, "Loading model " + QFileInfo(in.checkpoint).fileName().toStdString());
                    w.animator = std::make_shared<Animator>(in.checkpoint.toStdString(), hubertWeights.toStdString());
                    w.magnitudes = std::make_shared<std::vector<float>>(w.animator->elementMagnitudes());
                } catch (const parley::hubert::WeightsNotFound& e) {   // the checkpoint wants HuBERT
                    const QString msg = QString::fromUtf8(e.what());
                    post([this, msg, checkpoint = in.checkpoint] {
                        emit failed(msg);
                        emit hubertWeightsMissing(checkpoint, msg);
                    });
                } catch (const std::exception& e) {
                    const QString msg = QString::fromUtf8(e.what());
                    post([this, msg] { emit failed(msg); });
                }
            }
            std::shared_ptr<const Animator> a = w.animator;
            std::shared_ptr<const std::vector<float>> m = w.magnitudes;
            post([this, a, m] {
                animator_ = a;
                magnitudes_ = m;
                emit modelChanged();
            });
        }
        if (needTemplate) {
            w.templ.reset();
            try {
                if (!in.templ.isEmpty())
                    w.templ = std::make_shared<parley::Mesh>(parley::readMesh(in.templ.toStdString()));
                else if (w.animator)
                    w.templ = std::make_shared<parley::Mesh>(w.animator->defaultTemplate());
                else if (fallback_)
                    w.templ = std::make_shared<parley::Mesh>(fallback_());
                // A checkpoint may carry the template's positions only; borrow the faces of the
                // fallback (procedural) head when it has the same vertex count, else draw nothing.
                // Faces that cannot be drawn (offsets not increasing, every index 0) count as none.
                if (w.templ && w.templ->faceCount() > 0) {
                    const auto& fs = w.templ->faceStart;
                    bool valid = fs.front() == 0 && fs.back() == w.templ->faceVertices.size();
                    for (std::size_t f = 1; valid && f < fs.size(); ++f) valid = fs[f] >= fs[f - 1] + 3;
                    valid = valid && std::any_of(w.templ->faceVertices.begin(), w.templ->faceVertices.end(), [](std::uint32_t v) { return v != 0; });
                    if (!valid) {
                        post([this, path = in.checkpoint] { emit failed(tr("%1: the template's faces are unusable; drawing the procedural head's faces").arg(path)); });
                        w.templ->faceStart.clear();
                        w.templ->faceVertices.clear();
                        w.templ->faceUvs.clear();
                        w.templ->faceGroup.clear();
                        w.templ->faceMaterial.clear();
                    }
                }
                if (w.templ && w.templ->faceCount() == 0 && fallback_) {
                    const parley::Mesh faces = fallback_();
                    if (faces.vertexCount() == w.templ->vertexCount()) {
                        w.templ->faceStart = faces.faceStart;
                        w.templ->faceVertices = faces.faceVertices;
                        w.templ->uvs = faces.uvs;
                        w.templ->faceUvs = faces.faceUvs;
                        w.templ->groupNames = faces.groupNames;
                        w.templ->faceGroup = faces.faceGroup;
                        w.templ->materialNames = faces.materialNames;
                        w.templ->faceMaterial = faces.faceMaterial;
                        w.templ->materialLibrary = faces.materialLibrary;
                    }
                }
                if (w.templ && w.animator) w.animator->checkTopology(*w.templ);
            } catch (const std::exception& e) {
                const QString msg = QString::fromUtf8(e.what());
                post([this, msg] { emit failed(msg); });
            }
            std::shared_ptr<const parley::Mesh> t = w.templ;
            post([this, t] {
                template_ = t;
                emit templateChanged();
            });
        }
        if (needAudio) {
            bool cancelled = false;
            if (in.audio != w.have.audio || !w.audio) {
                w.audio.reset();
                if (!in.audio.isEmpty()) {
                    try {
                        progress.report(0.0, "Reading " + QFileInfo(in.audio).fileName().toStdString());
                        w.audio = std::make_shared<parley::AudioClip>(parley::loadAudio(in.audio.toStdString()));
                    } catch (const std::exception& e) {
                        const QString msg = QString::fromUtf8(e.what());
                        post([this, msg] { emit failed(msg); });
                    }
                }
                std::shared_ptr<const parley::AudioClip> a = w.audio;
                post([this, a] {
                    audio_ = a;
                    emit audioChanged();
                });
            }
            w.features.reset();
            if (w.animator && w.audio) {
                try {
                    w.features = std::make_shared<AudioFeatures>(w.animator->encodeAudio(*w.audio, progress.sub(0.0, 0.95)));
                } catch (const parley::Cancelled&) {
                    cancelled = true;
                } catch (const std::exception& e) {
                    const QString msg = QString::fromUtf8(e.what());
                    post([this, msg] { emit failed(msg); });
                }
            }
            w.featuresPending = cancelled;
            if (cancelled) {   // a newer request superseded this one; start over with it
                w.have = in;
                continue;
            }
        }

        // Decode: cheap, done for every change.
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
                        const QString msg = QString::fromUtf8(ex.what());
                        post([this, msg] { emit failed(msg); });
                    }
                }
                const StyleStats style = styles.empty() ? w.animator->neutralStyle() : Animator::mix(styles);
                std::vector<float> gains;
                if (!in.regions.isEmpty() && w.magnitudes)
                    gains = elementGainsFor(in.regions, *w.magnitudes, w.animator->info().channels, n);
                auto decoded = std::make_shared<parley::VertexSequence>(w.animator->decode(*w.features, style, *w.templ, gains));
                // A broken checkpoint shows as non-finite vertices: say so rather than draw nothing.
                const auto bad = std::count_if(decoded->data.begin(), decoded->data.end(), [](float v) { return !std::isfinite(v); });
                if (bad > 0)
                    throw parley::Error(in.checkpoint.toStdString(), "the model produced " + std::to_string(bad) +
                                                                        " non-finite vertex coordinates");
                // The mouth rests where the audio is silent, as animate() does (SilenceGate.h).
                if (w.audio) parley::model::restInSilence(*decoded, *w.templ, *w.audio);
                result = decoded;
                inputs = std::make_shared<const DecodeInputs>(DecodeInputs{w.animator, w.features, w.audio, w.templ, style, gains});
            } catch (const std::exception& e) {
                const QString msg = QString::fromUtf8(e.what());
                post([this, msg] { emit failed(msg); });
            }
        }
        w.have = in;
        const double latency = requestedAt >= 0 ? (clock_.nsecsElapsed() - requestedAt) / 1e6 : 0.0;
        post([this, result, inputs, latency] {
            animation_ = result;
            decodeInputs_ = inputs;
            lastLatencyMs_ = latency;
            emit animationChanged(latency);
        });
    }
    post([this] {
        QMutexLocker lock(&mutex_);
        if (scheduled_) return;   // a new request arrived meanwhile
        lock.unlock();
        busy_ = false;
        emit busyChanged(false);
        emit idle();
    });
}

}  // namespace parley::widgets
