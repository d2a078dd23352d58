#pragma once
// The one way a frame is named to the user: 1-based, of the animation's count ("frame 32 / 178"),
// as the export dialog's range counts them. The overlay said "frame 32 / 178" while the status bar
// said "frame 31" (0-based) for the same moment.
#include <QCoreApplication>
#include <QString>
#include <algorithm>

namespace parley::widgets {

inline QString frameLabel(int frameIndex, int frames) {
    frames = std::max(frames, 1);
    return QCoreApplication::translate("FrameLabel", "frame %1 / %2")
        .arg(std::clamp(frameIndex + 1, 1, frames))
        .arg(frames);
}

}  // namespace parley::widgets
