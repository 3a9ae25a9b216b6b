// The softSphere model's sub-stepping: kick-drift-kick with linear spring-dashpot and Cundall-Strack contacts.
#include "dpm/models/softSphere/softSphereModel.hpp"
#include "dpm/core/error.hpp"
#include "dpm/core/geometry.hpp"
#include "dpm/engine/collision.hpp"

#include <chrono>
#include <cmath>
#include <sstream>

#ifdef _OPENMP
#include <omp.h>
#endif

namespace dpm {

namespace {

//- Pair loops shorter than this run on one thread: a parallel region costs more than it saves
//  (and far more on a machine whose cores are busy). Only the pair forces are threaded: the
//  per-particle updates (half-step velocities, kick, drift) stream a few arrays with a multiply-add
//  per entry, less work than waking a sleeping thread (nine regions a sub-step made two threads
//  twice as slow as one on the bubbling bed, docs/benchmarks.md).
constexpr long parallelMinimum = 4096;

//- Whether listed pair c is apart (centre distance at least the sum of the radii; no square root):
//  most listed pairs are, and a pair that stops touching loses its spring here. Inline in the
//  pair loops, so that a pair apart costs no call and no result. pairForce's own test, in the same
//  arithmetic (a NaN distance is not apart: pairForce reports it).
template<int D>
inline bool apart(const ParticleStore<D>& p, const Box<D>& box, PairContact& c)
{
    Vec<D> x;
    for (int d = 0; d < D; ++d) x[d] = box.minImage(d, p.r[d][c.i] - p.r[d][c.j]);
    const double Ri = p.radius[c.i], Rj = p.radius[c.j], r2 = x.squaredNorm();
    if (!(r2 >= (Ri + Rj)*(Ri + Rj))) return false;
    if (c.touching) { c.touching = false; c.xi = {}; }
    return true;
}

} // namespace

//- Sub-steps per contact below which the integration is not trusted (refused).
constexpr int minStepsPerContact = 5;

template<int D>
SoftSphereModel<D>::SoftSphereModel(ParticleStore<D>& particles, const Settings& s, double startTime)
:
    p_(particles), s_(s), box_(s.domain), time_(startTime)
{
    const SoftSphereSettings& ss = s.softSphere;
    if (!(ss.stepsPerContact >= 1 && ss.maxOverlap > 0 && ss.impactVelocity > 0 && ss.kn >= 0
          && ss.overlapLimit > 0 && ss.tangentialStiffnessRatio >= 0))
        throw Error("softSphereCoeffs: stepsPerContact >= 1, maxOverlap, impactVelocity, overlapLimit > 0,"
                    " kn, tangentialStiffnessRatio >= 0 (0: derived)");
    // Measured (studies/speedAccuracy/stability.py, the settling bed at 4% overlap): with 1 or 2
    // sub-steps per contact the energy budget closed only to 187% and the bed never came to rest,
    // a silent bad result; 5 gave 3.0%, 20 gave 0.6%.
    if (ss.stepsPerContact < minStepsPerContact)
        throw Error("softSphereCoeffs: stepsPerContact " + std::to_string(ss.stepsPerContact) + " is below "
                    + std::to_string(minStepsPerContact) + ": a contact resolved in fewer sub-steps gains or loses"
                    " energy (a settling bed's budget closed only to 187% with 1 or 2, to 3% with 5, 0.6% with 20)");
    if (normalLawByName(ss.normalLaw) != NormalLaw::hertz && ss.kn == 0 && ss.maxOverlap >= ss.overlapLimit)
        throw Error("softSphereCoeffs: maxOverlap " + std::to_string(ss.maxOverlap) + " is not below overlapLimit "
                    + std::to_string(ss.overlapLimit) + ": an impact at impactVelocity would stop the run; lower"
                    " maxOverlap or raise overlapLimit");
    const Species& sp0 = s.species[0];
    const double m0 = sp0.density*sphereVolumeOfRadius(sp0.radius);
    if (normalLawByName(ss.normalLaw) == NormalLaw::hertz)
    {
        pp_ = ContactLaw::hertz(ss.youngsModulus, ss.poissonRatio, s.particleParticle, ss.tangentialStiffnessRatio);
        pw_ = ContactLaw::hertz(ss.youngsModulus, ss.poissonRatio, s.particleWall, ss.tangentialStiffnessRatio);
    }
    else
    {
        const double kn = ss.kn > 0 ? ss.kn : stiffnessForOverlap(m0, 2*sp0.radius, ss.impactVelocity, ss.maxOverlap);
        pp_ = ContactLaw(kn, s.particleParticle, ss.tangentialStiffnessRatio);
        pw_ = ContactLaw(kn, s.particleWall, ss.tangentialStiffnessRatio);
    }
    // the shortest contact (Hertz: at impactVelocity; faster impacts are shorter as v^-1/5)
    tc_ = 1e300;
    for (const Species& sp : s.species)
    {
        const double m = sp.density*sphereVolumeOfRadius(sp.radius), v = ss.impactVelocity;
        tc_ = std::min({tc_, pp_.contactTime(0.5*m, 0.5*sp.radius, v), pw_.contactTime(m, sp.radius, v)});
    }
    const long n = std::max(1L, static_cast<long>(std::ceil(s.deltaT/(tc_/ss.stepsPerContact))));
    dt_ = s.deltaT/n;
    for (auto& f : F_) f.assign(p_.size(), 0.0);
    for (auto& t : T_) t.assign(p_.rotating ? p_.size() : 0, 0.0);
    for (int w = 0; w < 2*D; ++w) { wallXi_[w].assign(p_.size(), {}); wallTouching_[w].assign(p_.size(), 0); }
}

template<int D>
void SoftSphereModel<D>::checkOverlap(double delta, double diameter, long a, long b) const
{
    if (delta <= s_.softSphere.overlapLimit*diameter) return;
    const std::string what = b < 0 ? "particle " + std::to_string(a) + " and wall " + std::to_string(-1 - b)
                                   : "particles " + std::to_string(a) + " and " + std::to_string(b);
    std::ostringstream os;
    os << "softSphere: " << what << " overlap by " << delta/diameter << " of a diameter at t = " << time_
       << " s, above overlapLimit " << s_.softSphere.overlapLimit << ": the contacts are too soft for the"
       << " impacts (normal stiffness " << equivalentStiffness() << " N/m); "
       << (pp_.law == NormalLaw::hertz ? "raise youngsModulus" : "raise kn or lower maxOverlap") << " in softSphereCoeffs";
    throw Error(os.str());
}

namespace {

//- The Cundall-Strack tangential force of a contact: its spring turned into the tangent
//  plane and stretched by the tangential velocity over `acting`, limited to mu F_n; what a
//  slide takes from the spring goes to `slid`. The spring holds q = g xi, g =
//  law.springScale(kt) (contactLaw.hpp): force -kt xi, energy kt xi^2/2.
template<int D>
Vec<D> tangentialForce(const ContactLaw& law, double kt, std::array<double, 3>& spring, const Vec<D>& n,
                       const Vec<D>& vrel, double vn, double fn, double acting, double& slid)
{
    const double g = law.springScale(kt);
    Vec<D> q;
    for (int d = 0; d < D; ++d) q[d] = spring[d];
    q -= q.dot(n)*n;                                    // the spring turns with the contact
    q += g*(vrel - vn*n)*acting;
    Vec<D> ft = -(kt/g)*q;
    const double limit = law.mu*std::max(fn, 0.0), ftNorm = ft.norm();
    if (ftNorm > limit)                                 // Coulomb: slide, the spring gives up energy
    {
        const double scale = ftNorm > 0 ? limit/ftNorm : 0.0;
        slid = 0.5*(kt/(g*g))*q.squaredNorm()*(1.0 - scale*scale);
        q *= scale;
        ft *= scale;
    }
    for (int d = 0; d < D; ++d) spring[d] = q[d];
    return ft;
}

} // namespace

template<int D>
typename SoftSphereModel<D>::PairResult SoftSphereModel<D>::pairForce(PairContact& c, double acting) const
{
    PairResult out;
    const std::size_t i = c.i, j = c.j;
    Vec<D> x;
    for (int d = 0; d < D; ++d) x[d] = box_.minImage(d, p_.r[d][i] - p_.r[d][j]);
    const double Ri = p_.radius[i], Rj = p_.radius[j], r2 = x.squaredNorm();
    // most listed pairs are apart (the list holds pairs within a skin): no square root for them
    // (a pair that is not touching holds no spring: it is cleared when the contact ends, and a
    // pair long apart is not written to at all)
    if (r2 >= (Ri + Rj)*(Ri + Rj)) { if (c.touching) { c.touching = false; c.xi = {}; } return out; }
    const double dist = std::sqrt(r2), delta = Ri + Rj - dist;
    if (delta <= 0) { if (c.touching) { c.touching = false; c.xi = {}; } return out; }
    if (!c.touching) { c.touching = true; c.xi = {}; out.began = true; }
    out.touching = true;
    out.overlap = delta/(2*std::min(Ri, Rj));
    const Vec<D> n = x/dist;
    const double mEff = p_.mass[i]*p_.mass[j]/(p_.mass[i] + p_.mass[j]);
    Vec<D> vrel;
    for (int d = 0; d < D; ++d) vrel[d] = vAt_[d][i] - vAt_[d][j];
    AngVec<D> spin = AngVec<D>::Zero();
    if (p_.rotating)
        for (int k = 0; k < rotationComponents<D>; ++k) spin[k] = Ri*wAt_[k][i] + Rj*wAt_[k][j];
    if (p_.rotating) vrel -= crossWN<D>(spin, n);
    const double vn = vrel.dot(n);
    const ContactLaw::Normal normal = pp_.normal(delta, vn, mEff, Ri*Rj/(Ri + Rj));
    const double fn = normal.force;
    out.normal = normal.damping*vn*vn*acting;
    Vec<D> f = fn*n;
    if (p_.rotating && pp_.mu > 0)
    {
        const Vec<D> ft = tangentialForce(pp_, pp_.ktOverKn*normal.stiffness, c.xi, n, vrel, vn, fn, acting,
                                          out.tangential);
        f += ft;
        const AngVec<D> nf = crossNJ<D>(n, ft);
        for (int k = 0; k < rotationComponents<D>; ++k) out.nf[k] = nf[k];
    }
    for (int d = 0; d < D; ++d) out.f[d] = f[d];
    return out;
}

template<int D>
void SoftSphereModel<D>::addPair(const PairContact& c, const PairResult& r)
{
    if (!r.touching) return;
    const std::size_t i = c.i, j = c.j;
    if (r.began) ++stats_.particleCollisions;
    checkOverlap(r.overlap, 1.0, p_.id[i], p_.id[j]);
    maxOverlap_ = std::max(maxOverlap_, r.overlap);
    stats_.dissipation.particleNormal += r.normal;
    stats_.dissipation.particleTangential += r.tangential;
    if (p_.rotating)
        for (int k = 0; k < rotationComponents<D>; ++k)
        {
            T_[k][i] -= p_.radius[i]*r.nf[k];
            T_[k][j] -= p_.radius[j]*r.nf[k];
        }
    for (int d = 0; d < D; ++d) { F_[d][i] += r.f[d]; F_[d][j] -= r.f[d]; }
}

template<int D>
void SoftSphereModel<D>::wallForce(std::size_t i, int w, double acting)
{
    const double R = p_.radius[i];
    const int dw = w/2;
    const double dist = box_.wallDistance(w, p_.r[dw][i]), delta = R - dist;
    if (delta <= 0)
    {
        if (wallTouching_[w][i]) { wallTouching_[w][i] = 0; wallXi_[w][i] = {}; }   // most are never written
        return;
    }
    if (!wallTouching_[w][i]) { wallTouching_[w][i] = 1; wallXi_[w][i] = {}; ++stats_.wallCollisions; }
    checkOverlap(delta, 2*R, p_.id[i], -1 - w);
    maxOverlap_ = std::max(maxOverlap_, delta/(2*R));
    Vec<D> n = Vec<D>::Zero();
    n[dw] = Box<D>::wallNormalSign(w);
    Vec<D> vrel;
    for (int d = 0; d < D; ++d) vrel[d] = vAt_[d][i];
    AngVec<D> spin = AngVec<D>::Zero();
    if (p_.rotating)
        for (int k = 0; k < rotationComponents<D>; ++k) spin[k] = R*wAt_[k][i];
    if (p_.rotating) vrel -= crossWN<D>(spin, n);
    const double vn = vrel.dot(n);
    const ContactLaw::Normal normal = pw_.normal(delta, vn, p_.mass[i], R);
    const double fn = normal.force;
    stats_.dissipation.wallNormal += normal.damping*vn*vn*acting;
    Vec<D> f = fn*n;
    if (p_.rotating && pw_.mu > 0)
    {
        double slid = 0;
        const Vec<D> ft = tangentialForce(pw_, pw_.ktOverKn*normal.stiffness, wallXi_[w][i], n, vrel, vn, fn,
                                          acting, slid);
        stats_.dissipation.wallTangential += slid;
        f += ft;
        const AngVec<D> nf = crossNJ<D>(n, ft);
        for (int k = 0; k < rotationComponents<D>; ++k) T_[k][i] -= R*nf[k];
    }
    for (int d = 0; d < D; ++d) { F_[d][i] += f[d]; wallForce_[w][d] += f[d]; }
}

template<int D>
void SoftSphereModel<D>::computeForces(double acting)
{
    for (int d = 0; d < D; ++d)
    {
        vAt_[d].resize(p_.size());
        const long n = static_cast<long>(p_.size());
        for (long i = 0; i < n; ++i) vAt_[d][i] = p_.v[d][i] + F_[d][i]*p_.invMass[i]*0.5*acting;
    }
    for (std::size_t k = 0; k < T_.size() && p_.rotating; ++k)
    {
        wAt_[k].resize(p_.size());
        for (std::size_t i = 0; i < p_.size(); ++i) wAt_[k][i] = p_.omega[k][i] + T_[k][i]/p_.inertia[i]*0.5*acting;
    }
    for (auto& f : F_) std::fill(f.begin(), f.end(), 0.0);
    for (auto& t : T_) std::fill(t.begin(), t.end(), 0.0);
    wallForce_ = {};
    if (list_.stale(p_, box_))
    {
        list_.build(p_, box_, s_.neighbourList.skin);
        ++stats_.listBuilds;
    }
    auto& pairs = list_.pairs();
    const long nPairs = static_cast<long>(pairs.size());
#ifdef _OPENMP
    if (nPairs >= parallelMinimum && omp_get_max_threads() > 1)
    {
        // each thread keeps only its touching pairs (most listed pairs are apart); a static
        // schedule gives thread t the t-th contiguous block of pairs, so summing the threads'
        // buffers in thread order is the pair order of one thread: the same sums, bit for bit
        touchingOf_.resize(omp_get_max_threads());
        for (auto& mine : touchingOf_) mine.clear();
        #pragma omp parallel
        {
            auto& mine = touchingOf_[omp_get_thread_num()];
            #pragma omp for schedule(static)
            for (long k = 0; k < nPairs; ++k)
            {
                if (apart(p_, box_, pairs[k])) continue;
                const PairResult r = pairForce(pairs[k], acting);
                if (r.touching) mine.push_back({k, r});
            }
        }
        for (const auto& mine : touchingOf_)
            for (const auto& t : mine) addPair(pairs[t.pair], t.result);
    }
    else        // one thread: each pair summed as it is computed (the same order, no buffer)
#endif
    {
        for (long k = 0; k < nPairs; ++k)
            if (!apart(p_, box_, pairs[k])) addPair(pairs[k], pairForce(pairs[k], acting));
    }
    for (int w = 0; w < 2*D; ++w)
    {
        if (!box_.hasWall(w)) continue;
        const std::vector<char>& touching = wallTouching_[w];
        for (std::size_t i = 0; i < p_.size(); ++i)
        {
            const double dist = box_.wallDistance(w, p_.r[w/2][i]);
            if (dist < 0)
                throw Error("softSphere: particle " + std::to_string(p_.id[i]) + " has passed through wall "
                            + std::to_string(w) + " at t = " + std::to_string(time_)
                            + " s: the sub-step is too long for the impact speeds; raise stepsPerContact or kn");
            // most particles are apart from the wall and were apart before: nothing to do or undo
            if (dist >= p_.radius[i] && !touching[i]) continue;
            wallForce(i, w, acting);
        }
    }
}

template<int D>
void SoftSphereModel<D>::kick(double h)
{
    const long n = static_cast<long>(p_.size());
    for (int d = 0; d < D; ++d)
    {
        for (long i = 0; i < n; ++i) p_.v[d][i] += F_[d][i]*p_.invMass[i]*h;
    }
    for (int k = 0; k < static_cast<int>(T_.size()) && p_.rotating; ++k)
        for (std::size_t i = 0; i < p_.size(); ++i) p_.omega[k][i] += T_[k][i]/p_.inertia[i]*h;
    for (int w = 0; w < 2*D; ++w)
        for (int d = 0; d < D; ++d) stats_.wallImpulse[w][d] += wallForce_[w][d]*h;
}

template<int D>
void SoftSphereModel<D>::drift(double h)
{
    const long n = static_cast<long>(p_.size());
    for (int d = 0; d < D; ++d)
    {
        for (long i = 0; i < n; ++i)
        {
            double& x = p_.r[d][i];
            x += p_.v[d][i]*h;
            x += box_.wrapShift(d, x);
        }
    }
}

template<int D>
void SoftSphereModel<D>::advanceTo(double tEnd)
{
    const auto t0 = std::chrono::steady_clock::now();
    const long n = std::max(1L, std::lround((tEnd - time_)/dt_));
    const double h = (tEnd - time_)/n;
    if (!forcesValid_) { computeForces(0.5*h); forcesValid_ = true; }
    for (long k = 0; k < n; ++k)
    {
        kick(0.5*h);
        drift(h);
        time_ += h;
        computeForces(h);
        kick(0.5*h);
    }
    time_ = tEnd;
    for (auto& t : p_.t) t = tEnd;
    ++stats_.steps;
    stats_.subSteps += n;
    double check = 0;
    for (int d = 0; d < D; ++d) for (double v : p_.v[d]) check += v*0.0;
    if (!std::isfinite(check))
        throw Error("softSphere: a particle velocity became non-finite by t = " + std::to_string(tEnd) + " s");
    stats_.eventSeconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

template<int D>
void SoftSphereModel<D>::reseat(const std::vector<std::size_t>&, double)
{
    throw Error("particleModel softSphere cannot take particles in or out yet (its contact springs would have to "
                "follow them): use particleModel hardSphere with particle inflow or outflow");
}

template class SoftSphereModel<2>;
template class SoftSphereModel<3>;

} // namespace dpm
