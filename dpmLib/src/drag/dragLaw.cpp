// Run-time selection of drag laws: the explicit table of names and factories, checked evaluation.
#include "dpm/drag/dragLaw.hpp"
#include "dpm/drag/beetstra.hpp"
#include "dpm/drag/diFelice.hpp"
#include "dpm/drag/dragCommon.hpp"
#include "dpm/drag/ergunWenYu.hpp"
#include "dpm/drag/happel.hpp"
#include "dpm/drag/kochHill.hpp"
#include "dpm/drag/modifiedHappel.hpp"
#include "dpm/drag/wenYu.hpp"
#include "dpm/core/error.hpp"

#include <algorithm>
#include <sstream>

namespace dpm {

// The table. A new law is added here, by hand, and nowhere else.
const std::vector<DragLawEntry>& dragLawTable()
{
    static const std::vector<DragLawEntry> table{
        {"ErgunWenYu", "Ergun (eps < 0.8) / Wen-Yu eps^-2.65 (eps >= 0.8), eqs. 2.35-2.38",
         &ErgunWenYuDrag::create},
        {"WenYu", "Wen-Yu with a free voidage exponent n (eq. 6.4; alpha = n + 2 of eq. 4.2)",
         &WenYuDrag::create},
        {"DiFelice", "Di Felice (1994): Re-dependent voidage exponent (Table 4.1)",
         &DiFeliceDrag::create},
        {"Happel", "Happel (1958) cell model (Table 4.1)", &HappelDrag::create},
        {"ModifiedHappel", "modified Happel, less sensitive to voidage (eq. 4.7)",
         &ModifiedHappelDrag::create},
        {"KochHill", "Koch and Hill (2001) Lattice-Boltzmann drag (Table 4.1)",
         &KochHillDrag::create},
        {"Beetstra", "Beetstra, van der Hoef and Kuipers (2007) Lattice-Boltzmann drag",
         &BeetstraDrag::create},
    };
    return table;
}

std::vector<std::string> dragLawNames()
{
    std::vector<std::string> names;
    for (const auto& e : dragLawTable()) names.emplace_back(e.name);
    return names;
}

std::unique_ptr<DragLaw> makeDragLaw(const std::string& name, const DragCoefficients& coeffs)
{
    for (const auto& e : dragLawTable())
        if (name == e.name) return e.create(coeffs);
    std::ostringstream os;
    os << "Unknown drag law " << name << ". Valid drag laws:";
    for (const auto& e : dragLawTable()) os << ' ' << e.name;
    throw Error(os.str());
}

void checkCoefficientNames(const std::string& law, const DragCoefficients& coeffs,
                           const std::vector<std::string>& valid)
{
    for (const auto& kv : coeffs)
    {
        if (std::find(valid.begin(), valid.end(), kv.first) != valid.end()) continue;
        std::ostringstream os;
        os << "drag law " << law << ": unknown coefficient " << kv.first << ".";
        if (valid.empty()) os << " This law takes no coefficients.";
        else
        {
            os << " Valid coefficients:";
            for (const auto& v : valid) os << ' ' << v;
        }
        throw Error(os.str());
    }
}

double coefficientOr(const DragCoefficients& coeffs, const std::string& key, double fallback)
{
    const auto it = coeffs.find(key);
    return it == coeffs.end() ? fallback : it->second;
}

double DragLaw::beta(const DragState& s) const
{
    checkDragState(s, name());
    return (1.0 - s.voidFraction)*betaOverSolidsFraction(s);
}

double DragLaw::forceCoefficient(const DragState& s) const
{
    checkDragState(s, name());
    return sphereVolumeOfDiameter(s.diameter)*betaOverSolidsFraction(s);
}

} // namespace dpm
