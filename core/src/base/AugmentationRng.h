#pragma once
// The random numbers of audio augmentation. std::mt19937_64 is specified bit-exactly by the
// standard, its distributions are not, so the uniform and normal draws here are our own: the
// same seed gives the same augmented audio with every standard library. (The synthetic corpus
// has the same kind of generator in parley_synth, which the data layer cannot depend on.)
#include <cmath>
#include <cstdint>
#include <random>

namespace parley::augment {

inline std::uint64_t splitmix(std::uint64_t x) {
    x += 0x9e3779b97f4a7c15ULL;
    x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
    x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
    return x ^ (x >> 31);
}

// Independent streams of one seed, one per effect, so the draws of one effect never depend on
// whether another was used.
inline std::uint64_t stream(std::uint64_t seed, std::uint64_t tag) {
    return splitmix(splitmix(seed) ^ (tag * 0x2545f4914f6cdd1dULL));
}

class Rng {
public:
    explicit Rng(std::uint64_t seed) : engine_(seed) {}
    double uniform() { return double(engine_() >> 11) * (1.0 / 9007199254740992.0); }  // [0, 1)
    double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
    bool chance(double p) { return uniform() < p; }
    std::size_t index(std::size_t count) { return std::min(count - 1, std::size_t(uniform() * double(count))); }
    double normal() {  // Box-Muller, both values used
        if (haveSpare_) {
            haveSpare_ = false;
            return spare_;
        }
        const double u1 = std::max(uniform(), 1e-300), u2 = uniform();
        const double r = std::sqrt(-2.0 * std::log(u1)), a = 6.283185307179586 * u2;
        spare_ = r * std::sin(a);
        haveSpare_ = true;
        return r * std::cos(a);
    }

private:
    std::mt19937_64 engine_;
    bool haveSpare_ = false;
    double spare_ = 0;
};

}  // namespace parley::augment
