// particleModel auto: parse the study's table, place the case on its nearest scene, pick and apply the cheapest choice.
#include "dpm/models/modelChoice.hpp"
#include "dpm/core/error.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <tuple>

namespace dpm {

namespace {

std::vector<std::string> split(const std::string& s, char sep)
{
    std::vector<std::string> out;
    std::string item;
    std::istringstream in(s);
    while (std::getline(in, item, sep)) out.push_back(item);
    if (!s.empty() && s.back() == sep) out.emplace_back();
    return out;
}

double number(const std::string& s, const std::string& what)
{
    std::size_t used = 0;
    double v = 0;
    try { v = std::stod(s, &used); } catch (const std::exception&) { used = 0; }
    if (used == 0 || used != s.size()) throw Error("modelChoices: " + what + " '" + s + "' is not a number");
    return v;
}

std::string fixed(double v)
{
    std::ostringstream os;
    os.precision(3);
    os << v;
    return os.str();
}

} // namespace

std::vector<ModelChoiceRow> parseModelChoices(const std::string& text)
{
    std::vector<ModelChoiceRow> rows;
    std::istringstream in(text);
    std::string line;
    bool header = true;
    while (std::getline(in, line))
    {
        if (line.empty() || line[0] == '#') continue;
        if (header) { header = false; continue; }          // scene,choice,cost,requiredAccuracy,entries
        const std::vector<std::string> f = split(line, ',');
        if (f.size() != 5) throw Error("modelChoices: row '" + line + "' has " + std::to_string(f.size())
                                       + " fields, not 5 (scene,choice,cost,requiredAccuracy,entries)");
        ModelChoiceRow r{f[0], f[1], number(f[2], "cost"), number(f[3], "requiredAccuracy"), {}};
        for (const std::string& e : split(f[4], ';'))
        {
            if (e.empty()) continue;
            const std::size_t eq = e.find('=');
            if (eq == std::string::npos) throw Error("modelChoices: entry '" + e + "' is not key=value");
            r.entries.emplace_back(e.substr(0, eq), e.substr(eq + 1));
        }
        rows.push_back(r);
    }
    return rows;
}

template<int D>
SceneIndicators particleIndicators(const ParticleStore<D>& p, const Settings& s)
{
    SceneIndicators in;
    double volume = 0, mass = 0, kinetic = 0, box = 1, diameter = 0;
    std::array<double, D> momentum{};
    for (std::size_t i = 0; i < p.size(); ++i)
    {
        const double r = p.radius[i];
        volume += D == 2 ? M_PI*r*r : 4.0/3.0*M_PI*r*r*r;
        mass += p.mass[i];
        diameter = std::max(diameter, 2*r);
        for (int d = 0; d < D; ++d)
        {
            momentum[d] += p.mass[i]*p.v[d][i];
            kinetic += p.mass[i]*p.v[d][i]*p.v[d][i];
        }
    }
    for (int d = 0; d < D; ++d) box *= s.domain.hi[d] - s.domain.lo[d];
    in.solidsFraction = box > 0 ? volume/box : 0;
    double meanSquare = 0;
    for (int d = 0; d < D; ++d) meanSquare += momentum[d]*momentum[d];
    const double T = mass > 0 ? (kinetic - meanSquare/mass)/(D*mass) : 0;      // <v'^2>/D
    // the height the particles can fall: their mass centre above the floor (the box's side
    // gravity points to, along gravity's largest component)
    int axis = 0;
    for (int d = 1; d < D; ++d) if (std::abs(s.gravity[d]) > std::abs(s.gravity[axis])) axis = d;
    const double g = std::abs(s.gravity[axis]);
    double centre = 0;
    for (std::size_t i = 0; i < p.size(); ++i) centre += p.mass[i]*p.r[axis][i];
    centre = mass > 0 ? centre/mass : 0;
    const double fall = s.gravity[axis] < 0 ? centre - s.domain.lo[axis] : s.domain.hi[axis] - centre;
    in.agitation = g > 0 && fall > 0 ? T/(g*fall) : std::numeric_limits<double>::infinity();
    in.restitution = s.particleParticle.e;
    return in;
}

std::pair<std::string, std::string> nearestScene(const SceneIndicators& in)
{
    const std::string phi = "solids fraction " + fixed(in.solidsFraction);
    if (in.gas)
    {
        if (in.uOverUmf >= 0 && in.uOverUmf < 1)
            return {"settlingBed", "a bed below minimum fluidization (u/u_mf = " + fixed(in.uOverUmf) + ", " + phi + ")"};
        return {"bubblingBed", "a gas-fluidized bed (u/u_mf = " + (in.uOverUmf >= 0 ? fixed(in.uOverUmf) : "unknown")
                + ", " + phi + ")"};
    }
    if (in.agitation >= 1)
        return {in.restitution < 1 ? "haffCooling" : "enskogGas",
                std::string(in.restitution < 1 ? "a cooling granular gas" : "an elastic granular gas") + " (T/(g h) = "
                + fixed(in.agitation) + " >= 1, e = " + fixed(in.restitution) + ", " + phi + ")"};
    return {"settlingBed", "particles that settle under gravity (T/(g h) = " + fixed(in.agitation) + " < 1, " + phi + ")"};
}

ModelChoice chooseModel(const std::vector<ModelChoiceRow>& table, const SceneIndicators& in, double accuracy)
{
    ModelChoice c;
    std::tie(c.scene, c.why) = nearestScene(in);
    c.accuracy = accuracy;
    c.row.scene = c.scene;
    c.row.choice = "hardSphere";
    for (const ModelChoiceRow& r : table)
    {
        if (r.scene != c.scene || r.requiredAccuracy > accuracy) continue;
        const bool soft = std::find(r.entries.begin(), r.entries.end(),
                                    std::make_pair(std::string("particleModel"), std::string("softSphere"))) != r.entries.end();
        if (soft && in.particleFlux) continue;
        if (!c.measured || r.cost < c.row.cost) c.row = r;
        c.measured = true;
    }
    // the exact model unless the choice is clearly cheaper: costs within 10% are timing noise
    for (const ModelChoiceRow& r : table)
        if (r.scene == c.scene && r.choice == "hardSphere" && c.measured && c.row.cost > 0.9*r.cost) c.row = r;
    return c;
}

void applyChoice(Settings& s, const ModelChoiceRow& row)
{
    double largest = 0;
    for (const Species& sp : s.species) largest = std::max(largest, 2*sp.radius);
    s.particleModel = "hardSphere";
    for (const auto& [key, value] : row.entries)
    {
        if (key == "particleModel") s.particleModel = value;
        else if (key == "softSphereCoeffs.maxOverlap")
        {
            s.softSphere.maxOverlap = number(value, key);
            s.softSphere.kn = 0;                    // the stiffness from the overlap, not a user's kn
        }
        else if (key == "softSphereCoeffs.impactVelocity") s.softSphere.impactVelocity = number(value, key);
        else if (key == "softSphereCoeffs.stepsPerContact") s.softSphere.stepsPerContact = static_cast<int>(number(value, key));
        else if (key == "collision.minco") s.minco = number(value, key);
        else if (key == "collision.tcModel.contactDuration") s.tcContactDuration = number(value, key);
        else if (key == "neighbourList.skin") s.neighbourList.skin = number(value, key)*largest;
        else throw Error("modelChoices: choice " + row.choice + " sets " + key + "; particleModel auto can set particleModel,"
                         " softSphereCoeffs.maxOverlap, .impactVelocity, .stepsPerContact, collision.minco,"
                         " collision.tcModel.contactDuration, neighbourList.skin");
    }
}

template SceneIndicators particleIndicators(const ParticleStore<2>&, const Settings&);
template SceneIndicators particleIndicators(const ParticleStore<3>&, const Settings&);

} // namespace dpm
