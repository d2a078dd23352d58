#include "character/LandmarkViewport.h"

#include <QMouseEvent>
#include <QPainter>

#include "viewport/MeshGeometry.h"

namespace parley::widgets {
namespace {
constexpr int kClickSlopPixels = 4;  // a press and release closer than this is a click, not an orbit
const QColor kPlaced(90, 205, 125), kGuessed(245, 170, 60), kTemplate(120, 170, 235), kRing(255, 255, 255);
}  // namespace

LandmarkViewport::LandmarkViewport(QWidget* parent) : Viewport(parent) { setMinimumSize(220, 220); }

void LandmarkViewport::showMesh(std::shared_ptr<const parley::Mesh> mesh) {
    shown_ = mesh;
    triangles_ = mesh ? buildRenderTopology(*mesh).triangles : std::vector<std::uint32_t>{};
    occlusionView_ = glm::mat4(0.f);
    setMesh(std::move(mesh));
    frameAll();
}

void LandmarkViewport::setMarkers(QVector<Marker> markers) {
    markers_ = std::move(markers);
    occlusionView_ = glm::mat4(0.f);
    update();
}

void LandmarkViewport::setHighlighted(const QString& name) {
    highlighted_ = name;
    update();
}

void LandmarkViewport::setPickable(bool on) {
    pickable_ = on;
    setCursor(on ? Qt::CrossCursor : Qt::ArrowCursor);
}

glm::mat4 LandmarkViewport::projectionMatrix() const {
    return camera().projection(float(width()) / float(std::max(1, height())));
}

std::optional<SurfaceHit> LandmarkViewport::pickAt(const QPointF& pos) const {
    if (!shown_ || triangles_.empty()) return std::nullopt;
    const glm::mat4 view = modelView();  // so the ray is in the mesh's own coordinates
    const Ray ray =
        rayThroughPixel(view, projectionMatrix(), float(pos.x()), float(pos.y()), float(width()), float(height()));
    return pickSurface(ray, shown_->positions.data(), shown_->vertexCount(), triangles_);
}

std::optional<QPointF> LandmarkViewport::project(const glm::vec3& point) const {
    const glm::mat4 view = modelView();
    const glm::vec4 c = projectionMatrix() * view * glm::vec4(point, 1.f);
    if (c.w <= 0.f) return std::nullopt;
    return QPointF((c.x / c.w * 0.5 + 0.5) * width(), (0.5 - c.y / c.w * 0.5) * height());
}

// A marker is hidden when the surface is hit before it on the way from the eye. Recomputed only
// when the camera or the markers change: it is a ray cast per marker against every triangle.
void LandmarkViewport::updateOcclusion() {
    const glm::mat4 view = modelView();
    if (view == occlusionView_ && hidden_.size() == markers_.size()) return;
    occlusionView_ = view;
    hidden_.fill(false, markers_.size());
    if (!shown_ || triangles_.empty()) return;
    const glm::vec3 eye = glm::transpose(modelRotation()) * camera().eye();
    const Bounds b = boundsOf(shown_->positions.data(), shown_->vertexCount());
    const float tolerance = b.radius * 0.01f;
    for (int i = 0; i < markers_.size(); ++i) {
        const glm::vec3 toMarker = markers_[i].position - eye;
        const float distance = glm::length(toMarker);
        if (distance <= 0.f) continue;
        const auto hit =
            pickSurface({eye, toMarker / distance}, shown_->positions.data(), shown_->vertexCount(), triangles_);
        hidden_[i] = hit && hit->distance < distance - tolerance;
    }
}

void LandmarkViewport::paintGL() {
    Viewport::paintGL();
    if (!shown_ || markers_.isEmpty()) return;
    updateOcclusion();
    QPainter p(this);
    p.setRenderHint(QPainter::Antialiasing);
    const Marker* selected = nullptr;
    std::optional<QPointF> selectedAt;
    for (int i = 0; i < markers_.size(); ++i) {
        const Marker& m = markers_[i];
        const auto at = project(m.position);
        if (!at) continue;
        QColor c = m.kind == MarkerKind::Placed ? kPlaced : m.kind == MarkerKind::Guessed ? kGuessed : kTemplate;
        const bool isSelected = m.name == highlighted_;
        if (hidden_.value(i) && !isSelected) c.setAlpha(70);
        p.setPen(QPen(QColor(0, 0, 0, hidden_.value(i) ? 60 : 170), 1.2));
        p.setBrush(c);
        const double r = isSelected ? 6.0 : 4.0;
        p.drawEllipse(*at, r, r);
        if (isSelected) {
            selected = &m;
            selectedAt = at;
        }
    }
    if (selected) {  // drawn last, so nothing covers it
        p.setBrush(Qt::NoBrush);
        p.setPen(QPen(kRing, 2.0));
        p.drawEllipse(*selectedAt, 11.0, 11.0);
        const QString text = selected->name;
        const QRect r = p.fontMetrics().boundingRect(text).adjusted(-6, -3, 6, 3);
        QRect box(selectedAt->toPoint() + QPoint(14, -r.height() - 6), r.size());
        if (box.right() > width() - 4) box.moveRight(selectedAt->toPoint().x() - 14);
        p.setPen(Qt::NoPen);
        p.setBrush(QColor(0, 0, 0, 150));
        p.drawRoundedRect(box, 4, 4);
        p.setPen(QColor(240, 242, 246));
        p.drawText(box, Qt::AlignCenter, text);
    }
}

void LandmarkViewport::mousePressEvent(QMouseEvent* e) {
    pressPos_ = e->pos();
    Viewport::mousePressEvent(e);
}

void LandmarkViewport::mouseReleaseEvent(QMouseEvent* e) {
    Viewport::mouseReleaseEvent(e);
    if (!pickable_ || e->button() != Qt::LeftButton || (e->modifiers() & Qt::ShiftModifier)) return;
    if ((e->pos() - pressPos_).manhattanLength() > kClickSlopPixels) return;  // that was an orbit
    if (const auto hit = pickAt(e->position())) emit surfacePicked(QVector3D(hit->point.x, hit->point.y, hit->point.z));
}

}  // namespace parley::widgets
