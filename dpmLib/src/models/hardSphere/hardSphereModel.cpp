// The hardSphere model: the event engine built over the particles, rebuilt around restored ones.
#include "dpm/models/hardSphere/hardSphereModel.hpp"

namespace dpm {

template<int D>
HardSphereModel<D>::HardSphereModel(ParticleStore<D>& particles, const Settings& s, double startTime)
:
    p_(particles), s_(s), engine_(makeEventEngine<D>(particles, s, startTime))
{}

template<int D>
void HardSphereModel<D>::save(StateSink& w, const std::string& prefix) const
{
    engine_->stats().save(w, prefix + "engine.");
    // the TC model's memory, so that a restart continues bit-identically
    if (!engine_->lastCollisionTimes().empty()) w.put(prefix + "engine.lastCollision", engine_->lastCollisionTimes());
}

template<int D>
void HardSphereModel<D>::restore(const StateSource& r, const std::string& prefix, double time)
{
    EngineStats st;
    st.restore(r, prefix + "engine.");
    engine_ = makeEventEngine<D>(p_, s_, time);
    engine_->setStats(st);
    // a state saved without the TC model: no particle counts as having collided recently
    if (r.has(prefix + "engine.lastCollision")) engine_->setLastCollisionTimes(r.get(prefix + "engine.lastCollision"));
}

template class HardSphereModel<2>;
template class HardSphereModel<3>;

} // namespace dpm
