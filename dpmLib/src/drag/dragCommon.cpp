// Range checks of the state a drag law is evaluated at.
#include "dpm/drag/dragCommon.hpp"
#include "dpm/core/error.hpp"

#include <cmath>
#include <sstream>

namespace dpm {

void checkDragState(const DragState& s, const std::string& law)
{
    auto fail = [&](const char* name, double value, const char* range)
    {
        std::ostringstream os;
        os << "drag law " << law << ": " << name << " = " << value
           << " is outside its range " << range;
        throw Error(os.str());
    };
    // std::isnan first: an ordered comparison with a NaN raises FE_INVALID (a trap under
    // FOAM_SIGFPE and in the unit tests) before the message could name the value
    if (std::isnan(s.voidFraction) || !(s.voidFraction > 0.0 && s.voidFraction <= 1.0)) fail("void fraction", s.voidFraction, "(0, 1]");
    if (std::isnan(s.slip) || !(s.slip >= 0.0 && std::isfinite(s.slip))) fail("slip velocity |u - v|", s.slip, "[0, inf) m/s");
    if (std::isnan(s.diameter) || !(s.diameter > 0.0 && std::isfinite(s.diameter))) fail("particle diameter", s.diameter, "(0, inf) m");
    if (std::isnan(s.gasDensity) || !(s.gasDensity > 0.0 && std::isfinite(s.gasDensity))) fail("gas density", s.gasDensity, "(0, inf) kg/m^3");
    if (std::isnan(s.gasViscosity) || !(s.gasViscosity > 0.0 && std::isfinite(s.gasViscosity))) fail("gas viscosity", s.gasViscosity, "(0, inf) Pa s");
}

} // namespace dpm
