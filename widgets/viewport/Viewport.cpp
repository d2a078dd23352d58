#include "viewport/Viewport.h"

#include "viewport/FrameLabel.h"

#include <QKeyEvent>
#include <QMouseEvent>
#include <QOpenGLFunctions_3_3_Core>
#include <QOpenGLVersionFunctionsFactory>
#include <QPainter>
#include <QWheelEvent>
#include <algorithm>
#include <cmath>

#include "common/CoreJob.h"
#include "viewport/Colormap.h"
#include "viewport/MotionUnits.h"
#include "viewport/RendererKind.h"

namespace parley::widgets {
namespace {
const QColor kBackgroundTop(58, 62, 70);
const QColor kBackgroundBottom(24, 25, 29);
constexpr float kBrushPixels = 18.f;
// Playback at 8+ fps, a drag's mouse moves and a live stream's frames come closer than this.
constexpr int kMotionGapMs = 150;
constexpr int kSettleMs = 250;
int gPreferredSamples = -1;
Viewport::DetailPolicy gDetailPolicy = Viewport::DetailPolicy::Automatic;
}  // namespace

void Viewport::setPreferredSamples(int samples) { gPreferredSamples = samples; }

void Viewport::setDetailPolicy(DetailPolicy policy) { gDetailPolicy = policy; }

Viewport::Viewport(QWidget* parent) : QOpenGLWidget(parent) {
    if (gPreferredSamples >= 0) {
        QSurfaceFormat f = format();
        f.setSamples(gPreferredSamples);
        setFormat(f);
    }
    setFocusPolicy(Qt::StrongFocus);
    setMinimumSize(320, 240);
    fpsClock_.start();
    motionClock_.start();
    motionStream_.setGap(kMotionGapMs);
    settleTimer_.setSingleShot(true);
    settleTimer_.setTimerType(Qt::PreciseTimer);
    settleTimer_.setInterval(kSettleMs);
    connect(&settleTimer_, &QTimer::timeout, this, [this] {
        motionStream_.settle();
        if (drewLod_) update();  // the full mesh, now that the picture is still
    });
    lodJob_ = std::make_unique<CoreJob>();
    connect(lodJob_.get(), &CoreJob::failed, this,
            [](const QString& message) { qWarning("Parley viewport: no level of detail: %s", qPrintable(message)); });
    connect(this, &QOpenGLWidget::frameSwapped, this, [this] {
        ++fpsFrames_;
        const qint64 ms = fpsClock_.elapsed();
        if (ms >= 1000) {
            displayFps_ = fpsFrames_ * 1000.0 / double(ms);
            fpsFrames_ = 0;
            fpsClock_.restart();
            emit displayFpsChanged(displayFps_);
        }
    });
}

Viewport::~Viewport() {
    makeCurrent();
    releaseGL();
    doneCurrent();
}

void Viewport::releaseGL() {
    for (Layer* layer : {&full_, &detail_}) {
        layer->primary.reset();
        layer->secondary.reset();
    }
}

void Viewport::markStale(bool positions, bool scalars, bool colors) {
    for (Layer* layer : {&full_, &detail_}) {
        layer->positionsStale |= positions;
        layer->scalarsStale |= scalars;
        layer->colorsStale |= colors;
    }
}

void Viewport::setMotionTimings(int gapMs, int settleMs) {
    motionStream_.setGap(gapMs);
    settleTimer_.setInterval(settleMs);
}

void Viewport::noteChange() {
    motionStream_.change(motionClock_.elapsed());
    if (motionStream_.moving()) settleTimer_.start();
}

bool Viewport::waitForLevelOfDetail(int timeoutMs) { return lodJob_->wait(timeoutMs); }

// Built once per template mesh (setting the same mesh again keeps it), on the job's thread; a
// newer mesh supersedes it and the result of an older one is dropped.
void Viewport::requestLevelOfDetail() {
    const bool wanted =
        gDetailPolicy == DetailPolicy::Always || (gDetailPolicy == DetailPolicy::Automatic && softwareRenderer_);
    if (!wanted || !mesh_ || mesh_ == lodMesh_ || !LevelOfDetail::worthBuilding(*mesh_)) return;
    std::shared_ptr<const parley::Mesh> mesh = lodMesh_ = mesh_;
    lodJob_->supersede([this, mesh](const parley::Progress& progress) -> CoreJob::Delivery {
        auto lod = std::make_shared<const LevelOfDetail>(
            LevelOfDetail::build(*mesh, LevelOfDetail::kTargetVertices, progress));
        return [this, mesh, lod] {
            if (mesh != mesh_ || !lod->valid()) return;
            lod_ = lod;
            lodTopologyDirty_ = true;
            update();
        };
    });
}

void Viewport::initializeGL() {
    gl_ = QOpenGLVersionFunctionsFactory::get<QOpenGLFunctions_3_3_Core>(context());
    if (!gl_) {
        qWarning("Parley viewport: OpenGL 3.3 core profile is not available");
        return;
    }
    for (Layer* layer : {&full_, &detail_}) {
        layer->primary = std::make_unique<MeshRenderer>(gl_);
        layer->secondary = std::make_unique<MeshRenderer>(gl_);
    }
    softwareRenderer_ =
        isSoftwareRenderer(QString::fromLatin1(reinterpret_cast<const char*>(gl_->glGetString(GL_RENDERER))));
    topologyDirty_ = true;
    lodTopologyDirty_ = lod_ != nullptr;
    markStale(true, true, true);
    connect(context(), &QOpenGLContext::aboutToBeDestroyed, this, [this] {
        makeCurrent();
        releaseGL();
        doneCurrent();
    });
}

void Viewport::setMesh(std::shared_ptr<const parley::Mesh> mesh) {
    mesh_ = std::move(mesh);
    topologyDirty_ = true;
    markStale(true, true, false);
    if (mesh_ != lodMesh_) {  // the old mesh's LOD is no use; paintGL asks for the new one's
        lod_.reset();
        lodMesh_.reset();
        drewLod_ = false;
        if (lodJob_->isRunning()) lodJob_->abandon();
    }
    painted_.assign(mesh_ ? mesh_->vertexCount() : 0, 0);
    updateMotion();
    if (!framed_) frameAll();
    update();
}

void Viewport::setAnimation(std::shared_ptr<const parley::VertexSequence> animation) {
    animation_ = std::move(animation);
    updateMotion();
    markStale(true, true, false);
    noteChange();  // a live stream sends one-frame animations
    update();
}

void Viewport::setFrameMapper(std::shared_ptr<const FrameMapper> mapper) {
    mapper_ = std::move(mapper);
    updateMotion();
    markStale(true, true, false);
    update();
}

bool Viewport::shows(const parley::VertexSequence* seq) const {
    if (!seq || !mesh_ || seq->frames == 0) return false;
    return seq->vertices == mesh_->vertexCount() ||
           (mapper_ && mapper_->map && seq->vertices == mapper_->sourceVertices);
}

std::vector<float> Viewport::motionOf(const parley::VertexSequence& seq) const {
    if (!shows(&seq)) return {};
    if (seq.vertices == mesh_->vertexCount()) return motionMagnitude(seq);
    parley::VertexSequence mapped(seq.frames, mesh_->vertexCount(), seq.fps);
    for (std::size_t t = 0; t < seq.frames; ++t) mapper_->map(seq.frame(t), mapped.frame(t));
    return motionMagnitude(mapped);
}

// A mapped animation's motion needs every frame mapped: done only once the heat map is shown.
void Viewport::updateMotion() {
    motion_.clear();
    motionStale_ = false;
    if (!animation_ || !shows(animation_.get())) return;
    if (animation_->vertices == mesh_->vertexCount() || mode_ == DisplayMode::MotionHeat)
        motion_ = motionOf(*animation_);
    else motionStale_ = true;
}

void Viewport::setReference(std::shared_ptr<const parley::VertexSequence> reference, const QString& label) {
    reference_ = std::move(reference);
    referenceLabel_ = label;
    markStale(true, false, false);
    update();
}

void Viewport::setVertexColors(std::vector<float> colors) {
    colors_ = std::move(colors);
    markStale(false, false, true);
    update();
}

void Viewport::setFrame(int frame) {
    frame = std::max(0, frame);
    if (frame == frame_) return;
    frame_ = frame;
    markStale(true, false, false);
    noteChange();
    update();
}

void Viewport::setTime(double seconds) {
    const double fps = animation_ ? animation_->fps : 30.0;
    setFrame(int(std::floor(seconds * fps + 1e-6)));
}

void Viewport::setDisplayMode(DisplayMode mode) {
    mode_ = mode;
    if (mode_ == DisplayMode::MotionHeat && motionStale_) updateMotion();
    markStale(false, true, false);
    update();
}

void Viewport::setScalars(std::vector<float> scalars, const QString& label) {
    scalars_ = std::move(scalars);
    scalarLabel_ = label;
    markStale(false, true, false);
    update();
}

void Viewport::setMetresPerUnit(double metresPerUnit) {
    if (!(metresPerUnit > 0) || metresPerUnit == metresPerUnit_) return;
    // A fixed scale stays the same physical motion on a mesh in other units.
    fixedMotionMax_ = float(fixedMotionMax_ * metresPerUnit_ / metresPerUnit);
    metresPerUnit_ = metresPerUnit;
    update();
}

void Viewport::setFixedMotionScale(float maximum) {
    fixedMotionMax_ = std::max(0.f, maximum);
    update();
}

float Viewport::currentMotionScale() const {
    if (fixedMotionMax_ > 0) return fixedMotionMax_;
    return motion_.empty() ? 0.f : robustMax(motion_);
}

void Viewport::setWireframe(bool on) {
    wireframe_ = on;
    update();
}

void Viewport::setSideBySide(bool on) {
    sideBySide_ = on;
    update();
}

void Viewport::setPaintMode(bool on) {
    paintMode_ = on;
    markStale(false, true, false);
    setCursor(on ? Qt::CrossCursor : Qt::ArrowCursor);
    update();
}

QVector<int> Viewport::paintedVertices() const {
    QVector<int> out;
    for (std::size_t v = 0; v < painted_.size(); ++v)
        if (painted_[v]) out.append(int(v));
    return out;
}

void Viewport::setPaintedVertices(const QVector<int>& vertices) {
    std::fill(painted_.begin(), painted_.end(), 0);
    for (int v : vertices)
        if (v >= 0 && std::size_t(v) < painted_.size()) painted_[v] = 1;
    markStale(false, true, false);
    emit paintedChanged(vertices.size());
    update();
}

void Viewport::clearPaint() { setPaintedVertices({}); }

void Viewport::frameAll() {
    if (!mesh_ || mesh_->vertexCount() == 0) return;
    const Bounds b = boundsOf(mesh_->positions.data(), mesh_->vertexCount());
    camera_.frame(modelRotation_ * b.center, b.radius);
    framed_ = true;
    update();
}

void Viewport::setModelRotation(const glm::mat3& rotation) {
    if (rotation == modelRotation_) return;
    modelRotation_ = rotation;
    frameAll();
}

void Viewport::setView(Camera::View view) {
    camera_.setView(view);
    update();
}

const float* Viewport::positionsFor(const parley::VertexSequence* seq, int frame, std::vector<float>& scratch) const {
    if (!shows(seq)) return mesh_ ? mesh_->positions.data() : nullptr;
    const float* source = seq->frame(std::min<std::size_t>(std::size_t(frame), seq->frames - 1));
    if (seq->vertices == mesh_->vertexCount()) return source;
    scratch.resize(mesh_->vertexCount() * 3);
    mapper_->map(source, scratch.data());
    return scratch.data();
}

float Viewport::scalarMax() const {
    if (mode_ == DisplayMode::MotionHeat && fixedMotionMax_ > 0) return fixedMotionMax_;
    const std::vector<float>& s = mode_ == DisplayMode::MotionHeat ? motion_ : scalars_;
    return s.empty() ? 1.f : robustMax(s);
}

float Viewport::robustMax(const std::vector<float>& s) {
    // The 99th percentile, so a few outliers do not wash out the map.
    std::vector<float> sorted(s);
    const std::size_t k = std::min(sorted.size() - 1, std::size_t(sorted.size() * 0.99));
    std::nth_element(sorted.begin(), sorted.begin() + long(k), sorted.end());
    return std::max(sorted[k], 1e-12f);
}

void Viewport::setLayerTopology(Layer& layer, const RenderTopology& topology) {
    layer.primary->setTopology(topology);
    layer.secondary->setTopology(topology);
    layer.positionsStale = layer.scalarsStale = layer.colorsStale = true;
}

const float* Viewport::forLayer(const Layer& layer, const float* full, std::vector<float>& scratch) const {
    if (&layer != &detail_) return full;
    scratch.resize(lod_->vertexCount() * 3);
    lod_->gather(full, 3, scratch.data());
    return scratch.data();
}

std::vector<float> Viewport::forLayer(const Layer& layer, const std::vector<float>& full,
                                      std::size_t components) const {
    return &layer == &detail_ ? lod_->gather(full, components) : full;
}

// Brings the layer about to be drawn up to date; the other catches up when it is drawn next.
void Viewport::refreshLayer(Layer& layer, bool split) {
    if (layer.colorsStale) {
        const bool fits = colors_.size() == mesh_->vertexCount() * 3;
        const std::vector<float> colors = fits ? forLayer(layer, colors_, 3) : std::vector<float>{};
        layer.primary->setColors(colors);
        layer.secondary->setColors(colors);
        layer.colorsStale = false;
    }
    if (layer.positionsStale) {
        layer.primary->setPositions(
            forLayer(layer, positionsFor(animation_.get(), frame_, primaryScratch_), primaryLodScratch_));
        if (split) {
            // The reference is shown at the same time, not the same frame index: rates may differ.
            const double t = animation_ ? frame_ / animation_->fps : frame_ / 30.0;
            const float* reference =
                positionsFor(reference_.get(), int(std::floor(t * reference_->fps)), secondaryScratch_);
            layer.secondary->setPositions(forLayer(layer, reference, secondaryLodScratch_));
        }
        layer.positionsStale = false;
    }
    if (layer.scalarsStale) {
        if (paintMode_) {
            layer.primary->setScalars(forLayer(layer, std::vector<float>(painted_.begin(), painted_.end()), 1));
        } else if (mode_ == DisplayMode::MotionHeat) {
            layer.primary->setScalars(forLayer(layer, motion_, 1));
            layer.secondary->setScalars(reference_ ? forLayer(layer, motionOf(*reference_), 1) : std::vector<float>{});
        } else if (mode_ == DisplayMode::Scalars) {
            layer.primary->setScalars(forLayer(layer, scalars_, 1));
        }
        layer.scalarsStale = false;
    }
}

void Viewport::paintGL() {
    if (!gl_ || !full_.primary) return;
    const qreal dpr = devicePixelRatioF();
    const int w = int(width() * dpr), h = int(height() * dpr);
    gl_->glViewport(0, 0, w, h);
    gl_->glClearColor(0.1f, 0.1f, 0.12f, 1.f);
    gl_->glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    full_.primary->drawBackground(kBackgroundTop, kBackgroundBottom);
    if (!mesh_ || mesh_->vertexCount() == 0) {
        drawOverlay(width(), false);
        return;
    }
    if (topologyDirty_) {
        setLayerTopology(full_, buildRenderTopology(*mesh_));
        topologyDirty_ = false;
        requestLevelOfDetail();
    }
    if (lodTopologyDirty_ && lod_) {
        setLayerTopology(detail_, buildRenderTopology(lod_->mesh()));
        lodTopologyDirty_ = false;
    }
    // Painting picks the full mesh's vertices, so it always shows them.
    drewLod_ = lod_ && motionStream_.moving() && !paintMode_;
    Layer& layer = drewLod_ ? detail_ : full_;
    const bool split = sideBySide_ && shows(reference_.get());
    refreshLayer(layer, split);
    RenderStyle style;
    style.wireframe = wireframe_;
    if (paintMode_) {
        style.shading = RenderStyle::Shading::Highlight;
    } else if ((mode_ == DisplayMode::MotionHeat && !motion_.empty()) ||
               (mode_ == DisplayMode::Scalars && !scalars_.empty())) {
        style.shading = RenderStyle::Shading::Heat;
        style.scalarMax = scalarMax();  // of the full mesh's values, so both layers share one scale
    }

    const int halfW = split ? w / 2 : w;
    const glm::mat4 view = modelView();
    const glm::mat4 proj = camera_.projection(float(halfW) / float(std::max(1, h)));
    gl_->glViewport(0, 0, halfW, h);
    layer.primary->draw(view, proj, style);
    if (split) {
        gl_->glViewport(halfW, 0, w - halfW, h);
        RenderStyle refStyle = style;
        if (refStyle.shading == RenderStyle::Shading::Highlight) refStyle.shading = RenderStyle::Shading::Lit;
        layer.secondary->draw(view, proj, refStyle);
    }
    gl_->glViewport(0, 0, w, h);
    drawOverlay(split ? width() / 2 : width(), split);
    if (!drawnMesh_) drawnMesh_ = true;
    emit frameDrawn();
}

void Viewport::drawOverlay(int halfWidth, bool split) {
    if (!overlay_) return;
    // Hand QPainter a neutral GL state: our depth test would hide its quads.
    gl_->glDisable(GL_DEPTH_TEST);
    gl_->glBindVertexArray(0);
    gl_->glUseProgram(0);
    QPainter p(this);
    p.setRenderHint(QPainter::Antialiasing);
    QFont f = font();
    f.setPointSizeF(f.pointSizeF() * 0.95);
    p.setFont(f);
    auto label = [&](const QPoint& at, const QString& text) {
        const QRect r = p.fontMetrics().boundingRect(text).adjusted(-7, -3, 7, 3);
        QRect box(at, r.size());
        p.setPen(Qt::NoPen);
        p.setBrush(QColor(0, 0, 0, 110));
        p.drawRoundedRect(box, 4, 4);
        p.setPen(QColor(225, 228, 235));
        p.drawText(box, Qt::AlignCenter, text);
    };
    if (!mesh_) {
        p.setPen(QColor(160, 165, 175));
        p.drawText(rect().adjusted(8, 8, -8, -8), Qt::AlignCenter | Qt::TextWordWrap,
                   placeholder_.isEmpty() ? tr("No mesh — open a project, a template mesh or a model") : placeholder_);
        return;
    }
    QString mode = primaryLabel_.isEmpty() ? tr("Prediction") : primaryLabel_;
    if (paintMode_) mode += tr(" · painting region (%1 vertices)").arg(std::count(painted_.begin(), painted_.end(), 1));
    else if (mode_ == DisplayMode::MotionHeat) mode += tr(" · motion magnitude");
    else if (mode_ == DisplayMode::Scalars && !scalarLabel_.isEmpty()) mode += QStringLiteral(" · ") + scalarLabel_;
    label({10, 10}, mode);
    if (split) {
        label({halfWidth + 10, 10}, referenceLabel_.isEmpty() ? tr("Reference") : referenceLabel_);
        p.setPen(QPen(QColor(0, 0, 0, 160), 2));
        p.drawLine(halfWidth, 0, halfWidth, height());
    }
    // Frames mean something only with an animation: a still (a W element) shows no "frame 1 / 1".
    QString info = tr("%1 vertices").arg(mesh_->vertexCount());
    if (lod_) info += tr(" (%1 while moving)").arg(lod_->vertexCount());
    if (!frameText_.isEmpty()) info += QStringLiteral(" · ") + frameText_;
    else if (animation_) info += QStringLiteral(" · ") + frameLabel(frame_, int(animation_->frames));
    label({10, height() - 32}, info);

    const bool heat =
        (mode_ == DisplayMode::MotionHeat && !motion_.empty()) || (mode_ == DisplayMode::Scalars && !scalars_.empty());
    if (heat && !paintMode_) {  // a legend for the heat map
        const QRect bar(width() - 36, 44, 14, std::min(220, height() - 100));
        QLinearGradient g(bar.bottomLeft(), bar.topLeft());
        for (int i = 0; i <= 10; ++i) g.setColorAt(i / 10.0, heatColor(i / 10.f));
        p.setPen(QColor(0, 0, 0, 160));
        p.setBrush(g);
        p.drawRect(bar);
        p.setPen(QColor(210, 212, 220));
        const float top = scalarMax();
        QString topText =
            mode_ == DisplayMode::MotionHeat ? motionInMillimetres(top, metresPerUnit_) : QString::number(top, 'g', 3);
        if (mode_ == DisplayMode::MotionHeat && fixedMotionMax_ > 0) topText = tr("fixed ") + topText;
        p.drawText(QRect(width() - 140, bar.top() - 22, 122, 18), Qt::AlignRight | Qt::AlignVCenter, topText);
        p.drawText(QRect(width() - 140, bar.bottom() + 4, 122, 18), Qt::AlignRight | Qt::AlignVCenter,
                   QStringLiteral("0"));
    }
}

void Viewport::paintAt(const QPointF& pos, bool erase) {
    if (!mesh_ || !full_.primary || full_.primary->positions().empty()) return;
    const bool split = sideBySide_ && reference_;
    const float w = float(split ? width() / 2 : width()), h = float(height());
    if (pos.x() > w) return;
    const glm::mat4 mvp = camera_.projection(w / std::max(1.f, h)) * modelView();
    const glm::vec3 eye = glm::transpose(modelRotation_) * camera_.eye();  // in the mesh's coordinates
    const std::vector<float>& p = full_.primary->positions();
    const std::vector<float>& n = full_.primary->normals();
    bool changed = false;
    for (std::size_t v = 0; v < painted_.size() && v * 3 + 2 < p.size(); ++v) {
        const glm::vec3 x(p[v * 3], p[v * 3 + 1], p[v * 3 + 2]);
        const glm::vec3 normal(n[v * 3], n[v * 3 + 1], n[v * 3 + 2]);
        if (glm::dot(normal, eye - x) <= 0.f) continue;  // back-facing: hidden from the brush
        const glm::vec4 c = mvp * glm::vec4(x, 1.f);
        if (c.w <= 0.f) continue;
        const float sx = (c.x / c.w * 0.5f + 0.5f) * w, sy = (0.5f - c.y / c.w * 0.5f) * h;
        const float dx = sx - float(pos.x()), dy = sy - float(pos.y());
        if (dx * dx + dy * dy <= kBrushPixels * kBrushPixels && painted_[v] != char(!erase)) {
            painted_[v] = char(!erase);
            changed = true;
        }
    }
    if (changed) {
        markStale(false, true, false);
        update();
    }
}

void Viewport::mousePressEvent(QMouseEvent* e) {
    lastMouse_ = e->pos();
    dragButtons_ = e->buttons();
    if (paintMode_ && e->button() == Qt::LeftButton) paintAt(e->position(), e->modifiers() & Qt::ControlModifier);
}

void Viewport::mouseMoveEvent(QMouseEvent* e) {
    const QPoint d = e->pos() - lastMouse_;
    lastMouse_ = e->pos();
    const Qt::MouseButtons b = e->buttons();
    if (paintMode_ && (b & Qt::LeftButton)) {
        paintAt(e->position(), e->modifiers() & Qt::ControlModifier);
        return;
    }
    if ((b & Qt::MiddleButton) || ((b & Qt::LeftButton) && (e->modifiers() & Qt::ShiftModifier)))
        camera_.pan(float(d.x()), float(d.y()), float(height()));
    else if ((b & Qt::LeftButton) || (paintMode_ && (b & Qt::RightButton))) camera_.orbit(float(d.x()), float(d.y()));
    else if (b & Qt::RightButton) camera_.zoom(-float(d.y()) / 40.f);
    else return;
    noteChange();
    update();
}

void Viewport::mouseReleaseEvent(QMouseEvent* e) {
    if (paintMode_ && e->button() == Qt::LeftButton)
        emit paintedChanged(int(std::count(painted_.begin(), painted_.end(), 1)));
}

void Viewport::mouseDoubleClickEvent(QMouseEvent*) { frameAll(); }

void Viewport::wheelEvent(QWheelEvent* e) {
    camera_.zoom(float(e->angleDelta().y()) / 120.f);
    noteChange();
    update();
}

void Viewport::keyPressEvent(QKeyEvent* e) {
    switch (e->key()) {
        case Qt::Key_F: frameAll(); break;
        case Qt::Key_1: setView(Camera::View::Front); break;
        case Qt::Key_3: setView(Camera::View::Right); break;
        case Qt::Key_7: setView(Camera::View::Top); break;
        default: QOpenGLWidget::keyPressEvent(e); return;
    }
}

}  // namespace parley::widgets
