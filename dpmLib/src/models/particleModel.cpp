// Run-time selection of the particle model: the table of names and their constructors.
#include "dpm/models/particleModel.hpp"
#include "dpm/core/error.hpp"
#include "dpm/models/hardSphere/hardSphereModel.hpp"
#include "dpm/models/softSphere/softSphereModel.hpp"

#include <functional>
#include <utility>

namespace dpm {

namespace {

template<int D>
using Factory = std::function<std::unique_ptr<ParticleModel<D>>(ParticleStore<D>&, const Settings&, double)>;

//- Every model, by its dpmProperties name (one line a model).
template<int D>
std::vector<std::pair<std::string, Factory<D>>> models()
{
    return
    {
        {HardSphereModel<D>::typeName, [](ParticleStore<D>& p, const Settings& s, double t)
            { return std::make_unique<HardSphereModel<D>>(p, s, t); }},
        {SoftSphereModel<D>::typeName, [](ParticleStore<D>& p, const Settings& s, double t)
            { return std::make_unique<SoftSphereModel<D>>(p, s, t); }},
    };
}

} // namespace

std::vector<std::string> particleModelNames()
{
    std::vector<std::string> names;
    for (const auto& m : models<3>()) names.push_back(m.first);
    return names;
}

std::string savedParticleModel(const StateSource& r, const std::string& prefix)
{
    std::string saved;
    for (const std::string& m : particleModelNames()) if (r.has(prefix + "model." + m)) saved = m;
    return saved;
}

template<int D>
std::unique_ptr<ParticleModel<D>> makeParticleModel(ParticleStore<D>& particles, const Settings& s,
                                                    double startTime)
{
    for (const auto& [name, make] : models<D>())
        if (name == s.particleModel) return make(particles, s, startTime);
    std::string valid;
    for (const std::string& n : particleModelNames()) valid += (valid.empty() ? "" : ", ") + n;
    throw Error("Unknown particleModel " + s.particleModel + "; valid models: " + valid);
}

template std::unique_ptr<ParticleModel<2>> makeParticleModel(ParticleStore<2>&, const Settings&, double);
template std::unique_ptr<ParticleModel<3>> makeParticleModel(ParticleStore<3>&, const Settings&, double);

} // namespace dpm
