#include "parley/speech/LipMetrics.h"

#include <algorithm>
#include <cmath>

#include "parley/base/Error.h"
#include "parley/speech/PhoneClass.h"

namespace parley::speech {

namespace {

double percentile(std::vector<double> v, double q) {
    if (v.empty()) return std::nan("");
    std::sort(v.begin(), v.end());
    const double pos = q * double(v.size() - 1);
    const std::size_t i = std::size_t(pos);
    const double f = pos - double(i);
    return i + 1 < v.size() ? v[i] * (1 - f) + v[i + 1] * f : v[i];
}

struct SpeechStats {
    double low = 0, median = 0, high = 0, range = 0;
};

SpeechStats statsOver(const std::vector<double>& track, const std::vector<char>& speech) {
    std::vector<double> values;
    for (std::size_t t = 0; t < track.size(); ++t)
        if (speech[t]) values.push_back(track[t]);
    SpeechStats s;
    if (values.empty()) return s;
    s.low = percentile(values, 0.05);
    s.median = percentile(values, 0.5);
    s.high = percentile(values, 0.95);
    s.range = s.high - s.low;
    return s;
}

// The frames of a phone's window: times in [start - 1/fps, end + 1/fps], at least the frame
// nearest the span's middle (a phone shorter than a frame still gets one), clipped to the clip.
std::pair<std::size_t, std::size_t> window(const PhoneSpan& p, double fps, std::size_t frames) {
    const double lo = (p.start - 1.0 / fps) * fps, hi = (p.end + 1.0 / fps) * fps;
    long first = long(std::ceil(lo - 1e-9)), last = long(std::floor(hi + 1e-9));
    if (last < first) first = last = long(std::lround(0.5 * (p.start + p.end) * fps));
    first = std::max(first, 0L);
    last = std::min(last, long(frames) - 1);
    if (last < first) return {1, 0};  // entirely outside the clip
    return {std::size_t(first), std::size_t(last)};
}

double minOver(const std::vector<double>& v, std::pair<std::size_t, std::size_t> w) {
    return *std::min_element(v.begin() + long(w.first), v.begin() + long(w.second) + 1);
}

double maxOver(const std::vector<double>& v, std::pair<std::size_t, std::size_t> w) {
    return *std::max_element(v.begin() + long(w.first), v.begin() + long(w.second) + 1);
}

void score(RateMetric& m, bool hit) {
    ++m.count;
    if (hit) ++m.hits;
}

}  // namespace

double pearson(const std::vector<double>& a, const std::vector<double>& b) {
    const std::size_t n = std::min(a.size(), b.size());
    if (n < 2) return std::nan("");
    double ma = 0, mb = 0;
    for (std::size_t i = 0; i < n; ++i) ma += a[i], mb += b[i];
    ma /= double(n), mb /= double(n);
    double sab = 0, saa = 0, sbb = 0;
    for (std::size_t i = 0; i < n; ++i) {
        sab += (a[i] - ma) * (b[i] - mb);
        saa += (a[i] - ma) * (a[i] - ma);
        sbb += (b[i] - mb) * (b[i] - mb);
    }
    if (saa <= 0 || sbb <= 0) return std::nan("");
    return sab / std::sqrt(saa * sbb);
}

LipMetricsReport computeLipMetrics(const LipTracks& tracks, const LipTracks& rest, const std::vector<PhoneSpan>& phones,
                                   const std::vector<double>& envelope, const LipMetricsOptions& o) {
    if (rest.frames() == 0) throw Error("lip metrics: no rest pose given");
    const std::size_t frames = tracks.frames();
    const double fps = tracks.fps;
    LipMetricsReport r;
    r.frames = frames;
    if (frames == 0 || fps <= 0) return r;

    // Frame labels: speech, and distance (s) to the nearest speech phone for the silence guard.
    std::vector<char> speech(frames, 0);
    std::vector<double> toSpeech(frames, 1e9);
    for (const auto& p : phones) {
        if (phoneClassOf(p.phone) == PhoneClass::Silence) continue;
        // Only frames within the guard of the phone can be speech or too near it.
        const long first = std::max(0L, long(std::floor((p.start - o.silenceGuard) * fps)));
        const long last = std::min(long(frames) - 1, long(std::ceil((p.end + o.silenceGuard) * fps)));
        for (long i = first; i <= last; ++i) {
            const std::size_t t = std::size_t(i);
            const double time = double(t) / fps;
            if (time >= p.start && time < p.end) speech[t] = 1;
            const double d = time < p.start ? p.start - time : time >= p.end ? time - p.end : 0.0;
            toSpeech[t] = std::min(toSpeech[t], d);
        }
    }
    const SpeechStats gap = statsOver(tracks.gap, speech), width = statsOver(tracks.width, speech),
                      jaw = statsOver(tracks.jaw, speech);
    r.gapRange = gap.range;
    const double closedRef = std::min(rest.gap[0], gap.low);

    const double closedGap = closedRef + o.closedFraction * gap.range;
    std::vector<char> labial(frames, 0);  // inside a p b m or f v window
    for (const auto& p : phones) {
        const PhoneClass c = phoneClassOf(p.phone);
        if (c == PhoneClass::Silence || c == PhoneClass::Other) continue;
        const auto w = window(p, fps, frames);
        if (w.first > w.second) continue;
        if (c == PhoneClass::Bilabial || c == PhoneClass::Labiodental)
            std::fill(labial.begin() + long(w.first), labial.begin() + long(w.second) + 1, char(1));
        switch (c) {
            case PhoneClass::Bilabial: score(r.bilabialClosure, minOver(tracks.gap, w) <= closedGap); break;
            case PhoneClass::Labiodental:
                score(r.labiodentalContact, minOver(tracks.gap, w) <= closedRef + o.labiodentalFraction * gap.range);
                break;
            case PhoneClass::Rounded:
                score(r.rounding, minOver(tracks.width, w) < width.median - o.marginFraction * width.range);
                break;
            case PhoneClass::OpenVowel:
                score(r.openVowelAperture, maxOver(tracks.gap, w) > gap.median + o.marginFraction * gap.range);
                break;
            default: break;
        }
    }

    for (std::size_t t = 0; t < frames; ++t)
        if (speech[t] && !labial[t]) score(r.closedElsewhere, tracks.gap[t] <= closedGap);

    double lipOpen = 0, jawOpen = 0;
    for (std::size_t t = 0; t < frames; ++t) {
        if (speech[t]) {
            ++r.speechFrames;
            continue;
        }
        if (toSpeech[t] < o.silenceGuard) continue;
        ++r.silentFrames;
        lipOpen += std::max(0.0, tracks.gap[t] - rest.gap[0]);
        jawOpen += std::max(0.0, tracks.jaw[t] - rest.jaw[0]);
    }
    const double lipSpan = gap.high - rest.gap[0], jawSpan = jaw.high - rest.jaw[0];
    if (r.silentFrames && r.speechFrames && lipSpan > 0)
        r.silenceLipOpening = lipOpen / double(r.silentFrames) / lipSpan;
    if (r.silentFrames && r.speechFrames && jawSpan > 0)
        r.silenceJawOpening = jawOpen / double(r.silentFrames) / jawSpan;
    r.envelopeCorrelation = pearson(tracks.gap, envelope);
    return r;
}

LipMetricsReport computeLipMetrics(const VertexSequence& sequence, const std::vector<float>& rest,
                                   const LipGeometry& geometry, const std::vector<PhoneSpan>& phones,
                                   const std::vector<double>& envelope, const LipMetricsOptions& options) {
    if (rest.size() != sequence.vertices * 3)
        throw Error("lip metrics: the template has " + std::to_string(rest.size() / 3) + " vertices, the sequence " +
                    std::to_string(sequence.vertices));
    return computeLipMetrics(measureLips(sequence, geometry), measureLips(rest, geometry), phones, envelope, options);
}

LipMetricsReport combineLipMetrics(const std::vector<LipMetricsReport>& clips) {
    LipMetricsReport out;
    out.clips = 0;
    double correlation = 0, lip = 0, jaw = 0, range = 0;
    std::size_t correlated = 0, lipFrames = 0, jawFrames = 0;
    auto add = [](RateMetric& a, const RateMetric& b) {
        a.hits += b.hits;
        a.count += b.count;
    };
    for (const auto& c : clips) {
        ++out.clips;
        add(out.bilabialClosure, c.bilabialClosure);
        add(out.labiodentalContact, c.labiodentalContact);
        add(out.rounding, c.rounding);
        add(out.openVowelAperture, c.openVowelAperture);
        add(out.closedElsewhere, c.closedElsewhere);
        out.frames += c.frames, out.speechFrames += c.speechFrames, out.silentFrames += c.silentFrames;
        range += c.gapRange;
        if (std::isfinite(c.envelopeCorrelation)) correlation += c.envelopeCorrelation, ++correlated;
        if (std::isfinite(c.silenceLipOpening))
            lip += c.silenceLipOpening * double(c.silentFrames), lipFrames += c.silentFrames;
        if (std::isfinite(c.silenceJawOpening))
            jaw += c.silenceJawOpening * double(c.silentFrames), jawFrames += c.silentFrames;
    }
    if (correlated) out.envelopeCorrelation = correlation / double(correlated);
    if (lipFrames) out.silenceLipOpening = lip / double(lipFrames);
    if (jawFrames) out.silenceJawOpening = jaw / double(jawFrames);
    if (out.clips) out.gapRange = range / double(out.clips);
    return out;
}

}  // namespace parley::speech
