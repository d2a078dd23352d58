#pragma once
// A viewport for placing landmarks: the mesh at rest with its landmarks drawn as dots (the
// selected one ringed and named, hidden ones faint), and a left click that does not drag picks
// the surface point under the cursor. Dragging still orbits, as in every viewport.
#include <QPoint>
#include <QVector3D>
#include <QVector>
#include <glm/glm.hpp>
#include <optional>

#include "viewport/RayPick.h"
#include "viewport/Viewport.h"

namespace parley::widgets {

class LandmarkViewport : public Viewport {
    Q_OBJECT
public:
    enum class MarkerKind { Placed, Guessed, Template };
    struct Marker {
        QString name;
        glm::vec3 position{0.f};
        MarkerKind kind = MarkerKind::Placed;
    };

    explicit LandmarkViewport(QWidget* parent = nullptr);

    // Shows `mesh` at rest, framed, and keeps its triangles for picking.
    void showMesh(std::shared_ptr<const parley::Mesh> mesh);
    void setMarkers(QVector<Marker> markers);
    void setHighlighted(const QString& name);
    void setPickable(bool on);
    bool pickable() const { return pickable_; }
    // The surface point under widget pixel `pos`, if any (also for tests).
    std::optional<SurfaceHit> pickAt(const QPointF& pos) const;
    // Where `point` is drawn, in widget pixels; nothing when it is behind the camera.
    std::optional<QPointF> project(const glm::vec3& point) const;

signals:
    void surfacePicked(const QVector3D& point);

protected:
    void paintGL() override;
    void mousePressEvent(QMouseEvent* e) override;
    void mouseReleaseEvent(QMouseEvent* e) override;

private:
    glm::mat4 projectionMatrix() const;
    void updateOcclusion();

    std::shared_ptr<const parley::Mesh> shown_;
    std::vector<std::uint32_t> triangles_;
    QVector<Marker> markers_;
    QVector<bool> hidden_;          // per marker, behind the surface from the current eye
    glm::mat4 occlusionView_{0.f};  // the view hidden_ was computed for
    QString highlighted_;
    bool pickable_ = false;
    QPoint pressPos_;
};

}  // namespace parley::widgets
