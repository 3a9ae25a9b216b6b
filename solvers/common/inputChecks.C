// Input checks shared by dpmRun and hardSphereFoam: numbers beyond a double, accelerations, the time step.
#include "dpmDictionary.H"

#include <cctype>
#include <cerrno>
#include <cfenv>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>


void Foam::dpmDictionary::checkNumberRange(const fileName& file)
{
    std::ifstream in(file);
    std::stringstream buf;
    buf << in.rdbuf();
    const std::string text = buf.str();
    // a field written in binary holds raw bytes after its header: nothing to scan there
    const std::size_t header = text.find('}');
    if (header != std::string::npos && text.substr(0, header).find("binary") != std::string::npos) return;
    std::string keyword;
    label line = 1;
    for (std::size_t i = 0; i < text.size();)
    {
        const char c = text[i];
        if (c == '\n') { ++line; ++i; continue; }
        if (text.compare(i, 2, "//") == 0) { i = text.find('\n', i); if (i == std::string::npos) break; continue; }
        if (text.compare(i, 2, "/*") == 0)
        {
            const std::size_t end = text.find("*/", i + 2);
            for (std::size_t k = i; k < std::min(end, text.size()); ++k) if (text[k] == '\n') ++line;
            i = end == std::string::npos ? text.size() : end + 2;
            continue;
        }
        if (std::isalpha(static_cast<unsigned char>(c)) || c == '_')
        {
            const std::size_t start = i;
            while (i < text.size() && (std::isalnum(static_cast<unsigned char>(text[i])) || text[i] == '_')) ++i;
            keyword = text.substr(start, i - start);
            continue;
        }
        if (std::isdigit(static_cast<unsigned char>(c)) || c == '.')
        {
            // the number's magnitude, with traps held (strtod raises overflow on 1e400)
            std::fenv_t env;
            std::feholdexcept(&env);
            char* end = nullptr;
            errno = 0;
            const double x = std::strtod(text.c_str() + i, &end);
            const bool overflow = errno == ERANGE && std::isinf(x);
            std::feclearexcept(FE_ALL_EXCEPT);
            std::fesetenv(&env);
            const std::size_t n = end > text.c_str() + i ? end - (text.c_str() + i) : 1;
            if (overflow)
            {
                FatalErrorInFunction
                    << keyword.c_str() << ' ' << text.substr(i, n).c_str() << " in " << file << " (line " << line
                    << ") is beyond the range of a double (magnitude up to 1.8e308; it would read as"
                    << " infinity): give " << keyword.c_str() << " a finite value within its range"
                    << " (docs/user/)" << exit(FatalError);
            }
            i += n;
            continue;
        }
        ++i;
    }
}


void Foam::dpmDictionary::checkAcceleration(const vector& a, const word& name, const fileName& file)
{
    for (direction d = 0; d < vector::nComponents; ++d)
    {
        if (!(mag(a[d]) <= GREAT))
        {
            FatalErrorInFunction
                << name << " = " << a << " m/s^2 in " << file << ": each component must lie in"
                << " [-1e15, 1e15] m/s^2 (beyond, the particles' velocity kicks overflow)" << exit(FatalError);
        }
    }
}


void Foam::dpmDictionary::checkTimeStep(const dpm::Settings& s)
{
    // the kicks' acceleration: gravity and externalAcceleration
    vector a(Zero);
    for (direction d = 0; d < vector::nComponents; ++d) a[d] = s.gravity[d] + s.externalAcceleration[d];
    if (!(mag(a) > 0) || s.species.empty()) return;
    scalar dMin = GREAT;
    for (const dpm::Species& sp : s.species) dMin = min(dMin, 2*sp.radius);
    const scalar tFall = std::sqrt(dMin/mag(a));
    const scalar ratio = s.deltaT/tFall;
    if (ratio <= timeStepBounds::warn) return;
    std::ostringstream os;
    os << "deltaT " << s.deltaT << " s in system/controlDict is " << ratio << " times the free-fall time"
       << " over a particle diameter, sqrt(d/|g|) = " << tFall << " s (d = " << dMin << " m, |g| = " << mag(a)
       << " m/s^2). The gravity kicks (one per DT) then miss the potential energy by up to about "
       << 0.5*ratio << " of the energy input (splittingError in postProcessing/energyBudget.dat, in proportion"
       << " to DT: measured 0.04 at 0.1 and 0.5 at 1 sqrt(d/|g|) in the settling bed, 0.007 and 0.08 in the"
       << " bubbling bed, docs/user/faults.md)";
    const scalar advised = timeStepBounds::warn*tFall;
    if (ratio > timeStepBounds::refuse)
    {
        FatalErrorInFunction
            << os.str().c_str() << ": the results would be wrong. Set deltaT in system/controlDict to at most "
            << advised << " s (0.1 sqrt(d/|g|))" << exit(FatalError);
    }
    WarningInFunction
        << nl << "    " << os.str().c_str() << nl
        << "    Set deltaT in system/controlDict to at most " << advised << " s (0.1 sqrt(d/|g|)) for an energy"
        << " budget within about 4%" << nl << endl;
}
