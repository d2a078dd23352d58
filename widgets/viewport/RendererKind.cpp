#include "viewport/RendererKind.h"

namespace parley::widgets {

bool isSoftwareRenderer(const QString& glRenderer) {
    return glRenderer.contains(QLatin1String("llvmpipe")) || glRenderer.contains(QLatin1String("softpipe")) ||
           glRenderer.contains(QLatin1String("swrast"));
}

}  // namespace parley::widgets
