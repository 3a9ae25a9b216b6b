// The softSphere model's pair list: pairs within a skin from a cell grid, kept with their contact histories.
#pragma once
#include "dpm/core/box.hpp"
#include "dpm/core/particles.hpp"

#include <array>
#include <vector>

namespace dpm {

//- A listed pair i < j and its Cundall-Strack tangential displacement (on i, relative to j).
struct PairContact
{
    int i = 0, j = 0;
    std::array<double, 3> xi{};
    bool touching = false;
};

//- Pairs whose surface gap is below `skin`, sorted by (i, j): the forces are summed in
//  this order whatever the list's age, so results do not depend on when it was built
//  (pairs apart add nothing). Rebuilt once a particle has moved skin/2 since the last
//  build, which no pair can close the skin in: no contact is missed.
template<int D>
class ContactList
{
public:
    //- List the pairs now; the histories of pairs listed before are carried over.
    void build(const ParticleStore<D>& p, const Box<D>& box, double skin);
    //- Whether some particle has moved skin/2 since the last build.
    bool stale(const ParticleStore<D>& p, const Box<D>& box) const;
    std::vector<PairContact>& pairs() { return pairs_; }
    const std::vector<PairContact>& pairs() const { return pairs_; }
    long builds() const { return builds_; }

private:
    std::vector<PairContact> pairs_;
    std::array<std::vector<double>, D> r0_;
    double skin_ = 0;
    long builds_ = 0;
};

} // namespace dpm
