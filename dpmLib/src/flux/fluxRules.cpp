// Particle inflow and outflow rules: drains flag the particles near their face, feeds place new ones.
#include "dpm/flux/fluxRules.hpp"
#include "dpm/core/error.hpp"
#include "dpm/core/geometry.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace dpm {

namespace {

std::uint64_t splitmix64(std::uint64_t x)
{
    x += 0x9e3779b97f4a7c15ULL;
    x = (x ^ (x >> 30))*0xbf58476d1ce4e5b9ULL;
    x = (x ^ (x >> 27))*0x94d049bb133111ebULL;
    return x ^ (x >> 31);
}

//- The area of the rule's face (2-D: its length times the slab's depth).
double faceArea(const Settings& s, const FluxRuleSettings& r)
{
    double a = 1;
    for (int d = 0; d < s.domain.dimension; ++d) if (d != r.axis) a *= s.domain.hi[d] - s.domain.lo[d];
    return s.domain.dimension == 2 ? a*r.depth : a;
}

double measure(int D, double R) { return D == 2 ? M_PI*R*R : 4.0/3.0*M_PI*R*R*R; }

//- The feed's zone for particle centres along its axis: [lo, hi].
std::pair<double, double> zoneAlong(const Settings& s, const FluxRuleSettings& r, double R)
{
    const double lo = s.domain.lo[r.axis], hi = s.domain.hi[r.axis], t = r.zone*2*R;
    return r.hi ? std::pair<double, double>{hi - t + R, hi - R} : std::pair<double, double>{lo + R, lo + t - R};
}

} // namespace

template<int D>
FluxRules<D>::FluxRules(const Settings& s)
:
    settings_(s), interval_(s.fluxInterval > 0 ? s.fluxInterval : 10*s.deltaT)
{
    for (const auto& r : s.fluxRules)
    {
        std::ostringstream os;
        const std::string what = std::string(r.feed ? "particle feed " : "particle drain ") + r.name;
        const bool known = r.species >= 0 && r.species < static_cast<int>(s.species.size());
        if (r.axis < 0 || r.axis >= D || s.domain.periodic[r.axis])
            os << what << ": its face must be a wall of the box (axis " << r.axis << ")";
        else if (!(r.zone > (r.feed ? 1 : 0)))
            os << what << ": zone = " << r.zone << " diameters must be > " << (r.feed ? 1 : 0);
        else if (r.feed && !known) os << what << ": species " << r.species << " is not one of the case's";
        else if (r.feed && !r.recycle.empty() && !(r.maxOwed >= 0))
            os << what << ": maxOwed = " << r.maxOwed << " must be >= 0 (a fraction of the particles present)";
        else if (r.feed && !r.recycle.empty()) {}     // the drain is checked below, once every rule is known
        else if (r.feed && !(r.massFlux > 0)) os << what << ": massFlux = " << r.massFlux << " kg/(m2 s) must be > 0";
        else if (r.feed && D == 2 && !(r.depth > 0)) os << what << ": a 2-D feed needs the slab's depth (m) for its area";
        else if (r.feed)
        {
            // the zone's room for centres over one particle's measure, at a random packing of 0.5
            const double R = s.species[r.species].radius, m = s.species[r.species].density*sphereVolumeOfRadius(R);
            const auto [a, b] = zoneAlong(s, r, R);
            double room = std::max(b - a, 0.0) + 2*R;
            for (int d = 0; d < D; ++d) if (d != r.axis) room *= s.domain.hi[d] - s.domain.lo[d];
            const double fits = 0.5*room/measure(D, R), needed = r.massFlux*faceArea(s, r)*interval_/m;
            if (needed > fits)
                os << what << ": " << needed << " particles per exchange (massFlux " << r.massFlux << " kg/(m2 s) every "
                   << interval_ << " s) do not fit in its zone, which holds about " << fits
                   << " at a packing of 0.5: raise zone (" << r.zone << " diameters) or lower fluxInterval";
        }
        if (!os.str().empty()) throw Error(os.str());
        rules_.push_back(Rule{r, 0.0, 0, -1, {}});
    }
    for (auto& rule : rules_)
    {
        if (rule.s.recycle.empty()) continue;
        std::string drains;
        for (std::size_t k = 0; k < rules_.size(); ++k)
        {
            if (rules_[k].s.feed) continue;
            drains += (drains.empty() ? "" : ", ") + rules_[k].s.name;
            if (rules_[k].s.name == rule.s.recycle) rule.drain = static_cast<int>(k);
        }
        if (rule.drain < 0)
            throw Error("particle feed " + rule.s.name + ": recycle " + rule.s.recycle + " is not a drain of the case;"
                        " its drains: " + (drains.empty() ? "none" : drains));
        rule.owed.assign(s.species.size(), 0.0);
    }
}

template<int D>
double FluxRules<D>::uniform(Rule& r)
{
    return static_cast<double>(splitmix64(r.s.seed*0x100000001b3ULL ^ r.draws++) >> 11)*0x1.0p-53;
}

template<int D>
bool FluxRules<D>::inZone(const FluxRuleSettings& r, const ParticleStore<D>& p, std::size_t i, double T) const
{
    const double x = p.positionAt(r.axis, i, T), t = r.zone*2*p.radius[i];
    return r.hi ? x > settings_.domain.hi[r.axis] - t : x < settings_.domain.lo[r.axis] + t;
}

template<int D>
std::vector<char> FluxRules<D>::leaving(const ParticleStore<D>& p, double T) const
{
    std::vector<char> out(p.size(), 0);
    for (const auto& rule : rules_)
    {
        if (rule.s.feed) continue;
        for (std::size_t i = 0; i < p.size(); ++i) out[i] |= inZone(rule.s, p, i, T);
    }
    return out;
}

template<int D>
long FluxRules<D>::place(Rule& rule, int k, long n, Near& near, ParticleStore<D>& out, double T)
{
    const auto& r = rule.s;
    const Species& sp = settings_.species[k];
    const double R = sp.radius;
    const auto [a, b] = zoneAlong(settings_, r, R);
    long placed = 0, tries = 0;
    while (placed < n && ++tries <= 1000*(n + 1))
    {
        std::array<double, D> c{};
        for (int d = 0; d < D; ++d)
            c[d] = d == r.axis ? a + (b - a)*uniform(rule)
                               : settings_.domain.lo[d] + R + (settings_.domain.hi[d] - settings_.domain.lo[d] - 2*R)*uniform(rule);
        bool free = true;
        for (const auto& [q, rq] : near)
        {
            double d2 = 0;
            for (int d = 0; d < D; ++d) d2 += (q[d] - c[d])*(q[d] - c[d]);
            if (d2 < (R + rq)*(R + rq)*(1 + 1e-9)) { free = false; break; }
        }
        if (!free) continue;
        std::array<double, D> v{};
        for (int d = 0; d < D; ++d) v[d] = r.velocity[d];
        out.add(c, v, R, sp.density, k, T);
        near.emplace_back(c, R);
        ++placed;
    }
    return placed;
}

template<int D>
void FluxRules<D>::recycle(Rule& rule, const ParticleStore<D>& p, double T, const std::vector<char>& leave,
                           Near& near, ParticleStore<D>& out)
{
    for (std::size_t i = 0; i < p.size(); ++i)
    {
        if (!leave[i]) continue;
        int first = -1;                               // the first drain whose zone holds particle i
        for (std::size_t k = 0; k < rules_.size() && first < 0; ++k)
            if (!rules_[k].s.feed && inZone(rules_[k].s, p, i, T)) first = static_cast<int>(k);
        if (first == rule.drain) rule.owed[p.species[i]] += 1;
    }
    double owed = 0;
    for (std::size_t k = 0; k < rule.owed.size(); ++k)
    {
        rule.owed[k] -= static_cast<double>(place(rule, static_cast<int>(k), std::lround(rule.owed[k]), near, out, T));
        owed += rule.owed[k];
    }
    owedMost_ = std::max(owedMost_, this->owed());
    const double limit = std::max(10.0, rule.s.maxOwed*static_cast<double>(p.size()));
    if (owed > limit)
    {
        std::ostringstream os;
        os << "particle feed " << rule.s.name << " (recycle " << rule.s.recycle << "): " << owed << " drained particles"
           << " found no free spot in its zone at t = " << T << " s (more than " << limit << ", max(10, maxOwed "
           << rule.s.maxOwed << " x the " << p.size() << " present)): its zone is packed; raise zone (" << rule.s.zone
           << " diameters) or maxOwed, feed through another face, or raise the velocity away from the face";
        throw Error(os.str());
    }
}

template<int D>
double FluxRules<D>::owed() const
{
    double n = 0;
    for (const auto& r : rules_) for (double k : r.owed) n += k;
    return n;
}

template<int D>
bool FluxRules<D>::recycles() const
{
    return std::any_of(rules_.begin(), rules_.end(), [](const Rule& r) { return !r.s.recycle.empty(); });
}

template<int D>
ParticleStore<D> FluxRules<D>::arriving(const ParticleStore<D>& p, double T, const std::vector<char>& leave)
{
    ParticleStore<D> out;
    out.enableRotation(p.rotating);
    for (auto& rule : rules_)
    {
        if (!rule.s.feed) continue;
        const auto& r = rule.s;
        const double R = settings_.species[r.species].radius;
        double reach = R;                             // the largest radius the rule may place
        if (!r.recycle.empty()) for (const auto& sp : settings_.species) reach = std::max(reach, sp.radius);
        const double t = r.zone*2*reach, face = r.hi ? settings_.domain.hi[r.axis] : settings_.domain.lo[r.axis];
        const double lo = r.hi ? face - t : face, hi = r.hi ? face : face + t;   // every centre the rule may place
        // the particles near the zone (centre, radius), which a new one must not overlap
        Near near;
        for (std::size_t i = 0; i < p.size(); ++i)
        {
            const double x = p.positionAt(r.axis, i, T);
            if (x > lo - reach - p.radius[i] && x < hi + reach + p.radius[i])
            {
                std::array<double, D> c{};
                for (int d = 0; d < D; ++d) c[d] = p.positionAt(d, i, T);
                near.emplace_back(c, p.radius[i]);
            }
        }
        if (!r.recycle.empty()) { recycle(rule, p, T, leave, near, out); continue; }
        const double m = settings_.species[r.species].density*sphereVolumeOfRadius(R);
        rule.carry += r.massFlux*faceArea(settings_, r)*interval_/m;
        const long n = static_cast<long>(std::floor(rule.carry));
        rule.carry -= static_cast<double>(n);
        const long placed = place(rule, r.species, n, near, out, T);
        if (placed < n)
            throw Error("particle feed " + r.name + ": placed " + std::to_string(placed) + " of " + std::to_string(n)
                        + " particles in " + std::to_string(1000*(n + 1)) + " tries at t = " + std::to_string(T)
                        + " s: its zone is full (the particles fed earlier have not left it): lower massFlux or"
                          " raise zone or the velocity away from the face");
    }
    return out;
}

template<int D>
void FluxRules<D>::save(StateSink& w, const std::string& prefix) const
{
    for (const auto& r : rules_)
    {
        std::vector<double> v{r.carry, static_cast<double>(r.draws)};
        v.insert(v.end(), r.owed.begin(), r.owed.end());
        w.put(prefix + "flux.rule." + r.s.name + ".state", v);
    }
}

template<int D>
void FluxRules<D>::restore(const StateSource& src, const std::string& prefix)
{
    for (auto& r : rules_)
    {
        const std::string k = prefix + "flux.rule." + r.s.name + ".state";
        if (!src.has(k)) throw Error("state file " + src.path() + ": saved without particle rule " + r.s.name);
        const std::vector<double> v = src.get(k);
        if (v.size() != 2 + r.owed.size())
            throw Error("state file " + src.path() + ": " + k + " needs " + std::to_string(2 + r.owed.size()) + " values"
                        " (carry, draws" + (r.owed.empty() ? "" : ", the particles owed per species") + "), has "
                        + std::to_string(v.size()));
        r.carry = v[0];
        r.draws = static_cast<std::uint64_t>(v[1]);
        std::copy(v.begin() + 2, v.end(), r.owed.begin());
    }
}

template class FluxRules<2>;
template class FluxRules<3>;

} // namespace dpm
