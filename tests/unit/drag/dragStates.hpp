// Drag-test support: the Table 3.1 particles and gas, drag states built from them, shared helpers.
#pragma once
#include "dpm/drag/beetstra.hpp"
#include "dpm/drag/diFelice.hpp"
#include "dpm/drag/dragCommon.hpp"
#include "dpm/drag/dragLaw.hpp"
#include "dpm/drag/ergunWenYu.hpp"
#include "dpm/drag/happel.hpp"
#include "dpm/drag/kochHill.hpp"
#include "dpm/drag/modifiedHappel.hpp"
#include "dpm/drag/wenYu.hpp"
#include "dpm/core/error.hpp"
#include "dpm/closures/fluidization.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <map>
#include <string>
#include <vector>

namespace dpmTest {

using namespace dpm;

// Table 3.1 particles in air (mu_g = 1.8e-5 Pa s, section 2.3.2.2; rho_g from eq. 2.43).
const double dp = 0.949e-3;
const double muG = 1.8e-5;
const double rho1 = idealGasDensity(1e5);     // 1.18226503919127 kg/m^3
const double rho21 = idealGasDensity(21e5);   // 24.8275658230166 kg/m^3

inline DragState state(double eps, double slip, double rho = rho1)
{
    DragState s;
    s.voidFraction = eps;
    s.slip = slip;
    s.diameter = dp;
    s.gasDensity = rho;
    s.gasViscosity = muG;
    return s;
}

//- What each law is expected to do; every registered law must be listed here, so a
//  new law cannot join the invariant suite without saying what it should satisfy.
struct Expected
{
    std::vector<double> voidageJumps;   // void fractions where beta jumps
    bool schillerNaumannCd;             // uses eq. 2.37: jump at Re_p = 1000 (where that Cd is used)
    bool schillerNaumannLimit;          // eps -> 1 gives the isolated Schiller-Naumann sphere
    bool denserIsDraggier;              // beta/(1-eps) falls with eps (within one branch)
};

inline const std::map<std::string, Expected>& expectations()
{
    static const std::map<std::string, Expected> e{
        {"ErgunWenYu",     {{0.8}, true, true, true}},     // Ergun/Wen-Yu switch, eqs. 2.35-2.36
        {"WenYu",          {{}, true, true, true}},
        {"DiFelice",       {{}, true, true, true}},
        {"Happel",         {{}, true, true, true}},
        {"ModifiedHappel", {{}, true, true, false}},   // eq. 4.7: eps^2 f rises for eps 0.36-0.55
        {"KochHill",       {{0.6}, false, false, true}},   // F0 branches at phi = 0.4; own dilute fit
        {"Beetstra",       {{}, false, false, true}},      // own dilute fit (Stokes as Re -> 0)
    };
    return e;
}

//- Locations where f jumps: every grid interval whose ends differ by more than `screen`
//  is bisected down to adjacent doubles, following the half with the larger change; a
//  change of more than 1e-9 that survives that is a discontinuity (a continuous f
//  changes by rounding only across one ulp).
inline std::vector<double> discontinuities(const std::function<double(double)>& f,
                                    const std::vector<double>& grid, double screen)
{
    std::vector<double> found;
    for (std::size_t k = 0; k + 1 < grid.size(); ++k)
    {
        double a = grid[k], b = grid[k + 1], fa = f(a), fb = f(b);
        if (!(std::fabs(fb - fa) > screen)) continue;
        for (int it = 0; it < 200; ++it)
        {
            const double m = 0.5*(a + b);
            if (m <= a || m >= b) break;
            const double fm = f(m);
            if (std::fabs(fm - fa) >= std::fabs(fb - fm)) { b = m; fb = fm; }
            else { a = m; fa = fm; }
        }
        if (std::fabs(fb - fa) > 1e-9) found.push_back(0.5*(a + b));
    }
    return found;
}

inline bool near(double x, const std::vector<double>& xs, double tol)
{
    for (double y : xs) if (std::fabs(x - y) <= tol*std::fabs(y)) return true;
    return false;
}

} // namespace dpmTest
