// Event-engine benchmark: collisions per wall second, cost scaling with N, and the cost of
// re-predicting every event after all velocities change. Prints one `name: value` a line;
// `collisionBenchmark case ...` runs one case once (the side-by-side script's form).
#include "dpm/models/hardSphere/hardSphereModel.hpp"
#include "dpm/models/simulation.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#ifdef _OPENMP
#include <omp.h>
#endif

using namespace dpm;

namespace {

using Clock = std::chrono::steady_clock;
double seconds(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

struct Case
{
    std::string name;
    int dimension;
    long n;
    double phi, e, mu;
    double skin;        // neighbour-list skin in diameters (tuned per density, see README)
};

Settings periodicBox(const Case& c, InitialFill& fill)
{
    Settings s;
    const double d = 1e-3, R = 0.5*d, T = 1.0;
    s.domain.dimension = c.dimension;
    const double measure = c.n*(c.dimension == 2 ? M_PI*R*R : 4.0/3.0*M_PI*R*R*R)/c.phi;
    const double L = std::pow(measure, 1.0/c.dimension);
    for (int k = 0; k < c.dimension; ++k) { s.domain.hi[k] = L; s.domain.periodic[k] = true; }
    s.species[0] = {"p", R, 1000};
    s.particleParticle = {c.e, c.mu, 0.0};
    s.minco = 0;
    s.neighbourList.skin = c.skin*d;
    fill.nParticles = c.n;
    fill.granularTemperature = T;
    fill.seed = 3;
    return s;
}

//- Collisions per wall second after equilibration; also ns per collision.
template<int D>
double collisionRate(const Case& c, double collisionsPerParticle)
{
    InitialFill fill;
    Settings s = periodicBox(c, fill);
    // one step holds about one collision per particle
    const double vT = 1.0, phiGap = c.phi > 0.6 ? 0.05 : 0.2;
    s.deltaT = phiGap*1e-3/vT;
    Simulation<D> sim(s, generateParticles<D>(s, fill, needsRotation(s)));
    // An inelastic gas cools; rescaling velocities to T = 1 after each step keeps the
    // collisions per step (and so the share of per-step work) the same as elastic.
    auto stepAtConstantT = [&]()
    {
        sim.step();
        if (c.e == 1.0) return;
        auto& p = sim.particles();
        double v2 = 0;
        for (int d = 0; d < D; ++d) for (double v : p.v[d]) v2 += v*v;
        const double scale = std::sqrt(D*p.size()/v2);
        for (int d = 0; d < D; ++d) for (auto& v : p.v[d]) v *= scale;
    };
    while (sim.stats().collisions() < 5*c.n) stepAtConstantT();   // equilibrate
    const long c0 = sim.stats().collisions();
    const auto t0 = Clock::now();
    while (sim.stats().collisions() - c0 < collisionsPerParticle*c.n) stepAtConstantT();
    return (sim.stats().collisions() - c0)/seconds(t0);
}

double rateOf(const Case& c, double perParticle)
{
    return c.dimension == 2 ? collisionRate<2>(c, perParticle) : collisionRate<3>(c, perParticle);
}

//- Wall time of one full re-prediction of every particle's next event (after a
//  velocity change), with the step horizon DT and without any horizon.
void repredictCost(int threads, double& withHorizon, double& noHorizon)
{
#ifdef _OPENMP
    omp_set_num_threads(threads);
#endif
    Case c{"bed", 2, 16000, 0.55, 0.9, 0.0, 0.3};
    InitialFill fill;
    Settings s = periodicBox(c, fill);
    s.deltaT = 1e-4;
    fill.granularTemperature = 0.01;                               // bed-like speeds, 0.1 m/s
    Simulation<2> sim(s, generateParticles<2>(s, fill, false));
    for (int k = 0; k < 20; ++k) sim.step();
    auto best = [&](double horizon)
    {
        std::vector<double> t;
        for (int k = 0; k < 30; ++k)
        {
            const auto t0 = Clock::now();
            dpm::eventEngineOf(sim.model()).predictAll(horizon);
            t.push_back(seconds(t0));
        }
        return *std::min_element(t.begin(), t.end());
    };
    withHorizon = best(sim.time() + s.deltaT);
    noHorizon = best(1e30);
}

double median(std::vector<double> v) { std::sort(v.begin(), v.end()); return v[v.size()/2]; }

} // namespace

//- One case, one run: `collisionBenchmark case <dimension> <phi> <N> <skin/d> <collisions per
//  particle> [e mu]`, printing `collisionsPerSecond: <value>` (bench/edbenchSideBySide.sh).
int oneCase(int argc, char** argv)
{
    if (argc < 7)
    {
        std::fprintf(stderr, "usage: %s case <dimension> <phi> <N> <skin/d> <collisions per particle> [e mu]\n", argv[0]);
        return 1;
    }
    Case c{"case", std::atoi(argv[2]), std::atol(argv[4]), std::atof(argv[3]),
           argc > 7 ? std::atof(argv[7]) : 1.0, argc > 8 ? std::atof(argv[8]) : 0.0, std::atof(argv[5])};
    std::printf("collisionsPerSecond: %.4g\n", rateOf(c, std::atof(argv[6])));
    return 0;
}

//- `collisionBenchmark repredict [threads...]`: only the re-prediction figures (default 1 and 2 threads).
int repredictOnly(int argc, char** argv)
{
    std::vector<int> threads;
    for (int k = 2; k < argc; ++k) threads.push_back(std::atoi(argv[k]));
    if (threads.empty()) threads = {1, 2};
    for (int t : threads)
    {
        double h = 0, nh = 0;
        repredictCost(t, h, nh);
        std::printf("repredictAll_N16000_ms_threads%d_horizonDT: %.4g\n", t, 1e3*h);
        std::printf("repredictAll_N16000_ms_threads%d_noHorizon: %.4g\n", t, 1e3*nh);
    }
    return 0;
}

int main(int argc, char** argv)
{
    if (argc > 1 && std::string(argv[1]) == "case") return oneCase(argc, argv);
    if (argc > 1 && std::string(argv[1]) == "repredict") return repredictOnly(argc, argv);
    const int repeats = argc > 1 ? std::atoi(argv[1]) : 3;
    const bool quick = argc > 2 && std::string(argv[2]) == "quick";
    const double perParticle = quick ? 5 : 20;
#ifdef _OPENMP
    omp_set_num_threads(1);
#endif
    const std::vector<Case> cases = {
        {"disks_phi0.5_elastic", 2, 16000, 0.5, 1.0, 0.0, 0.7},
        {"disks_phi0.7_elastic", 2, 16000, 0.7, 1.0, 0.0, 0.4},
        {"spheres3D_phi0.3_elastic", 3, 16000, 0.3, 1.0, 0.0, 0.5},
        {"disks_phi0.5_e0.9_mu0.2", 2, 16000, 0.5, 0.9, 0.2, 0.7},
    };
    for (const auto& c : cases)
    {
        std::vector<double> r;
        for (int k = 0; k < repeats; ++k) r.push_back(rateOf(c, perParticle));
        std::printf("collisionsPerSecond_%s_min: %.4g\n", c.name.c_str(), *std::min_element(r.begin(), r.end()));
        std::printf("collisionsPerSecond_%s_median: %.4g\n", c.name.c_str(), median(r));
        std::fflush(stdout);
    }
    for (long n : {2000L, 8000L, 32000L, 128000L})
    {
        if (quick && n > 32000) break;
        Case c{"scaling", 2, n, 0.5, 1.0, 0.0, 0.7};
        std::vector<double> r;
        for (int k = 0; k < repeats; ++k) r.push_back(1e9/rateOf(c, perParticle));
        std::printf("nsPerCollision_disks_phi0.5_N%ld_median: %.4g\n", n, median(r));
        std::fflush(stdout);
    }
    for (int threads : {1, 2})
    {
        double h = 0, nh = 0;
        repredictCost(threads, h, nh);
        std::printf("repredictAll_N16000_ms_threads%d_horizonDT: %.4g\n", threads, 1e3*h);
        std::printf("repredictAll_N16000_ms_threads%d_noHorizon: %.4g\n", threads, 1e3*nh);
    }
    return 0;
}
