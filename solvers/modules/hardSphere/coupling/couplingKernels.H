// The coupling kernels by name, and the wall time spent in each (summary.json's split of couplingWallTime).
#ifndef couplingKernels_H
#define couplingKernels_H

#include <array>
#include <chrono>
#include <cstddef>

namespace Foam
{

//- The parts of the coupling a step runs, in the order it runs them.
enum class couplingKernel
{
    pressureGradient,   // the cell pressure gradient (the cell form's -Vp grad p, the rows' columns)
    voidFraction,       // exact particle-cell overlaps, the 2-D transform, alpha
    gridWeights,        // each particle's interpolation (and face) weights
    dragCoefficients,   // gas values at the particles, the drag law, the gas's drag fields
    particleForces      // drag and -Vp grad p on the particles, the exchange balance
};

//- One list of the kernels and the summary key of each, in couplingKernel's order.
inline constexpr std::array<const char*, 5> couplingKernelKeys
{
    "pressureGradientWallTime", "voidFractionWallTime", "gridWeightsWallTime",
    "dragCoefficientsWallTime", "particleForcesWallTime"
};

//- Wall seconds per kernel since the run (not the case's history) started.
class couplingTimes
{
public:
    using clock = std::chrono::steady_clock;

    void add(couplingKernel k, clock::time_point since)
    { seconds_[index(k)] += std::chrono::duration<double>(clock::now() - since).count(); }

    //- The k-th kernel's, in couplingKernelKeys' order.
    double seconds(std::size_t k) const { return seconds_[k]; }

    double total() const
    {
        double s = 0;
        for (double t : seconds_) s += t;
        return s;
    }

private:
    static std::size_t index(couplingKernel k) { return static_cast<std::size_t>(k); }
    std::array<double, couplingKernelKeys.size()> seconds_{};
};

} // End namespace Foam

#endif
