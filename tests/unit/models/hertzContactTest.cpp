// The softSphere model's Hertz law: head-on impacts against Hertz's contact time and maximum overlap,
// the restitution e at any impact speed, the energy budget of a rough Hertz gas.
#include "../testSystems.hpp"
#include "dpm/core/error.hpp"
#include "dpm/core/geometry.hpp"
#include "dpm/models/softSphere/softSphereModel.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace dpm;
using namespace dpmTest;

namespace {

constexpr double E = 3.0e9, nu = 0.35, R = 0.5e-3, rho = 1170;  // a polymer resin, 1 mm

Settings hertzPair(double e, int steps, double impactVelocity)
{
    Settings s = box2D(0.02, 0.02);
    s.particleModel = "softSphere";
    s.particleParticle = {e, 0, 0};
    s.particleWall = {e, 0, 0};
    s.softSphere.normalLaw = "hertz";
    s.softSphere.youngsModulus = E;
    s.softSphere.poissonRatio = nu;
    s.softSphere.stepsPerContact = steps;
    s.softSphere.impactVelocity = impactVelocity;
    s.species[0].radius = R;
    s.species[0].density = rho;
    return s;
}

struct Impact { double e = 0, duration = 0, maxOverlap = 0; };

//- Two disks meeting head-on at relative speed u, resolved to 400 sub-steps per contact.
Impact headOn(double e, double u)
{
    Settings s = hertzPair(e, 400, u);
    auto pair = [&]
    {
        ParticleStore<2> p;
        p.enableRotation(false);
        p.add({0.01 - R - 1e-6, 0.01}, {0.5*u, 0}, R, rho, 0);
        p.add({0.01 + R + 1e-6, 0.01}, {-0.5*u, 0}, R, rho, 0);
        return p;
    };
    ParticleStore<2> probe = pair();
    s.deltaT = 1.0;
    const double tc = SoftSphereModel<2>(probe, s, 0).contactTime();
    s.deltaT = tc/400;
    Simulation<2> sim(s, pair());
    Impact out;
    double first = -1, last = -1;
    for (int k = 0; k < 4000; ++k)
    {
        sim.step();
        const auto& p = sim.particles();
        const double delta = 2*R - std::abs(p.r[0][1] - p.r[0][0]);
        if (delta > 0) { if (first < 0) first = sim.time(); last = sim.time(); out.maxOverlap = std::max(out.maxOverlap, delta); }
        else if (first >= 0) break;
    }
    const auto& p = sim.particles();
    out.e = (p.v[0][1] - p.v[0][0])/u;
    out.duration = last - first + s.deltaT;
    return out;
}

} // namespace

// Hertz (Johnson, Contact Mechanics, 1985, sec. 11.1): an elastic head-on impact of effective
// mass m*, radius R*, modulus E* at speed u lasts 2.868 (m*^2/(R* E*^2 u))^(1/5) with the
// largest overlap (15 m* u^2/(16 E* sqrt(R*)))^(2/5); within 1% (the duration is resolved to
// tc/400, the 2.868 is rounded to 4 digits) and 0.5%.
TEST(HertzContact, ElasticImpactHasHertzsDurationAndOverlap)
{
    const double m = rho*sphereVolumeOfRadius(R), mEff = 0.5*m, rEff = 0.5*R;
    const double eStar = E/(2*(1 - nu*nu));
    for (double u : {0.1, 1.0})
    {
        const Impact i = headOn(1.0, u);
        EXPECT_NEAR(i.e, 1.0, 1e-4) << "u = " << u;
        EXPECT_NEAR(i.duration/(2.868*std::pow(mEff*mEff/(rEff*eStar*eStar*u), 0.2)), 1.0, 0.01) << "u = " << u;
        EXPECT_NEAR(i.maxOverlap/std::pow(15*mEff*u*u/(16*eStar*std::sqrt(rEff)), 0.4), 1.0, 0.005) << "u = " << u;
    }
}

// With the damping alpha(e) solved from the dimensionless contact (contactLaw.hpp) the
// normal restitution is e within 0.5% at e = 0.5-0.9, at 0.05 and 2 m/s alike (Tsuji's
// damping form makes e independent of the impact speed, which the linear law also does).
TEST(HertzContact, RestitutionIsEAtAnyImpactSpeed)
{
    for (double e : {0.5, 0.7, 0.9})
        for (double u : {0.05, 2.0})
            EXPECT_NEAR(headOn(e, u).e/e, 1.0, 0.005) << "e = " << e << ", u = " << u;
}

// The law's own numbers: E* = E/(2 (1 - nu^2)); Mindlin's kt/kn = 2 (1 - nu)/(2 - nu); a
// normal law other than linear and hertz is refused by name.
TEST(HertzContact, CoefficientsAndNames)
{
    const ContactLaw l = ContactLaw::hertz(E, nu, {0.9, 0.2, 0}, 0);
    EXPECT_DOUBLE_EQ(l.eStar, E/(2*(1 - nu*nu)));
    EXPECT_DOUBLE_EQ(l.ktOverKn, 2*(1 - nu)/(2 - nu));
    EXPECT_EQ(l.alpha > 0, true);
    EXPECT_DOUBLE_EQ(ContactLaw::hertz(E, nu, {1.0, 0, 0}, 0).alpha, 0.0);
    EXPECT_THROW(normalLawByName("hooke"), Error);
    EXPECT_THROW(ContactLaw::hertz(-1, nu, {0.9, 0, 0}, 0), Error);
}

// An inelastic Hertz gas: the energy budget closes to the integrator's error, which falls as
// the sub-step squared without friction (20 -> 40 sub-steps: ratio 4, accepted 2.5-6 as for
// the linear law; measured 0.0075 -> 0.0019). With friction (mu 0.3) the spring's stiffness
// follows the overlap, evaluated at the end of each sub-step, and the error is first order:
// measured 0.099, 0.050, 0.026, 0.014 at 20, 40, 80, 160 sub-steps (20 -> 80: ratio 4,
// accepted 3-5.5; a term that did not fall with the sub-step would fail).
TEST(HertzContact, EnergyBudgetClosesToTheIntegratorsError)
{
    auto closure = [](int steps, double mu)
    {
        SoftSphereSettings ss;
        ss.normalLaw = "hertz";
        ss.youngsModulus = 1e7;                 // soft: contacts of tens of sub-steps within a DT
        ss.stepsPerContact = steps;
        ss.impactVelocity = 0.3;
        const SoftGasClosure c = softGasClosure(ss, mu);
        EXPECT_GT(c.cooled, 0.1);
        return c.closure;
    };
    const double coarse = closure(20, 0), fine = closure(40, 0);
    EXPECT_LT(coarse, 0.05);
    EXPECT_GT(coarse/fine, 2.5);
    EXPECT_LT(coarse/fine, 6.0);
    const double rough20 = closure(20, 0.3), rough80 = closure(80, 0.3);
    EXPECT_LT(rough80, 0.03) << "mu 0.3";
    EXPECT_GT(rough20/rough80, 3.0);
    EXPECT_LT(rough20/rough80, 5.5);
}
