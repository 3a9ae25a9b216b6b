// softSphere benchmark: particle sub-steps per wall second of a dense periodic gas, 2-D and 3-D,
// 16,000 particles, min and median of repeats. Prints one `name: value` a line.
#include "dpm/models/simulation.hpp"
#include "../tests/unit/testSystems.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <vector>

using namespace dpm;

namespace {

//- Wall seconds of `steps` DT steps of an elastic-rough periodic gas at solids fraction phi.
double run(int D, long N, double phi, int steps, long& subSteps)
{
    InitialFill fill;
    Settings s = dpmTest::periodicGas(D, N, phi, 1e-3, 0.9, 0.2, fill, 0.01);
    s.particleModel = "softSphere";
    s.softSphere.impactVelocity = 0.2;       // the gas's relative speeds (T = 0.01 (m/s)^2)
    s.deltaT = 1e-4;
    s.nThreads = 1;
    auto timeIt = [&](auto& sim)
    {
        sim.step();                                  // lists and first forces
        const auto before = sim.stats().subSteps;
        const auto t0 = std::chrono::steady_clock::now();
        for (int k = 0; k < steps; ++k) sim.step();
        subSteps = sim.stats().subSteps - before;
        return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    };
    if (D == 2)
    {
        Simulation<2> sim = dpmTest::makeSimulation<2>(s, fill);
        return timeIt(sim);
    }
    Simulation<3> sim = dpmTest::makeSimulation<3>(s, fill);
    return timeIt(sim);
}

} // namespace

int main(int argc, char** argv)
{
    const int repeats = argc > 1 ? std::atoi(argv[1]) : 3;
    const long N = 16000;
    for (int D : {2, 3})
    {
        std::vector<double> rates;
        for (int k = 0; k < repeats; ++k)
        {
            long subSteps = 0;
            const double wall = run(D, N, D == 2 ? 0.5 : 0.3, 20, subSteps);  // 260 sub-steps, as LAMMPS runs
            rates.push_back(N*subSteps/wall);
        }
        std::sort(rates.begin(), rates.end());
        std::printf("softSphere_%dD_N%ld_particleSubStepsPerSecond_min: %.4g\n", D, N, rates.front());
        std::printf("softSphere_%dD_N%ld_particleSubStepsPerSecond_median: %.4g\n", D, N, rates[rates.size()/2]);
    }
    return 0;
}
