#include "parley/synth/Random.h"

#include <algorithm>
#include <cmath>

namespace parley::synth {

namespace {
std::uint64_t splitmix(std::uint64_t x) {
    x += 0x9e3779b97f4a7c15ULL;
    x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
    x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
    return x ^ (x >> 31);
}
}  // namespace

std::uint64_t mixSeed(std::uint64_t seed, std::uint64_t a, std::uint64_t b, std::uint64_t c) {
    std::uint64_t h = splitmix(seed);
    h = splitmix(h ^ a);
    h = splitmix(h ^ (b * 0x2545f4914f6cdd1dULL));
    return splitmix(h ^ (c * 0x9e3779b97f4a7c15ULL));
}

std::uint64_t hashTag(const std::string& tag) {
    std::uint64_t h = 1469598103934665603ULL;
    for (unsigned char ch : tag) h = (h ^ ch) * 1099511628211ULL;
    return h;
}

double Rng::uniform() { return double(engine_() >> 11) * (1.0 / 9007199254740992.0); }

double Rng::normal() {
    if (haveSpare_) {
        haveSpare_ = false;
        return spare_;
    }
    double u1 = uniform(), u2 = uniform();
    if (u1 < 1e-300) u1 = 1e-300;
    const double r = std::sqrt(-2.0 * std::log(u1)), a = 6.283185307179586 * u2;
    spare_ = r * std::sin(a);
    haveSpare_ = true;
    return r * std::cos(a);
}

double Rng::exponential(double rate) { return -std::log(1.0 - uniform()) / rate; }

int Rng::index(int count) { return std::min(count - 1, int(uniform() * count)); }

double Rng::clippedNormal(double mean, double sd, double limit) {
    return mean + sd * std::clamp(normal(), -limit, limit);
}

}  // namespace parley::synth
