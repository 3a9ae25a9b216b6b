// Momentum budget of the particle phase: time-averaged external and wall forces.
#pragma once
#include "dpm/models/simulation.hpp"

#include <array>
#include <string>
#include <utility>
#include <vector>

namespace dpm {

using Vector3 = std::array<double, 3>;

//- Momentum given to the particles so far, by external force and by wall,
//  and the particles' total momentum, at one instant.
struct MomentumSnapshot
{
    double time = 0;
    std::vector<std::pair<std::string, Vector3>> forces;
    std::array<Vector3, 6> walls{};
    Vector3 momentum{};
};

template<int D>
MomentumSnapshot momentumSnapshot(const Simulation<D>& sim);

//- Mean forces between two snapshots (N). Particle-particle collisions conserve
//  momentum, so momentumRate = sum of forces + sum of wall forces, and the
//  residual (the difference) is round-off.
struct ForceBalance
{
    double interval = 0;
    std::vector<std::pair<std::string, Vector3>> forces;
    std::array<Vector3, 6> walls{};
    Vector3 momentumRate{}, residual{};
    //- Sum of the wall forces on walls normal to direction d.
    Vector3 wallsNormalTo(int d) const;
};

ForceBalance meanForces(const MomentumSnapshot& from, const MomentumSnapshot& to);

} // namespace dpm
