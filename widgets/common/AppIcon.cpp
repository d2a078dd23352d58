#include "common/AppIcon.h"

#include <QLinearGradient>
#include <QPainter>
#include <QPainterPath>
#include <QPixmap>
#include <QRadialGradient>

namespace parley::widgets {
namespace {
QPixmap drawIcon(int size) {
    QPixmap pm(size, size);
    pm.fill(Qt::transparent);
    QPainter p(&pm);
    p.setRenderHint(QPainter::Antialiasing);
    p.scale(size / 256.0, size / 256.0);
    QLinearGradient bg(0, 0, 0, 256);
    bg.setColorAt(0, QColor(0x3a, 0x4a, 0x66));
    bg.setColorAt(1, QColor(0x1b, 0x21, 0x30));
    p.setPen(Qt::NoPen);
    p.setBrush(bg);
    p.drawRoundedRect(QRectF(8, 8, 240, 240), 48, 48);
    QRadialGradient skin(QPointF(105, 90), 120);
    skin.setColorAt(0, QColor(0xf2, 0xcd, 0xb6));
    skin.setColorAt(1, QColor(0xb9, 0x86, 0x70));
    p.setBrush(skin);
    p.drawEllipse(QPointF(118, 122), 66, 84);
    p.setBrush(QColor(0x2b, 0x2f, 0x3a));
    p.drawEllipse(QPointF(94, 108), 10, 6);
    p.drawEllipse(QPointF(142, 108), 10, 6);
    p.setBrush(QColor(0x7d, 0x2f, 0x35));
    p.drawEllipse(QPointF(118, 164), 22, 11);
    QPen brow(QColor(0x5a, 0x3a, 0x30), 5, Qt::SolidLine, Qt::RoundCap);
    p.setPen(brow);
    p.setBrush(Qt::NoBrush);
    QPainterPath b1, b2, w1, w2;
    b1.moveTo(80, 92);
    b1.quadTo(94, 84, 106, 90);
    b2.moveTo(130, 90);
    b2.quadTo(142, 84, 156, 92);
    p.drawPath(b1);
    p.drawPath(b2);
    p.setPen(QPen(QColor(0xff, 0x9a, 0x4a), 7, Qt::SolidLine, Qt::RoundCap));
    w1.moveTo(196, 100);
    w1.quadTo(214, 128, 196, 156);
    w2.moveTo(214, 84);
    w2.quadTo(242, 128, 214, 172);
    p.drawPath(w1);
    p.drawPath(w2);
    return pm;
}
}  // namespace

QIcon appIcon() {
    QIcon icon;
    for (int s : {16, 32, 48, 64, 128, 256}) icon.addPixmap(drawIcon(s));
    return icon;
}

}  // namespace parley::widgets
