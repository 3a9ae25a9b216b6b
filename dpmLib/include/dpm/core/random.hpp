// Seeded, platform-independent random numbers (uniform and normal) for reproducible set-ups.
#pragma once
#include <cmath>
#include <cstdint>
#include <random>

namespace dpm {

//- mt19937_64 is specified bit for bit by the standard; the distributions are
//  written here (the standard library's are implementation-defined), so a seed
//  gives the same particles with any compiler.
class Random
{
public:
    explicit Random(std::uint64_t seed) : engine_(seed) {}
    double uniform() { return static_cast<double>(engine_() >> 11)*0x1.0p-53; }
    double uniform(double a, double b) { return a + (b - a)*uniform(); }
    double normal()
    {
        if (hasSpare_) { hasSpare_ = false; return spare_; }
        double u1 = uniform();
        while (u1 <= 0.0) u1 = uniform();
        const double u2 = uniform(), rad = std::sqrt(-2.0*std::log(u1));
        spare_ = rad*std::sin(2.0*M_PI*u2);
        hasSpare_ = true;
        return rad*std::cos(2.0*M_PI*u2);
    }
    std::uint64_t below(std::uint64_t n) { return engine_() % n; }

private:
    std::mt19937_64 engine_;
    double spare_ = 0;
    bool hasSpare_ = false;
};

} // namespace dpm
