#pragma once
// Deterministic random numbers for the synthetic corpus. std::mt19937_64 is specified bit-exactly
// by the standard, its distributions are not, so the distributions here are our own: the same
// seed gives the same corpus with every compiler and standard library.
#include <cstdint>
#include <random>
#include <string>

namespace parley::synth {

// SplitMix64 finaliser: mixes a seed with stream tags so that every (speaker, sentence, purpose)
// gets an independent, order-free stream.
std::uint64_t mixSeed(std::uint64_t seed, std::uint64_t a = 0, std::uint64_t b = 0, std::uint64_t c = 0);
std::uint64_t hashTag(const std::string& tag);  // FNV-1a, stable across platforms

class Rng {
public:
    explicit Rng(std::uint64_t seed) : engine_(seed) {}

    double uniform();  // [0, 1), 53 random bits
    double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
    double normal();  // standard normal (Box-Muller)
    double normal(double mean, double sd) { return mean + sd * normal(); }
    double exponential(double rate);  // waiting time of a Poisson process
    int index(int count);             // uniform in [0, count)
    // Normal clipped to [mean - limit*sd, mean + limit*sd] so identities stay plausible.
    double clippedNormal(double mean, double sd, double limit = 2.0);

private:
    std::mt19937_64 engine_;
    bool haveSpare_ = false;
    double spare_ = 0.0;
};

}  // namespace parley::synth
