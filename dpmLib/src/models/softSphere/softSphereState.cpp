// The softSphere model's stored spring energy, its figures for log and summary, and its restart state.
#include "dpm/models/softSphere/softSphereModel.hpp"
#include "dpm/core/error.hpp"
#include "dpm/core/geometry.hpp"

#include <cmath>
#include <sstream>

namespace dpm {

template<int D>
std::string SoftSphereModel<D>::description() const
{
    std::ostringstream os;
    os << "softSphere: ";
    if (pp_.law == NormalLaw::hertz)
        os << "Hertz, E* = " << pp_.eStar << " Pa, damping alpha = " << pp_.alpha << " (particles), "
           << pw_.alpha << " (walls), equivalent linear kn = " << equivalentStiffness() << " N/m at "
           << s_.softSphere.impactVelocity << " m/s";
    else
        os << "kn = " << pp_.kn << " N/m";
    os << ", kt/kn = " << pp_.ktOverKn << " (particles), "
       << pw_.ktOverKn << " (walls), shortest contact time " << tc_ << " s, sub-step " << dt_
       << " s (" << std::lround(s_.deltaT/dt_) << " per DT)";
    return os.str();
}

template<int D>
std::vector<std::pair<std::string, double>> SoftSphereModel<D>::figures() const
{
    return {{"normalStiffness", equivalentStiffness()}, {"contactTime", tc_}, {"subStep", dt_},
            {"maxOverlapFraction", maxOverlap_}, {"subSteps", static_cast<double>(stats_.subSteps)}};
}

//- kn of the linear law, or Hertz's secant stiffness F_n/delta at the elastic maximum overlap
//  of a head-on impact of two particles of the first species at impactVelocity.
template<int D>
double SoftSphereModel<D>::equivalentStiffness() const
{
    if (pp_.law == NormalLaw::linear) return pp_.kn;
    const Species& sp = s_.species[0];
    const double m = 0.5*sp.density*sphereVolumeOfRadius(sp.radius), r = 0.5*sp.radius;
    const double delta = pp_.elasticMaxOverlap(m, r, s_.softSphere.impactVelocity);
    return pp_.normal(delta, 0, m, r).force/delta;
}

template<int D>
double SoftSphereModel<D>::storedEnergy() const
{
    double e = 0;
    for (const PairContact& c : list_.pairs())
    {
        if (!c.touching) continue;
        double r2 = 0;
        for (int d = 0; d < D; ++d) { const double x = box_.minImage(d, p_.r[d][c.i] - p_.r[d][c.j]); r2 += x*x; }
        const double delta = p_.radius[c.i] + p_.radius[c.j] - std::sqrt(r2);
        double xi2 = 0;
        for (double x : c.xi) xi2 += x*x;
        const double x = std::max(delta, 0.0), rEff = p_.radius[c.i]*p_.radius[c.j]/(p_.radius[c.i] + p_.radius[c.j]);
        const double m = p_.mass[c.i]*p_.mass[c.j]/(p_.mass[c.i] + p_.mass[c.j]);
        e += pp_.elasticEnergy(x, rEff) + pp_.springEnergy(pp_.ktOverKn*pp_.normal(x, 0, m, rEff).stiffness, xi2);
    }
    for (int w = 0; w < 2*D; ++w)
    {
        if (!box_.hasWall(w)) continue;
        for (std::size_t i = 0; i < p_.size(); ++i)
        {
            if (!wallTouching_[w][i]) continue;
            const double delta = std::max(p_.radius[i] - box_.wallDistance(w, p_.r[w/2][i]), 0.0);
            double xi2 = 0;
            for (double x : wallXi_[w][i]) xi2 += x*x;
            const double R = p_.radius[i];
            e += pw_.elasticEnergy(delta, R) + pw_.springEnergy(pw_.ktOverKn*pw_.normal(delta, 0, p_.mass[i], R).stiffness, xi2);
        }
    }
    return e;
}

template<int D>
void SoftSphereModel<D>::save(StateSink& w, const std::string& prefix) const
{
    stats_.save(w, prefix + "engine.");
    for (int d = 0; d < D; ++d) w.put(prefix + "force" + std::to_string(d), F_[d]);
    for (std::size_t k = 0; k < T_.size(); ++k) w.put(prefix + "torque" + std::to_string(k), T_[k]);
    std::vector<std::int64_t> ij;
    std::vector<double> xi;
    for (const PairContact& c : list_.pairs())
    {
        if (!c.touching) continue;
        ij.push_back(c.i);
        ij.push_back(c.j);
        xi.insert(xi.end(), c.xi.begin(), c.xi.end());
    }
    w.putInts(prefix + "contact.pairs", ij);
    w.put(prefix + "contact.xi", xi);
    for (int k = 0; k < 2*D; ++k)
    {
        std::vector<double> wx;
        for (const auto& x : wallXi_[k]) wx.insert(wx.end(), x.begin(), x.end());
        w.put(prefix + "wall" + std::to_string(k) + ".xi", wx);
        w.putInts(prefix + "wall" + std::to_string(k) + ".touching",
                  std::vector<std::int64_t>(wallTouching_[k].begin(), wallTouching_[k].end()));
    }
    w.put(prefix + "maxOverlapFraction", maxOverlap_);
    w.putInts(prefix + "forcesValid", {forcesValid_ ? 1 : 0});
}

template<int D>
void SoftSphereModel<D>::restore(const StateSource& r, const std::string& prefix, double time)
{
    time_ = time;
    stats_.restore(r, prefix + "engine.");
    const std::size_t n = p_.size();
    if (!r.has(prefix + "contact.pairs"))      // a hardSphere state: no contact yet
    {
        list_ = ContactList<D>();
        for (auto& f : F_) f.assign(n, 0.0);
        for (auto& t : T_) t.assign(p_.rotating ? n : 0, 0.0);
        for (int w = 0; w < 2*D; ++w) { wallXi_[w].assign(n, {}); wallTouching_[w].assign(n, 0); }
        maxOverlap_ = 0;
        forcesValid_ = false;
        return;
    }
    auto array = [&](const std::string& name, std::size_t size)
    {
        std::vector<double> v = r.get(prefix + name);
        if (v.size() != size) throw Error("state file " + r.path() + ": " + prefix + name + " has the wrong size");
        return v;
    };
    for (int d = 0; d < D; ++d) F_[d] = array("force" + std::to_string(d), n);
    for (std::size_t k = 0; k < T_.size(); ++k) T_[k] = array("torque" + std::to_string(k), p_.rotating ? n : 0);
    const std::vector<std::int64_t> ij = r.ints(prefix + "contact.pairs");
    const std::vector<double> xi = array("contact.xi", 3*(ij.size()/2));
    list_ = ContactList<D>();
    list_.build(p_, box_, s_.neighbourList.skin);
    std::size_t k = 0;
    for (PairContact& c : list_.pairs())
    {
        if (k < ij.size() && c.i == ij[k] && c.j == ij[k + 1])
        {
            c.touching = true;
            for (int a = 0; a < 3; ++a) c.xi[a] = xi[3*(k/2) + a];
            k += 2;
        }
    }
    if (k != ij.size()) throw Error("state file " + r.path() + ": a saved contact is no longer a listed pair");
    for (int w = 0; w < 2*D; ++w)
    {
        const std::vector<double> wx = array("wall" + std::to_string(w) + ".xi", 3*n);
        const std::vector<std::int64_t> touching = r.ints(prefix + "wall" + std::to_string(w) + ".touching");
        if (touching.size() != n) throw Error("state file " + r.path() + ": wall contacts of another particle count");
        for (std::size_t i = 0; i < n; ++i)
        {
            wallTouching_[w][i] = static_cast<char>(touching[i]);
            for (int a = 0; a < 3; ++a) wallXi_[w][i][a] = wx[3*i + a];
        }
    }
    maxOverlap_ = r.scalar(prefix + "maxOverlapFraction");
    const std::vector<std::int64_t> valid = r.ints(prefix + "forcesValid");
    forcesValid_ = !valid.empty() && valid[0] != 0;
}

#define DPM_SOFT_SPHERE_STATE(D) \
    template std::string SoftSphereModel<D>::description() const; \
    template std::vector<std::pair<std::string, double>> SoftSphereModel<D>::figures() const; \
    template double SoftSphereModel<D>::storedEnergy() const; \
    template double SoftSphereModel<D>::equivalentStiffness() const; \
    template void SoftSphereModel<D>::save(StateSink&, const std::string&) const; \
    template void SoftSphereModel<D>::restore(const StateSource&, const std::string&, double);
DPM_SOFT_SPHERE_STATE(2)
DPM_SOFT_SPHERE_STATE(3)
#undef DPM_SOFT_SPHERE_STATE

} // namespace dpm
