#pragma once
// The 3D view: the animated face, lit or as a heat map (motion magnitude, or any per-vertex
// scalar such as an element of W), optional wireframe, optional side-by-side with a reference
// clip. The mesh follows setFrame(); buffers are refreshed only when the frame really changes.
// Mouse: left orbit, middle or shift+left pan, wheel or right drag zoom, double-click frame all.
// In paint mode, left drag paints a vertex region (ctrl erases) and right drag orbits.
// The mesh may have another topology than the animation (a user's character bound to the
// model's template): a FrameMapper then turns each shown frame into the mesh's topology, one
// frame at a time, so a new animation costs nothing until a frame is drawn.
// On a software renderer a mesh of 30k+ vertices gets a level of detail (LevelOfDetail, built in
// the background), drawn while the picture moves (MotionStream: playback, scrubbing, a camera
// drag); once it has been still for a moment the full mesh is drawn again, so stills, screenshots
// and paint mode always show every vertex.
#include <QElapsedTimer>
#include <QOpenGLWidget>
#include <QTimer>
#include <functional>
#include <memory>
#include <vector>

#include "parley/base/Mesh.h"
#include "parley/base/VertexSequence.h"
#include "viewport/Camera.h"
#include "viewport/LevelOfDetail.h"
#include "viewport/MeshRenderer.h"
#include "viewport/MotionStream.h"

class QOpenGLFunctions_3_3_Core;

namespace parley::widgets {

class CoreJob;

// Frames of `sourceVertices` vertices (the animation's topology) to the shown mesh's topology.
struct FrameMapper {
    std::size_t sourceVertices = 0;
    std::function<void(const float* sourceFrame, float* meshFrame)> map;
};

class Viewport : public QOpenGLWidget {
    Q_OBJECT
public:
    enum class DisplayMode { Shaded, MotionHeat, Scalars };

    explicit Viewport(QWidget* parent = nullptr);
    ~Viewport() override;
    // Multisampling for viewports created from now on (-1: the default surface format's).
    static void setPreferredSamples(int samples);
    // When viewports build and draw a level of detail of big meshes while the picture moves: on
    // software renderers (Automatic), never, or on any renderer. PARLEY_VIEWPORT_LOD=0/1 in the app.
    enum class DetailPolicy { Automatic, Off, Always };
    static void setDetailPolicy(DetailPolicy policy);
    // Changes closer than `gapMs` are motion; the full mesh returns `settleMs` after the last one.
    void setMotionTimings(int gapMs, int settleMs);
    bool hasLevelOfDetail() const { return lod_ != nullptr; }
    std::size_t levelOfDetailVertices() const { return lod_ ? lod_->vertexCount() : 0; }
    bool waitForLevelOfDetail(int timeoutMs);            // the background build, if one runs (tests)
    bool drewLevelOfDetail() const { return drewLod_; }  // the last paint drew the LOD

    void setMesh(std::shared_ptr<const parley::Mesh> mesh);  // topology + rest pose
    void setAnimation(std::shared_ptr<const parley::VertexSequence> animation);
    void setReference(std::shared_ptr<const parley::VertexSequence> reference, const QString& label);
    // Null: animation and reference must have the mesh's topology (frames of another are not shown).
    void setFrameMapper(std::shared_ptr<const FrameMapper> mapper);
    void setVertexColors(std::vector<float> colors);  // 3N sRGB, empty = plain skin
    void setFrame(int frame);
    int frame() const { return frame_; }
    void setTime(double seconds);  // frame from the animation's fps

    void setDisplayMode(DisplayMode mode);
    DisplayMode displayMode() const { return mode_; }
    void setScalars(std::vector<float> scalars, const QString& label);  // for DisplayMode::Scalars
    void setWireframe(bool on);
    bool wireframe() const { return wireframe_; }
    void setSideBySide(bool on);
    bool sideBySide() const { return sideBySide_; }
    bool hasReference() const { return shows(reference_.get()); }
    // The motion heat map's top, in model units: 0 rescales to each animation's own (99th
    // percentile) maximum; a fixed top lets two styles be compared on one scale.
    // The mesh's units in metres (1 for the template; a character's from its fit), for the
    // legend's millimetres.
    void setMetresPerUnit(double metresPerUnit);
    double metresPerUnit() const { return metresPerUnit_; }
    void setFixedMotionScale(float maximum);
    float fixedMotionScale() const { return fixedMotionMax_; }
    float currentMotionScale() const;  // the top the heat map uses now (0 without motion)
    void setOverlayVisible(bool on) {
        overlay_ = on;
        update();
    }
    void setPrimaryLabel(const QString& label) {
        primaryLabel_ = label;
        update();
    }
    void setPlaceholderText(const QString& text) {
        placeholder_ = text;
        update();
    }  // shown without a mesh
    // Replaces "frame i / n" in the overlay (a live stream has no frame count); empty = normal.
    void setFrameText(const QString& text) {
        frameText_ = text;
        update();
    }

    void setPaintMode(bool on);
    bool paintMode() const { return paintMode_; }
    const std::vector<char>& paintedMask() const { return painted_; }
    QVector<int> paintedVertices() const;
    void setPaintedVertices(const QVector<int>& vertices);
    void clearPaint();

    Camera& camera() { return camera_; }
    const Camera& camera() const { return camera_; }
    // Turns the mesh for display only (a character modelled Z-up, or facing -X, shown upright and
    // facing the camera as the template is); positions, picks and exports stay the mesh's own.
    void setModelRotation(const glm::mat3& rotation);
    const glm::mat3& modelRotation() const { return modelRotation_; }
    glm::mat4 modelView() const { return camera_.view() * glm::mat4(modelRotation_); }
    void frameAll();
    void setView(Camera::View view);
    double displayFps() const { return displayFps_; }
    bool hasDrawnMesh() const { return drawnMesh_; }

signals:
    void frameDrawn();  // after a paint that showed the mesh
    void paintedChanged(int vertexCount);
    void displayFpsChanged(double fps);

protected:
    void initializeGL() override;
    void paintGL() override;
    void mousePressEvent(QMouseEvent* e) override;
    void mouseMoveEvent(QMouseEvent* e) override;
    void mouseReleaseEvent(QMouseEvent* e) override;
    void mouseDoubleClickEvent(QMouseEvent* e) override;
    void wheelEvent(QWheelEvent* e) override;
    void keyPressEvent(QKeyEvent* e) override;

private:
    // Renderers for the prediction and the side-by-side reference, of the full mesh or of its
    // level of detail, and which of their buffers lag behind the viewport's state.
    struct Layer {
        std::unique_ptr<MeshRenderer> primary, secondary;
        bool positionsStale = true, scalarsStale = true, colorsStale = true;
    };

    void releaseGL();
    void markStale(bool positions, bool scalars, bool colors);
    void noteChange();  // a new frame or camera: motion when it follows another closely
    void requestLevelOfDetail();
    void setLayerTopology(Layer& layer, const RenderTopology& topology);
    void refreshLayer(Layer& layer, bool split);
    // Full-mesh values for `layer`'s vertices (gathered for the LOD; `scratch` holds them).
    const float* forLayer(const Layer& layer, const float* full, std::vector<float>& scratch) const;
    std::vector<float> forLayer(const Layer& layer, const std::vector<float>& full, std::size_t components) const;
    const float* positionsFor(const parley::VertexSequence* seq, int frame, std::vector<float>& scratch) const;
    static float robustMax(const std::vector<float>& values);  // the 99th percentile
    bool shows(const parley::VertexSequence* seq) const;       // in the mesh's topology, or mapped to it
    std::vector<float> motionOf(const parley::VertexSequence& seq) const;
    void updateMotion();
    void paintAt(const QPointF& pos, bool erase);
    void drawOverlay(int halfWidth, bool split);
    float scalarMax() const;

    QOpenGLFunctions_3_3_Core* gl_ = nullptr;
    Layer full_, detail_;
    std::shared_ptr<const LevelOfDetail> lod_;
    std::shared_ptr<const parley::Mesh> lodMesh_;  // the mesh lod_ was built (or is being built) for
    bool lodTopologyDirty_ = false, drewLod_ = false, softwareRenderer_ = false;
    std::vector<float> primaryLodScratch_, secondaryLodScratch_;
    MotionStream motionStream_;
    QElapsedTimer motionClock_;
    QTimer settleTimer_;  // single shot, restarted by every change while moving
    Camera camera_;
    glm::mat3 modelRotation_{1.f};
    std::shared_ptr<const parley::Mesh> mesh_;
    std::shared_ptr<const parley::VertexSequence> animation_, reference_;
    std::shared_ptr<const FrameMapper> mapper_;
    std::vector<float> primaryScratch_, secondaryScratch_;  // mapped frames
    bool motionStale_ = false;                              // motion_ of a mapped animation, computed when first shown
    QString referenceLabel_, primaryLabel_, scalarLabel_, placeholder_;
    QString frameText_;
    std::vector<float> motion_, scalars_, colors_;
    std::vector<char> painted_;
    int frame_ = 0;
    DisplayMode mode_ = DisplayMode::Shaded;
    float fixedMotionMax_ = 0.f;
    double metresPerUnit_ = 1.0;
    bool wireframe_ = false, sideBySide_ = false, paintMode_ = false, overlay_ = true;
    bool topologyDirty_ = true, framed_ = false, drawnMesh_ = false;
    QPoint lastMouse_;
    Qt::MouseButtons dragButtons_;
    QElapsedTimer fpsClock_;
    int fpsFrames_ = 0;
    double displayFps_ = 0;
    std::unique_ptr<CoreJob> lodJob_;  // last: destroyed (cancelled, waited for) first
};

}  // namespace parley::widgets
