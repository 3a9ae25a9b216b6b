// Initial particle placement (random lattice fill, packed bed) and validation of given particles.
#pragma once
#include "dpm/core/box.hpp"
#include "dpm/core/particles.hpp"
#include "dpm/core/settings.hpp"

#include <string>

namespace dpm {

//- Place particles as InitialFill describes: N particles (or the number for the
//  solids fraction) on randomly chosen sites of a centred lattice (hexagonal in
//  2-D, body-centred cubic in 3-D) with the largest spacing that fits, each moved
//  randomly within half the remaining gap; Maxwellian velocities scaled to the
//  exact granular temperature with zero total momentum. Reproducible from the seed.
template<int D>
ParticleStore<D> generateParticles(const Settings& s, const InitialFill& fill, bool rotating);

//- Particles at the positions (and velocities) listed in fill.
template<int D>
ParticleStore<D> listedParticles(const Settings& s, const InitialFill& fill, bool rotating);

//- Stop with a message naming the particle if any particle lies outside the
//  domain, has a non-positive radius, or overlaps another one.
template<int D>
void validateParticles(const ParticleStore<D>& p, const Box<D>& box, const std::string& where,
                       bool overlapsAllowed = false);

//- Largest solids fraction the lattice fill reaches in a region (for messages).
double maxLatticeFraction(int dimension);

} // namespace dpm
