#pragma once
// The 3D view: the animated face, lit or as a heat map (motion magnitude, or any per-vertex
// scalar such as an element of W), optional wireframe, optional side-by-side with a reference
// clip. The mesh follows setFrame(); buffers are refreshed only when the frame really changes.
// Mouse: left orbit, middle or shift+left pan, wheel or right drag zoom, double-click frame all.
// In paint mode, left drag paints a vertex region (ctrl erases) and right drag orbits.
#include <QElapsedTimer>
#include <QOpenGLWidget>
#include <memory>
#include <vector>

#include "parley/base/Mesh.h"
#include "parley/base/VertexSequence.h"
#include "viewport/Camera.h"
#include "viewport/MeshRenderer.h"

class QOpenGLFunctions_3_3_Core;

namespace parley::widgets {

class Viewport : public QOpenGLWidget {
    Q_OBJECT
public:
    enum class DisplayMode { Shaded, MotionHeat, Scalars };

    explicit Viewport(QWidget* parent = nullptr);
    ~Viewport() override;
    // Multisampling for viewports created from now on (-1: the default surface format's).
    static void setPreferredSamples(int samples);

    void setMesh(std::shared_ptr<const parley::Mesh> mesh);              // topology + rest pose
    void setAnimation(std::shared_ptr<const parley::VertexSequence> animation);
    void setReference(std::shared_ptr<const parley::VertexSequence> reference, const QString& label);
    void setVertexColors(std::vector<float> colors);                     // 3N sRGB, empty = plain skin
    void setFrame(int frame);
    int frame() const { return frame_; }
    void setTime(double seconds);                                         // frame from the animation's fps

    void setDisplayMode(DisplayMode mode);
    DisplayMode displayMode() const { return mode_; }
    void setScalars(std::vector<float> scalars, const QString& label);   // for DisplayMode::Scalars
    void setWireframe(bool on);
    bool wireframe() const { return wireframe_; }
    void setSideBySide(bool on);
    bool sideBySide() const { return sideBySide_; }
    void setOverlayVisible(bool on) { overlay_ = on; update(); }
    void setPrimaryLabel(const QString& label) { primaryLabel_ = label; update(); }

    void setPaintMode(bool on);
    bool paintMode() const { return paintMode_; }
    const std::vector<char>& paintedMask() const { return painted_; }
    QVector<int> paintedVertices() const;
    void setPaintedVertices(const QVector<int>& vertices);
    void clearPaint();

    Camera& camera() { return camera_; }
    void frameAll();
    void setView(Camera::View view);
    double displayFps() const { return displayFps_; }
    bool hasDrawnMesh() const { return drawnMesh_; }

signals:
    void frameDrawn();                       // after a paint that showed the mesh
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
    void releaseGL();
    const float* positionsFor(const parley::VertexSequence* seq, int frame) const;
    void paintAt(const QPointF& pos, bool erase);
    void drawOverlay(int halfWidth, bool split);
    float scalarMax() const;

    QOpenGLFunctions_3_3_Core* gl_ = nullptr;
    std::unique_ptr<MeshRenderer> primary_, secondary_;
    Camera camera_;
    std::shared_ptr<const parley::Mesh> mesh_;
    std::shared_ptr<const parley::VertexSequence> animation_, reference_;
    QString referenceLabel_, primaryLabel_, scalarLabel_;
    std::vector<float> motion_, scalars_, colors_;
    std::vector<char> painted_;
    int frame_ = 0;
    DisplayMode mode_ = DisplayMode::Shaded;
    bool wireframe_ = false, sideBySide_ = false, paintMode_ = false, overlay_ = true;
    bool colorsDirty_ = true, topologyDirty_ = true, positionsDirty_ = true, scalarsDirty_ = true, framed_ = false, drawnMesh_ = false;
    int uploadedFrame_ = -1;
    QPoint lastMouse_;
    Qt::MouseButtons dragButtons_;
    QElapsedTimer fpsClock_;
    int fpsFrames_ = 0;
    double displayFps_ = 0;
};

}  // namespace parley::widgets
