#pragma once
// The Qt adapter around core inference. The GUI states what it wants (checkpoint, template,
// audio, style mix, regional adjustments); one pass on the GUI's job runner (CoreJob)
// reconciles: it reloads only what changed (model, template, audio features) and re-decodes from
// cached features, so a weight slider costs a decode, not an audio encode. Requests made while it
// works coalesce into the running pass; new audio, a new model or new HuBERT weights supersede it
// (its encode is cancelled and a pass starts over). Results come back as the job's deliveries and
// are published as immutable shared snapshots.
#include <QElapsedTimer>
#include <QMutex>
#include <QObject>
#include <atomic>
#include <functional>
#include <memory>

#include "document/ProjectState.h"
#include "engine/DecodeInputs.h"
#include "parley/base/Audio.h"
#include "parley/base/Mesh.h"
#include "parley/base/VertexSequence.h"

namespace parley::model {
class Animator;
}

namespace parley::widgets {

class CoreJob;

struct EngineInputs {
    QString checkpoint, templ, audio;
    QVector<StyleEntry> styleMix;
    QVector<RegionAdjustment> regions;
};

class AnimationEngine : public QObject {
    Q_OBJECT
public:
    using MeshProvider = std::function<parley::Mesh()>;

    explicit AnimationEngine(QObject* parent = nullptr);
    ~AnimationEngine() override;

    // The template when there is neither a template file nor a model (the procedural head).
    void setFallbackTemplate(MeshProvider provider) { fallback_ = std::move(provider); }

    void setInputs(const EngineInputs& inputs);
    void setCheckpoint(const QString& path);
    void setTemplate(const QString& path);
    void setAudio(const QString& path);
    void setStyleMix(const QVector<StyleEntry>& mix);
    void setRegions(const QVector<RegionAdjustment>& regions);
    // The HuBERT weights a hubert-encoder checkpoint builds its encoder from (Preferences);
    // empty = the default place. Changing them reloads the model.
    void setHubertWeights(const QString& path);

    // Snapshots, GUI thread. Any may be null.
    std::shared_ptr<const parley::model::Animator> animator() const { return animator_; }
    std::shared_ptr<const parley::Mesh> templateMesh() const { return template_; }
    std::shared_ptr<const parley::AudioClip> audio() const { return audio_; }
    std::shared_ptr<const parley::VertexSequence> animation() const { return animation_; }
    std::shared_ptr<const std::vector<float>> elementMagnitudes() const { return magnitudes_; }
    // What animation() was decoded from; null when animation() is.
    std::shared_ptr<const DecodeInputs> decodeInputs() const { return decodeInputs_; }
    bool isBusy() const { return busy_; }
    double lastLatencyMs() const { return lastLatencyMs_; }

    bool waitForIdle(int timeoutMs = -1);  // for tests and --screenshot

signals:
    void modelChanged();
    void templateChanged();
    void audioChanged();
    void animationChanged(double latencyMs);  // request -> new animation, milliseconds
    void busyChanged(bool busy);
    void progressChanged(double fraction, const QString& message);
    void failed(const QString& message);
    // A hubert-encoder checkpoint found no HuBERT weights; `instructions` says which files to
    // download and where (also reported through failed()).
    void hubertWeightsMissing(const QString& checkpoint, const QString& instructions);
    void idle();

private:
    struct Worker;
    // Starts a pass unless the running one will still see the request; `supersede` replaces it.
    void schedule(bool supersede);
    void goIdle();
    // The pass, on the job's thread: reconciles until what it has is what is wanted.
    void run(const parley::Progress& progress);
    void loadModel(const EngineInputs& in, const QString& hubertWeights, const parley::Progress& progress);
    void loadTemplate(const EngineInputs& in);
    bool loadAudio(const EngineInputs& in, const parley::Progress& progress);  // false: encode cancelled
    void decode(const EngineInputs& in, qint64 requestedAt);
    void reportFailure(const QString& message);  // job thread: failed() on the GUI thread

    MeshProvider fallback_;
    CoreJob* job_;
    mutable QMutex mutex_;
    EngineInputs wanted_;        // guarded by mutex_
    QString hubertWeights_;      // guarded
    int hubertGeneration_ = 0;   // guarded: bumped by setHubertWeights
    qint64 requestedAtNs_ = -1;  // guarded: the oldest unserved request
    bool scheduled_ = false;     // guarded: a pass runs or waits that will still read wanted_
    QElapsedTimer clock_;
    std::atomic<bool> stopping_{false};
    std::unique_ptr<Worker> worker_;  // touched only by the passes, one at a time

    std::shared_ptr<const parley::model::Animator> animator_;
    std::shared_ptr<const parley::Mesh> template_;
    std::shared_ptr<const parley::AudioClip> audio_;
    std::shared_ptr<const parley::VertexSequence> animation_;
    std::shared_ptr<const DecodeInputs> decodeInputs_;
    std::shared_ptr<const std::vector<float>> magnitudes_;
    bool busy_ = false;
    double lastLatencyMs_ = 0;
};

}  // namespace parley::widgets
