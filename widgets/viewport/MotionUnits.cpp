#include "viewport/MotionUnits.h"

#include <QCoreApplication>

namespace parley::widgets {

QString motionInMillimetres(double value, double metresPerUnit) {
    return QCoreApplication::translate("MotionUnits", "%1 mm").arg(value * metresPerUnit * 1000.0, 0, 'g', 3);
}

}  // namespace parley::widgets
