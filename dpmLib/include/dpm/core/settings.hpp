// Plain C++ settings of a particle simulation (what dpmProperties is translated into).
#pragma once
#include <array>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

namespace dpm {

//- Collision coefficients of eqs. 2.17-2.19: normal restitution e in [0,1],
//  friction mu >= 0, tangential restitution beta0 in [0,1].
struct CollisionCoefficients
{
    double e = 1.0;
    double mu = 0.0;
    double beta0 = 0.0;
};

//- A particle species: all particles of one species share radius and density.
struct Species
{
    std::string name = "particles";
    double radius = 0.5e-3;
    double density = 1000.0;
};

//- Axis-aligned box; each direction is either periodic or closed by two plane walls.
struct DomainSettings
{
    int dimension = 3;                       // 2: disks in the x-y plane, 3: spheres
    std::array<double, 3> lo{0, 0, 0};
    std::array<double, 3> hi{1, 1, 1};
    std::array<bool, 3> periodic{false, false, false};
};

//- Verlet neighbour lists (section 2.3). A pair is listed when the gap between
//  surfaces is below `skin`. Lists are rebuilt every `updateInterval` and, when
//  `rebuildOnSkinExit`, a particle's own list is remade as soon as it has moved
//  skin/2 since its list was made, which makes missed collisions impossible.
//  Without it a list that was too small is detected at the next rebuild and the
//  run stops.
struct NeighbourListSettings
{
    double skin = 0.5e-3;
    double updateInterval = std::numeric_limits<double>::infinity();
    bool rebuildOnSkinExit = true;
    int capacity = 0;                   // neighbours per particle; 0: close-packing estimate
    //- Steps between re-orderings of the engine's particle storage along a Morton curve
    //  (cache locality; the trajectory is the same for any value); 0: never.
    int sortInterval = 50;
};

//- The softSphere model (softSphereCoeffs): a linear spring-dashpot normal force with its
//  damping from the normal restitution e, a Cundall-Strack tangential spring with Coulomb
//  limit mu whose stiffness reproduces beta0 for a sticking contact, sub-steps per contact.
struct SoftSphereSettings
{
    double kn = 0;                  // normal stiffness (N/m); 0: from maxOverlap at impactVelocity
    double maxOverlap = 0.01;       // target maximum overlap / diameter of a head-on impact ...
    double impactVelocity = 1.0;    // ... at this normal speed (m/s), elastic, equal particles
    int stepsPerContact = 20;       // sub-step = shortest contact time / this
    double tangentialStiffnessRatio = 0;    // kt/kn; 0: from beta0 (see contactLaw.hpp)
    double overlapLimit = 0.1;      // stop when an overlap exceeds this fraction of a diameter
    std::string normalLaw = "linear";   // linear (kn) or hertz (youngsModulus, poissonRatio)
    double youngsModulus = 0;       // hertz: E of particles and walls (Pa)
    double poissonRatio = 0.3;      // hertz: nu
};

//- A particle inflow or outflow rule on one face of the domain box (docs/design/particleFlux.md).
//  drain: particles whose centre lies within `zone` diameters of the face leave. feed: particles
//  of `species` arrive in the zone at `massFlux` (kg per m^2 of the face and s; in 2-D per m^2 of
//  the face times `depth`) moving at `velocity`, at random free spots drawn from `seed`. A feed
//  with `recycle` set feeds, instead of a mass flux, the particles the drain of that name took at
//  the same exchange (each of the species it had; those that find no free spot are owed to the next).
struct FluxRuleSettings
{
    std::string name;
    bool feed = false;                    // false: drain
    int axis = 1;                         // the face: normal along this axis ...
    bool hi = true;                       // ... on the high (true) or low side
    double zone = 2;                      // in diameters of the species (feed) or the largest (drain)
    int species = 0;
    double massFlux = 0;                  // kg/(m^2 s)
    std::array<double, 3> velocity{0, 0, 0};
    double depth = 0;                     // 2-D: the slab's depth (m) the flux's area is counted with
    std::uint64_t seed = 1;
    std::string recycle;                  // feed: the drain whose particles it feeds back; "": massFlux
    double maxOwed = 0.05;                // recycle: stop when more than max(10, this x the particles) are owed
};

//- particleModel auto (models/modelChoice.hpp): the accuracy asked for and what the application
//  knows of the gas (hardSphereFoam: coupled, the distributor's u over u_mf at the start).
struct AutoModelSettings
{
    double accuracy = 0.02;
    bool gas = false;
    double uOverUmf = -1;                 // -1: unknown (no inlet, or set by 0/U's condition)
};

struct Settings
{
    std::string particleModel = "hardSphere";   // models/particleModel.hpp: how particles move in DT
    AutoModelSettings autoModel;          // read when particleModel is auto
    DomainSettings domain;
    std::vector<Species> species{Species{}};
    CollisionCoefficients particleParticle;
    CollisionCoefficients particleWall;
    double minco = 1e-4;                  // normal impact speed below which e = 1 (m/s)
    //- TC model (Luding and McNamara 1998, as DynamO's): a collision of a particle less than
    //  this time after its previous one is elastic in the normal direction (e = 1, friction
    //  kept); 0: off, the exact model. Fewer collisions where contacts endure (issue 10).
    double tcContactDuration = 0;         // s
    NeighbourListSettings neighbourList;
    std::array<double, 3> gravity{0, 0, 0};
    std::array<double, 3> externalAcceleration{0, 0, 0};
    double deltaT = 1e-4;                 // DT of section 2.2 (s)
    double maxCollisionsPerParticleStep = 1e4; // stop as inelastic collapse beyond this
    int nThreads = 0;                     // 0: all available cores
    SoftSphereSettings softSphere;
    std::vector<FluxRuleSettings> fluxRules;  // none: a fixed number of particles
    double fluxInterval = 0;              // s between exchanges; 0: every 10 DT
};

//- How initial particles are placed.
struct InitialFill
{
    enum class Type { randomFill, packedBed, list };
    Type type = Type::randomFill;
    std::array<double, 3> regionLo{0, 0, 0};  // randomFill region (defaults to domain)
    std::array<double, 3> regionHi{0, 0, 0};
    bool regionGiven = false;
    long nParticles = 0;                  // or computed from solidsFraction
    double solidsFraction = 0.0;
    double granularTemperature = 0.0;     // (m/s)^2: <v'^2>/dimension
    double packedGap = 0.01;              // packedBed: gap between lattice neighbours / diameter
    unsigned long seed = 1;
    int species = 0;
    std::vector<std::array<double, 3>> positions, velocities;   // Type::list
};

} // namespace dpm
