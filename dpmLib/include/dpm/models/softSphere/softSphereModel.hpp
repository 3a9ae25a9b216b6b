// The softSphere particle model: time-driven DEM (linear or Hertz spring-dashpot, Cundall-Strack) sub-stepped within DT.
#pragma once
#include "dpm/core/box.hpp"
#include "dpm/models/particleModel.hpp"
#include "dpm/models/softSphere/contactLaw.hpp"
#include "dpm/models/softSphere/contactList.hpp"

#include <array>
#include <string>
#include <vector>

namespace dpm {

//- Within each DT (after the force kicks of eq. 2.34, as for hard spheres) the contact
//  forces of contactLaw.hpp (normalLaw linear or hertz) are integrated with velocity Verlet (kick-drift-kick) in
//  sub-steps of the shortest contact time / stepsPerContact. Dissipation is what the
//  dashpots take (gamma_n v_n^2 per unit time) and what Coulomb sliding removes from the
//  tangential springs; the springs' energy is storedEnergy(); whatever else the energy
//  budget misses is the integrator's error (second order in the sub-step).
template<int D>
class SoftSphereModel final : public ParticleModel<D>
{
public:
    static constexpr const char* typeName = "softSphere";
    SoftSphereModel(ParticleStore<D>& particles, const Settings& s, double startTime);
    std::string type() const override { return typeName; }
    std::string description() const override;
    void advanceTo(double tEnd) override;
    const EngineStats& stats() const override { return stats_; }
    double storedEnergy() const override;
    bool overlapsAllowed() const override { return true; }
    std::vector<std::pair<std::string, double>> figures() const override;
    void save(StateSink& w, const std::string& prefix) const override;
    void restore(const StateSource& r, const std::string& prefix, double time) override;
    //- Not built: the contact list and its springs would have to follow the particles
    //  (docs/design/particleFlux.md); throws dpm::Error saying so.
    void reseat(const std::vector<std::size_t>& keep, double time) override;
    //- A hardSphere state too: its particles never overlap, so the contacts start afresh.
    bool restoresFrom(const std::string& savedType) const override
    {
        return savedType == typeName || savedType == "hardSphere";
    }
    double subStep() const { return dt_; }
    double contactTime() const { return tc_; }
    //- kn (linear) or the Hertz law's secant stiffness at impactVelocity's elastic overlap.
    double equivalentStiffness() const;

private:
    //- Contact forces and torques at the positions and velocities now; dissipation over
    //  `acting`, the time these forces act (a sub-step; half of one at the very start).
    void computeForces(double acting);
    //- One pair's force (on i; j gets minus it), torque arm term n x F_t, dissipation and
    //  whether its contact began, computed without touching shared state, so that pairs
    //  run in parallel and are summed in list order: bit-identical for any thread count.
    struct PairResult
    {
        std::array<double, 3> f{}, nf{};
        double normal = 0, tangential = 0, overlap = 0;
        bool touching = false, began = false;
    };
    PairResult pairForce(PairContact& c, double acting) const;
    void addPair(const PairContact& c, const PairResult& r);
    void wallForce(std::size_t i, int w, double acting);
    void kick(double h);
    void drift(double h);
    //- A dpm::Error naming particle a and particle b (b >= 0) or wall -1 - b beyond overlapLimit.
    void checkOverlap(double delta, double diameter, long a, long b) const;

    ParticleStore<D>& p_;
    Settings s_;
    Box<D> box_;
    ContactLaw pp_, pw_;
    double tc_ = 0, dt_ = 0, time_ = 0, maxOverlap_ = 0;
    std::array<std::vector<double>, D> F_;
    std::array<std::vector<double>, rotationComponents<D>> T_;
    ContactList<D> list_;
    std::array<std::vector<std::array<double, 3>>, 2*D> wallXi_;
    std::array<std::vector<char>, 2*D> wallTouching_;
    std::array<std::array<double, 3>, 6> wallForce_{};
    //- Velocities and spins at the force evaluation: the half-step ones advanced by the
    //  last forces over the half step (second order for the dashpots and springs).
    std::array<std::vector<double>, D> vAt_;
    std::array<std::vector<double>, rotationComponents<D>> wAt_;
    EngineStats stats_;
    //- The threads' touching pairs of a sub-step (the pair's index in the list, its result).
    struct TouchingPair { long pair; PairResult result; };
    std::vector<std::vector<TouchingPair>> touchingOf_;
    bool forcesValid_ = false;
};

} // namespace dpm
