#pragma once
// The steps of speechPresence() (SilenceGate.h), for the live stream, which computes them over
// a trailing stretch of audio with a running speech level instead of the whole clip's.
#include <vector>

#include "parley/model/SilenceGate.h"

namespace parley::model {

// The samples frame `frame`'s level is read from: [centre - half, centre + half), two frames long.
struct LevelWindow {
    long centre = 0, half = 0;
    long end() const { return centre + half; }
    long begin() const { return centre - half; }
};
LevelWindow levelWindow(long frame, double fps);

// RMS level (dBFS) of a window two frames long centred on each of frames [first, first + count),
// for a clip whose samples [sampleOffset, sampleOffset + size) are `mono` and which ends there.
std::vector<double> frameLevels(const float* mono, std::size_t size, double fps, std::size_t first, std::size_t count,
                                long sampleOffset);
// Silence lies this far below the levels' 95th percentile (the speech level), or under the floor.
double speechThreshold(std::vector<double> levels, const SilenceGateOptions& options);
// Presence of consecutive frames from their levels: smoothstep at the threshold, held and ramped.
std::vector<float> presenceFromLevels(const std::vector<double>& levels, double threshold, double fps,
                                      const SilenceGateOptions& options);
// The whole clip's presence from its frame levels: the threshold from those levels, then
// presenceFromLevels. What speechPresence() does once it has measured the levels.
std::vector<float> presenceOfClip(const std::vector<double>& levels, double fps, const SilenceGateOptions& options);
// How many frames of levels on either side a frame's presence depends on: hold + ramp.
long presenceHoldFrames(double fps, const SilenceGateOptions& options);
long presenceRampFrames(double fps, const SilenceGateOptions& options);

}  // namespace parley::model
