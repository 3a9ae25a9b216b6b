// Ideal-gas density, Ergun pressure gradient, minimum fluidization and terminal velocities.
#include "dpm/closures/fluidization.hpp"
#include "dpm/drag/dragCommon.hpp"
#include "dpm/core/error.hpp"

#include <cfloat>
#include <cmath>
#include <sstream>
#include <utility>

namespace dpm {

namespace {

void require(bool ok, const char* where, const char* name, double value, const char* range)
{
    if (ok) return;
    std::ostringstream os;
    os << where << ": " << name << " = " << value << " is outside its range " << range;
    throw Error(os.str());
}

bool positive(double x) { return x > 0.0 && std::isfinite(x); }

void checkSystem(const GasParticleSystem& s, const char* where)
{
    require(positive(s.particleDiameter), where, "particle diameter", s.particleDiameter, "(0, inf) m");
    require(positive(s.gasDensity), where, "gas density", s.gasDensity, "(0, inf) kg/m^3");
    require(positive(s.gasViscosity), where, "gas viscosity", s.gasViscosity, "(0, inf) Pa s");
    require(positive(s.gravity), where, "gravity", s.gravity, "(0, inf) m/s^2");
    require(std::isfinite(s.particleDensity) && s.particleDensity > s.gasDensity, where,
            "particle density", s.particleDensity, "(gas density, inf) kg/m^3: the particles must sink");
}

//- Brent's root finder (R.P. Brent, Algorithms for Minimization without Derivatives,
//  1973, ch. 4; the 'zeroin' algorithm) on [a, b] with f(a), f(b) of opposite signs.
//  Inverse quadratic interpolation or secant steps, falling back on bisection, so it
//  never leaves the bracket and converges at least as fast as bisection. Stops when the
//  bracket is a few rounding errors wide.
template<class F>
double brentRoot(F f, double a, double b, double fa, double fb)
{
    double c = a, fc = fa, d = b - a, e = d;
    for (int iter = 0; iter < 400; ++iter)
    {
        if ((fb > 0.0 && fc > 0.0) || (fb < 0.0 && fc < 0.0)) { c = a; fc = fa; d = e = b - a; }
        if (std::fabs(fc) < std::fabs(fb)) { a = b; b = c; c = a; fa = fb; fb = fc; fc = fa; }
        const double tol = 2.0*DBL_EPSILON*std::fabs(b) + DBL_MIN;
        const double m = 0.5*(c - b);
        if (std::fabs(m) <= tol || fb == 0.0) return b;
        if (std::fabs(e) >= tol && std::fabs(fa) > std::fabs(fb))
        {
            double p, q;
            const double s = fb/fa;
            if (a == c) { p = 2.0*m*s; q = 1.0 - s; }
            else
            {
                const double qq = fa/fc, r = fb/fc;
                p = s*(2.0*m*qq*(qq - r) - (b - a)*(r - 1.0));
                q = (qq - 1.0)*(r - 1.0)*(s - 1.0);
            }
            if (p > 0.0) q = -q; else p = -p;
            if (2.0*p < std::fmin(3.0*m*q - std::fabs(tol*q), std::fabs(e*q))) { e = d; d = p/q; }
            else { d = m; e = m; }
        }
        else { d = m; e = m; }
        a = b; fa = fb;
        b += std::fabs(d) > tol ? d : (m > 0.0 ? tol : -tol);
        fb = f(b);
    }
    throw Error("terminalVelocity: root finder did not converge in 400 iterations");
}

} // namespace

double idealGasDensity(double pressure, double molarMass, double temperature)
{
    const char* where = "idealGasDensity";
    require(positive(pressure), where, "pressure", pressure, "(0, inf) Pa");
    require(positive(molarMass), where, "molar mass", molarMass, "(0, inf) kg/mol");
    require(positive(temperature), where, "temperature", temperature, "(0, inf) K");
    return molarMass*pressure/(thesisGasConstant*temperature);
}

double ergunPressureGradient(double voidFraction, double superficialVelocity,
                             double diameter, double gasDensity, double gasViscosity)
{
    const char* where = "ergunPressureGradient";
    require(voidFraction > 0.0 && voidFraction < 1.0, where, "void fraction", voidFraction, "(0, 1)");
    require(std::isfinite(superficialVelocity), where, "superficial velocity", superficialVelocity,
            "(-inf, inf) m/s");
    require(positive(diameter), where, "particle diameter", diameter, "(0, inf) m");
    require(positive(gasDensity), where, "gas density", gasDensity, "(0, inf) kg/m^3");
    require(positive(gasViscosity), where, "gas viscosity", gasViscosity, "(0, inf) Pa s");
    const double eps = voidFraction, phi = 1.0 - eps, U = superficialVelocity, d = diameter;
    const double eps3 = eps*eps*eps;
    return 150.0*phi*phi/eps3*gasViscosity*U/(d*d) + 1.75*phi/eps3*gasDensity*std::fabs(U)*U/d;
}

double buoyantWeightGradient(const GasParticleSystem& s, double voidFraction)
{
    checkSystem(s, "buoyantWeightGradient");
    require(voidFraction >= 0.0 && voidFraction < 1.0, "buoyantWeightGradient", "void fraction",
            voidFraction, "[0, 1)");
    return (1.0 - voidFraction)*(s.particleDensity - s.gasDensity)*s.gravity;
}

double minimumFluidizationVelocity(const GasParticleSystem& s, double voidFractionMf)
{
    const char* where = "minimumFluidizationVelocity";
    checkSystem(s, where);
    require(voidFractionMf > 0.0 && voidFractionMf < 1.0, where, "void fraction at minimum fluidization",
            voidFractionMf, "(0, 1) (Table 3.1: 0.4)");
    const double eps = voidFractionMf, phi = 1.0 - eps, d = s.particleDiameter;
    const double eps3 = eps*eps*eps;
    const double a = 1.75*phi/eps3*s.gasDensity/d;
    const double b = 150.0*phi*phi/eps3*s.gasViscosity/(d*d);
    const double c = buoyantWeightGradient(s, eps);
    return 2.0*c/(b + std::sqrt(b*b + 4.0*a*c));
}

double terminalVelocity(const GasParticleSystem& s)
{
    checkSystem(s, "terminalVelocity");
    const double d = s.particleDiameter, rho = s.gasDensity, mu = s.gasViscosity;
    const double uStokes = (s.particleDensity - rho)*s.gravity*d*d/(18.0*mu);
    // (Cd Re/24) u - u_Stokes: drag over 3 pi mu d minus buoyant weight over 3 pi mu d.
    auto excess = [&](double u) { return schillerNaumannCdRe(rho*u*d/mu)/24.0*u - uStokes; };
    const double fHi = excess(uStokes);
    if (fHi == 0.0) return uStokes;
    const double u = brentRoot(excess, 0.0, uStokes, -uStokes, fHi);
    // Inside Cd's jump at Re = 1000 the excess changes sign without a zero.
    const double u1000 = 1000.0*mu/(rho*d);
    if (std::fabs(excess(u)) > 1e-12*uStokes && std::fabs(u/u1000 - 1.0) < 1e-9) return u1000;
    return u;
}

double layeredErgunPressureDrop(const std::vector<double>& cellVoidFraction, int nLayers, double layerHeight,
                                const GasParticleSystem& s, double u)
{
    if (nLayers <= 0 || cellVoidFraction.size() % nLayers != 0)
        throw Error("layeredErgunPressureDrop: the cells do not divide into the layers");
    const std::size_t perLayer = cellVoidFraction.size()/nLayers;
    auto ergun = [&](double eps, double v)
    { return ergunPressureGradient(eps, v, s.particleDiameter, s.gasDensity, s.gasViscosity); };
    double dp = 0;
    std::vector<std::pair<double, double>> AB;
    for (int k = 0; k < nLayers; ++k)
    {
        AB.clear();
        bool open = false;
        for (std::size_t c = k*perLayer; c < (k + 1)*perLayer && !open; ++c)
        {
            const double eps = cellVoidFraction[c];
            open = eps >= 1.0 - 1e-6;
            if (!open)
            {
                const double e1 = ergun(eps, 1.0), e2 = ergun(eps, 2.0);
                AB.emplace_back(2*e1 - 0.5*e2, 0.5*e2 - e1);    // G = A u + B u^2
            }
        }
        if (open || AB.empty()) continue;
        auto meanVelocity = [&](double G)
        {
            double sum = 0;
            for (const auto& [A, B] : AB) sum += B > 0 ? 2*G/(A + std::sqrt(A*A + 4*B*G)) : G/A;
            return sum/AB.size();
        };
        double lo = 0, hi = 1;
        while (meanVelocity(hi) < u) hi *= 2;
        for (int it = 0; it < 60; ++it) { const double mid = 0.5*(lo + hi); (meanVelocity(mid) < u ? lo : hi) = mid; }
        dp += layerHeight*0.5*(lo + hi);
    }
    return dp;
}

double layeredMinimumFluidizationVelocity(const std::vector<double>& cellVoidFraction, int nLayers,
                                          double layerHeight, const GasParticleSystem& s,
                                          double weightPerArea, double uMax)
{
    auto dp = [&](double u) { return layeredErgunPressureDrop(cellVoidFraction, nLayers, layerHeight, s, u); };
    if (!(dp(uMax) > weightPerArea)) return 0.0;
    double lo = 0, hi = uMax;
    for (int it = 0; it < 100; ++it) { const double mid = 0.5*(lo + hi); (dp(mid) < weightPerArea ? lo : hi) = mid; }
    return 0.5*(lo + hi);
}

} // namespace dpm
