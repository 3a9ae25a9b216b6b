// Range checks of collision coefficients (the model itself is inline in collision.hpp).
#include "dpm/engine/collision.hpp"
#include "dpm/core/error.hpp"

#include <sstream>

namespace dpm {

void checkCoefficients(const CollisionCoefficients& c, const std::string& where)
{
    auto fail = [&](const char* name, double value, const char* range)
    {
        std::ostringstream os;
        os << where << ": " << name << " = " << value << " is outside its range " << range;
        throw Error(os.str());
    };
    if (!(c.e >= 0.0 && c.e <= 1.0)) fail("e", c.e, "[0, 1] (eq. 2.17)");
    if (!(c.mu >= 0.0)) fail("mu", c.mu, "[0, inf) (eq. 2.18)");
    if (!(c.beta0 >= 0.0 && c.beta0 <= 1.0)) fail("beta0", c.beta0, "[0, 1] (eq. 2.19)");
}

} // namespace dpm
