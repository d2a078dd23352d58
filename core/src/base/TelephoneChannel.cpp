// A narrowband telephone line: what most "phone-quality dialogue" a user brings went through.
// The 8 kHz round trip removes everything above 4 kHz (where fricatives and much of the
// speaker's identity live), the band-pass the lows, and 8-bit mu-law adds G.711's level-
// dependent quantisation noise, a stand-in for codec artefacts.
#include <algorithm>
#include <cmath>

#include "parley/base/Audio.h"
#include "parley/base/AudioEffects.h"

namespace parley {

namespace {

// One second-order section (RBJ's cookbook), direct form I in double precision.
class Biquad {
public:
    static Biquad butterworth(bool highpass, double cutoff, double rate) {
        const double w = 2 * M_PI * cutoff / rate, c = std::cos(w), alpha = std::sin(w) / std::sqrt(2.0);
        Biquad q;
        const double a0 = 1 + alpha;
        q.b0_ = (highpass ? (1 + c) / 2 : (1 - c) / 2) / a0;
        q.b1_ = (highpass ? -(1 + c) : 1 - c) / a0;
        q.b2_ = q.b0_;
        q.a1_ = -2 * c / a0;
        q.a2_ = (1 - alpha) / a0;
        return q;
    }
    void run(std::vector<float>& x) const {
        double x1 = 0, x2 = 0, y1 = 0, y2 = 0;
        for (float& s : x) {
            const double y = b0_ * s + b1_ * x1 + b2_ * x2 - a1_ * y1 - a2_ * y2;
            x2 = x1;
            x1 = s;
            y2 = y1;
            y1 = y;
            s = float(y);
        }
    }

private:
    double b0_ = 1, b1_ = 0, b2_ = 0, a1_ = 0, a2_ = 0;
};

}  // namespace

std::vector<float> muLawRoundTrip(const std::vector<float>& samples) {
    constexpr double mu = 255.0;
    const double norm = std::log1p(mu);
    std::vector<float> out(samples.size());
    for (std::size_t i = 0; i < samples.size(); ++i) {
        const double x = std::clamp(double(samples[i]), -1.0, 1.0);
        const double y = std::copysign(std::log1p(mu * std::fabs(x)) / norm, x);
        const double q = std::round(y * 127.0) / 127.0;  // 8 bits: sign + 7
        out[i] = float(std::copysign((std::pow(1 + mu, std::fabs(q)) - 1) / mu, q));
    }
    return out;
}

std::vector<float> telephoneChannel(const std::vector<float>& mono16k) {
    if (mono16k.empty()) return mono16k;
    constexpr int kPhoneRate = 8000;
    std::vector<float> narrow = resample(mono16k, kModelSampleRate, kPhoneRate);
    // Fourth order each side (two cascaded sections): a handset's response, not a brick wall.
    for (int i = 0; i < 2; ++i) Biquad::butterworth(true, 300.0, kPhoneRate).run(narrow);
    for (int i = 0; i < 2; ++i) Biquad::butterworth(false, 3400.0, kPhoneRate).run(narrow);
    narrow = muLawRoundTrip(narrow);
    std::vector<float> wide = resample(narrow, kPhoneRate, kModelSampleRate);
    wide.resize(mono16k.size(), 0.f);  // 2n/2 may differ by one sample from n
    return wide;
}

}  // namespace parley
