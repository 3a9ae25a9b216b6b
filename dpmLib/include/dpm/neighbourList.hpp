// Verlet neighbour lists built through a cell list (section 2.3), stored compressed (CSR).
#pragma once
#include "dpm/box.hpp"

#include <array>
#include <vector>

namespace dpm {

//- Full (symmetric) lists: j is a neighbour of i, and i of j, when their surface
//  gap is below `skin` at the build time. Built in O(N) from a cell list whose
//  cells are at least one cutoff (2 R_max + skin) wide; parallel over particles.
template<int D>
class NeighbourList
{
public:
    //- Build from positions p (taken at one common time) and radii.
    void build(const Box<D>& box, const std::array<std::vector<double>, D>& p,
               const std::vector<double>& radius, double maxRadius, double skin);

    const int* begin(int i) const { return list_.data() + start_[i]; }
    const int* end(int i) const { return list_.data() + start_[i + 1]; }
    std::size_t totalEntries() const { return list_.size(); }

private:
    template<class Visit>
    void forEachCandidate(const Box<D>& box, const std::array<std::vector<double>, D>& p,
                          int i, Visit&& visit) const;
    void binParticles(const Box<D>& box, const std::array<std::vector<double>, D>& p, double cutoff);

    std::vector<int> start_, list_;
    std::array<int, D> nCells_{};
    std::array<double, D> invCellSize_{};
    std::vector<int> cellOf_, cellStart_, cellParticles_;
};

} // namespace dpm
