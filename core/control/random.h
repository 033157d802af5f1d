#pragma once

#include <cmath>
#include <cstdint>
#include <numbers>

namespace bebal {

/// Small, fast, portable PRNG (xoshiro256**, seeded through SplitMix64). Same sequence on every
/// platform and standard library, which std::uniform_real_distribution does not promise.
/// Copyable value type: the whole state is four words, so it can be checkpointed.
class Random {
public:
    /// A generator seeded with `seed` (reseed()).
    explicit Random(std::uint64_t seed = 1) { reseed(seed); }

    /// Seeds from one value; distinct seeds give unrelated streams.
    void reseed(std::uint64_t seed)
    {
        for (auto& word : m_state)
            word = splitMix(seed);
    }
    /// Derives a seed from several values (e.g. SEED, generation, individual, trial).
    [[nodiscard]] static std::uint64_t mix(std::uint64_t a, std::uint64_t b, std::uint64_t c = 0, std::uint64_t d = 0)
    {
        std::uint64_t s = a;
        std::uint64_t h = splitMix(s);
        s = h ^ b;
        h = splitMix(s);
        s = h ^ c;
        h = splitMix(s);
        s = h ^ d;
        return splitMix(s);
    }

    /// Next 64 random bits.
    std::uint64_t next()
    {
        const std::uint64_t result = rotl(m_state[1] * 5, 7) * 9;
        const std::uint64_t t = m_state[1] << 17;
        m_state[2] ^= m_state[0];
        m_state[3] ^= m_state[1];
        m_state[1] ^= m_state[2];
        m_state[0] ^= m_state[3];
        m_state[2] ^= t;
        m_state[3] = rotl(m_state[3], 45);
        return result;
    }
    /// Uniform in [0, 1).
    double uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }
    /// Uniform in [a, b) (a == b gives a).
    double uniform(double a, double b) { return a + (b - a) * uniform(); }
    /// Uniform integer in [0, n), n > 0 (Lemire's multiply-shift, unbiased enough for n ≪ 2^32).
    std::uint64_t below(std::uint64_t n)
    {
        __extension__ typedef unsigned __int128 Wide;
        return static_cast<std::uint64_t>((static_cast<Wide>(next()) * n) >> 64);
    }
    /// Standard normal (Box–Muller; one value per call, deterministic).
    double gaussian()
    {
        // 1 - uniform() is in (0, 1], so the logarithm is finite.
        const double u1 = 1.0 - uniform();
        const double u2 = uniform();
        return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
    }

    /// The four words of the generator's state (for checkpoints).
    [[nodiscard]] const std::uint64_t* state() const { return m_state; }
    /// Restores a state() saved before.
    void setState(const std::uint64_t s[4])
    {
        for (int i = 0; i < 4; ++i)
            m_state[i] = s[i];
    }

private:
    static std::uint64_t rotl(std::uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }
    static std::uint64_t splitMix(std::uint64_t& x)
    {
        std::uint64_t z = (x += 0x9E3779B97F4A7C15ULL);
        z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
        z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
        return z ^ (z >> 31);
    }
    std::uint64_t m_state[4] = {};
};

} // namespace bebal
