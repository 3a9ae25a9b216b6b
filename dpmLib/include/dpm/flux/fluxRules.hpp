// Particle inflow and outflow rules: which particles leave through a face, which arrive at one.
#pragma once
#include "dpm/core/particles.hpp"
#include "dpm/core/settings.hpp"
#include "dpm/core/state.hpp"

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace dpm {

//- The rules of a case, applied every Settings::fluxInterval by Simulation::exchange: the drains'
//  flags, then the feeds' arrivals (none overlapping a particle, a wall or each other). A feed
//  carries the fraction of a particle it owes to the next exchange; its random stream is a
//  counter (splitmix64 of seed and draw), so that its state is two numbers (a recycling feed's
//  also the particles per species it still owes).
template<int D>
class FluxRules
{
public:
    //- Checks every rule (face, zone, flux, that a feed's particles per exchange fit in its zone
    //  at a random packing of 0.5 of the zone: a dpm::Error with the numbers and the setting to
    //  change otherwise).
    explicit FluxRules(const Settings& s);
    bool empty() const { return rules_.empty(); }
    double interval() const { return interval_; }
    //- One flag per particle of p (positions at time T): those in a drain's zone.
    std::vector<char> leaving(const ParticleStore<D>& p, double T) const;
    //- The particles the feeds add at time T (p: the store at T; leave: leaving(p, T), whose
    //  particles a recycling feed feeds back, each to the first drain whose zone holds it).
    //  Arrivals avoid every particle of p, the leaving ones too (a recycled particle may
    //  arrive where it left only once it has left). A recycling feed places what finds room
    //  and owes the rest to the next exchange; owing more than max(10, maxOwed x the particles
    //  of p) stops the run.
    ParticleStore<D> arriving(const ParticleStore<D>& p, double T, const std::vector<char>& leave);
    //- The particles the recycling feeds owe now, and the most they owed at once in this run.
    double owed() const;
    double owedMost() const { return owedMost_; }
    bool recycles() const;
    //- Restart entries by name: flux.rule.<name>.state (carry, draws).
    void save(StateSink& w, const std::string& prefix) const;
    void restore(const StateSource& r, const std::string& prefix);

private:
    struct Rule
    {
        FluxRuleSettings s;
        double carry = 0;
        std::uint64_t draws = 0;
        int drain = -1;                   // recycle: the index of the drain's rule
        std::vector<double> owed;         // recycle: particles per species not placed yet
    };
    using Near = std::vector<std::pair<std::array<double, D>, double>>;
    double uniform(Rule& r);
    bool inZone(const FluxRuleSettings& r, const ParticleStore<D>& p, std::size_t i, double T) const;
    //- Places up to n particles of species k in the rule's zone, avoiding near (which grows);
    //  the number placed: n, or fewer after 1000 (n + 1) tries.
    long place(Rule& rule, int k, long n, Near& near, ParticleStore<D>& out, double T);
    void recycle(Rule& rule, const ParticleStore<D>& p, double T, const std::vector<char>& leave,
                 Near& near, ParticleStore<D>& out);
    const Settings& settings_;
    std::vector<Rule> rules_;
    double interval_;
    double owedMost_ = 0;
};

} // namespace dpm
