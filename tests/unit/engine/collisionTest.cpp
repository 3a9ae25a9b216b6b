// Collision model (eqs. 2.1-2.30) against hand-derived outcomes and conservation laws.
#include "dpm/engine/collision.hpp"

#include <gtest/gtest.h>
#include <cmath>
#include <random>

using namespace dpm;

namespace {

template<int D>
Body<D> sphere(double m, double R)
{
    Body<D> b;
    b.invMass = 1.0/m;
    b.invInertia = 1.0/(0.4*m*R*R);   // eq. 2.8
    b.radius = R;
    return b;
}

template<int D>
double energy(const Body<D>& b)
{
    if (b.invMass == 0.0) return 0.0;
    return 0.5*b.v.squaredNorm()/b.invMass + 0.5*b.omega.squaredNorm()/b.invInertia;
}

CollisionCoefficients coeffs(double e, double mu, double beta0) { return {e, mu, beta0}; }

} // namespace

// Head-on, equal masses: v_a' = -e u, v_b' = e u; loss m u^2 (1 - e^2) (eq. 2.27).
TEST(Collision, HeadOnEqualMasses)
{
    const double m = 2e-3, R = 1e-3, u = 0.7, e = 0.8;
    auto a = sphere<3>(m, R), b = sphere<3>(m, R);
    a.v << u, 0, 0;
    b.v << -u, 0, 0;
    const Vec<3> n(-1, 0, 0);    // from b (at +x) to a
    const auto out = collide<3, true>(a, b, n, coeffs(e, 0.3, 0.4), 1e-4);
    EXPECT_NEAR(a.v[0], -e*u, 1e-15);
    EXPECT_NEAR(b.v[0], e*u, 1e-15);
    EXPECT_NEAR(out.dissipatedNormal, m*u*u*(1 - e*e), 1e-15);
    EXPECT_EQ(out.dissipatedTangential, 0.0);
    EXPECT_EQ(a.omega.norm(), 0.0);
}

// Below MINCO the collision is elastic whatever e is (section 2.1).
TEST(Collision, MincoMakesSlowImpactsElastic)
{
    auto a = sphere<2>(1e-3, 1e-3), b = sphere<2>(1e-3, 1e-3);
    a.v << 4e-5, 0;
    const auto out = collide<2, false>(a, b, Vec<2>(-1, 0), coeffs(0.5, 0, 0), 1e-4);
    EXPECT_NEAR(a.v[0], 0.0, 1e-20);
    EXPECT_NEAR(b.v[0], 4e-5, 1e-20);
    EXPECT_EQ(out.dissipatedNormal, 0.0);
}

// Sphere on a wall (infinite mass), sliding branch (eqs. 2.21, 2.24, 2.29; the
// loss is mu Jn (vt0 - mu B1 Jn/2) > 0, eq. 2.29 without its misprinted minus sign):
// vx' = vx - mu (1+e) vy, vy' = e vy, omega_z' = -5/2 mu (1+e) vy / R.
TEST(Collision, WallSliding)
{
    const double m = 1e-3, R = 5e-4, vx = 1.0, vy = 1.0, e = 0.9, mu = 0.1, beta0 = 0.3;
    ASSERT_LT(mu, (1 + beta0)*vx*2.0/(7.0*(1 + e)*vy));   // sliding by eq. 2.21
    auto a = sphere<2>(m, R);
    Body<2> wall;
    a.v << vx, -vy;
    const auto out = collide<2, true>(a, wall, Vec<2>(0, 1), coeffs(e, mu, beta0), 1e-4);
    EXPECT_EQ(out.type, ContactType::sliding);
    EXPECT_NEAR(a.v[0], vx - mu*(1 + e)*vy, 1e-14);
    EXPECT_NEAR(a.v[1], e*vy, 1e-14);
    EXPECT_NEAR(a.omega[0], -2.5*mu*(1 + e)*vy/R, 1e-10);
    const double Jn = (1 + e)*vy*m, B1 = 3.5/m;
    EXPECT_NEAR(out.dissipatedTangential, mu*Jn*(vx - 0.5*mu*B1*Jn), 1e-15);
    EXPECT_EQ(wall.v.norm(), 0.0);
}

// Sticking branch with beta0 = 0 (eqs. 2.22, 2.23): the sphere leaves rolling,
// vx' = 5/7 vx, omega_z' = -5/7 vx / R, tangential loss vx^2/(2 B1) (eq. 2.28).
TEST(Collision, WallStickingRolls)
{
    const double m = 1e-3, R = 5e-4, vx = 0.2, vy = 1.0;
    auto a = sphere<3>(m, R);
    Body<3> wall;
    a.v << vx, -vy, 0;
    const auto out = collide<3, true>(a, wall, Vec<3>(0, 1, 0), coeffs(0.9, 0.5, 0.0), 1e-4);
    EXPECT_EQ(out.type, ContactType::sticking);
    EXPECT_NEAR(a.v[0], 5.0/7.0*vx, 1e-14);
    EXPECT_NEAR(a.omega[2], -5.0/7.0*vx/R, 1e-10);
    const Vec<3> contact = a.v - crossWN<3>(R*a.omega, Vec<3>(0, 1, 0));
    EXPECT_NEAR(contact[0], 0.0, 1e-14);
    EXPECT_NEAR(out.dissipatedTangential, vx*vx/(2*3.5/m), 1e-16);
}

// Random oblique particle-particle collisions in 2-D and 3-D, every branch:
// linear momentum (2.6), angular momentum about the contact point of each body
// (2.4, 2.5), and the energy lost equals eqs. 2.27-2.29 to round-off.
template<int D>
void checkRandomCollisions(double e, double mu, double beta0, int& nStick, int& nSlide)
{
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> U(-1, 1);
    for (int k = 0; k < 2000; ++k)
    {
        const double Ra = 5e-4*(1 + 0.5*std::abs(U(rng))), Rb = 5e-4*(1 + 0.5*std::abs(U(rng)));
        auto a = sphere<D>(1e-3*(1.5 + U(rng)), Ra), b = sphere<D>(1e-3*(1.5 + U(rng)), Rb);
        Vec<D> n;
        for (int d = 0; d < D; ++d) { n[d] = U(rng); a.v[d] = U(rng); b.v[d] = U(rng); }
        n.normalize();
        for (int c = 0; c < rotationComponents<D>; ++c) { a.omega[c] = 2e3*U(rng); b.omega[c] = 2e3*U(rng); }
        if ((a.v - b.v).dot(n) >= 0) { a.v = -a.v; b.v = -b.v; }
        if (contactVelocity<D, true>(a, b, n).dot(n) >= 0) continue;
        const Body<D> a0 = a, b0 = b;
        const auto out = collide<D, true>(a, b, n, coeffs(e, mu, beta0), 0.0);
        nStick += out.type == ContactType::sticking;
        nSlide += out.type == ContactType::sliding;
        const Vec<D> p0 = a0.v/a0.invMass + b0.v/b0.invMass, p1 = a.v/a.invMass + b.v/b.invMass;
        EXPECT_NEAR((p1 - p0).norm(), 0.0, 1e-17);
        // L about the contact point: I w + m (R n) x v for a, I w + m (-R n) x v for b
        auto L = [&](const Body<D>& body, double side)
        { return AngVec<D>(body.omega/body.invInertia + crossNJ<D>(side*body.radius*n, body.v)/body.invMass); };
        EXPECT_NEAR((L(a, 1) - L(a0, 1)).norm(), 0.0, 1e-19);
        EXPECT_NEAR((L(b, -1) - L(b0, -1)).norm(), 0.0, 1e-19);
        const double lost = energy(a0) + energy(b0) - energy(a) - energy(b);
        EXPECT_NEAR(lost, out.dissipatedNormal + out.dissipatedTangential, 1e-12*(energy(a0) + energy(b0)));
        EXPECT_GE(out.dissipatedTangential, -1e-18);
        // normal restitution holds exactly (eq. 2.17)
        const double vn1 = contactVelocity<D, true>(a, b, n).dot(n);
        const double vn0 = contactVelocity<D, true>(a0, b0, n).dot(n);
        EXPECT_NEAR(vn1, -e*vn0, 1e-13);
    }
}

TEST(Collision, RandomOblique2D)
{
    int stick = 0, slide = 0;
    checkRandomCollisions<2>(0.9, 0.3, 0.4, stick, slide);
    EXPECT_GT(stick, 100);
    EXPECT_GT(slide, 100);
}

TEST(Collision, RandomOblique3D)
{
    int stick = 0, slide = 0;
    checkRandomCollisions<3>(0.7, 0.2, 0.0, stick, slide);
    EXPECT_GT(stick, 100);
    EXPECT_GT(slide, 100);
}

// e = 1, mu = 0 loses nothing, even for rough storage.
TEST(Collision, PerfectlyElasticSmoothLosesNothing)
{
    int stick = 0, slide = 0;
    checkRandomCollisions<3>(1.0, 0.0, 0.0, stick, slide);
    auto a = sphere<3>(1e-3, 1e-3), b = sphere<3>(2e-3, 1e-3);
    a.v << 0.3, -0.2, 0.1;
    b.omega << 100, 0, 0;
    const double E0 = energy(a) + energy(b);
    const auto out = collide<3, true>(a, b, Vec<3>(-1, 0, 0), coeffs(1.0, 0.0, 0.0), 1e-4);
    EXPECT_EQ(out.dissipatedNormal + out.dissipatedTangential, 0.0);
    EXPECT_NEAR(energy(a) + energy(b), E0, 1e-15*E0);
}
