// Cell-list construction of the Verlet neighbour lists.
#include "dpm/neighbourList.hpp"
#include "dpm/error.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <sstream>

namespace dpm {

template<int D>
void NeighbourList<D>::binParticles(const Box<D>& box, const std::array<std::vector<double>, D>& p,
                                    double cutoff)
{
    const int n = static_cast<int>(p[0].size());
    int nTotal = 1;
    for (int d = 0; d < D; ++d)
    {
        if (box.periodic[d] && box.length[d] < 2.0*cutoff)
        {
            std::ostringstream os;
            os << "periodic direction " << d << " is " << box.length[d]
               << " m long, less than two neighbour cutoffs (2 x " << cutoff
               << " m): enlarge the box or reduce neighbourList skin";
            throw Error(os.str());
        }
        nCells_[d] = std::max(1, static_cast<int>(std::floor(box.length[d]/cutoff)));
        invCellSize_[d] = nCells_[d]/box.length[d];
        nTotal *= nCells_[d];
    }
    cellOf_.resize(n);
    cellStart_.assign(nTotal + 1, 0);
    for (int i = 0; i < n; ++i)
    {
        int c = 0;
        for (int d = D - 1; d >= 0; --d)
        {
            const double x = p[d][i] + box.wrapShift(d, p[d][i]);
            const int k = std::clamp(static_cast<int>((x - box.lo[d])*invCellSize_[d]), 0, nCells_[d] - 1);
            c = c*nCells_[d] + k;
        }
        cellOf_[i] = c;
        ++cellStart_[c + 1];
    }
    std::partial_sum(cellStart_.begin(), cellStart_.end(), cellStart_.begin());
    cellParticles_.resize(n);
    std::vector<int> fill(cellStart_.begin(), cellStart_.end() - 1);
    for (int i = 0; i < n; ++i) cellParticles_[fill[cellOf_[i]]++] = i;
}

template<int D>
template<class Visit>
void NeighbourList<D>::forEachCandidate(const Box<D>& box, const std::array<std::vector<double>, D>& p,
                                        int i, Visit&& visit) const
{
    // Cell coordinates of i, then the distinct neighbouring cells in each direction.
    std::array<int, D> k{};
    int c = cellOf_[i];
    for (int d = 0; d < D; ++d) { k[d] = c % nCells_[d]; c /= nCells_[d]; }
    std::array<std::array<int, 3>, D> nb{};
    std::array<int, D> nNb{};
    for (int d = 0; d < D; ++d)
    {
        nNb[d] = 0;
        for (int o = -1; o <= 1; ++o)
        {
            int kk = k[d] + o;
            if (box.periodic[d]) kk = (kk + nCells_[d]) % nCells_[d];
            else if (kk < 0 || kk >= nCells_[d]) continue;
            bool seen = false;
            for (int q = 0; q < nNb[d]; ++q) seen = seen || nb[d][q] == kk;
            if (!seen) nb[d][nNb[d]++] = kk;
        }
    }
    std::array<int, D> idx{};
    while (true)
    {
        int cell = 0;
        for (int d = D - 1; d >= 0; --d) cell = cell*nCells_[d] + nb[d][idx[d]];
        for (int q = cellStart_[cell]; q < cellStart_[cell + 1]; ++q)
        {
            const int j = cellParticles_[q];
            if (j != i) visit(j);
        }
        int d = 0;
        while (d < D && ++idx[d] == nNb[d]) { idx[d] = 0; ++d; }
        if (d == D) break;
    }
    (void)p;
}

template<int D>
void NeighbourList<D>::build(const Box<D>& box, const std::array<std::vector<double>, D>& p,
                             const std::vector<double>& radius, double maxRadius, double skin)
{
    const int n = static_cast<int>(radius.size());
    binParticles(box, p, 2.0*maxRadius + skin);
    auto scan = [&](int i, auto&& keep)
    {
        forEachCandidate(box, p, i, [&](int j)
        {
            double r2 = 0;
            for (int d = 0; d < D; ++d)
            {
                const double dx = box.minImage(d, p[d][i] - p[d][j]);
                r2 += dx*dx;
            }
            const double cut = radius[i] + radius[j] + skin;
            if (r2 < cut*cut) keep(j);
        });
    };
    start_.assign(n + 1, 0);
    #pragma omp parallel for schedule(static)
    for (int i = 0; i < n; ++i)
    {
        int count = 0;
        scan(i, [&](int) { ++count; });
        start_[i + 1] = count;
    }
    std::partial_sum(start_.begin(), start_.end(), start_.begin());
    list_.resize(start_[n]);
    #pragma omp parallel for schedule(static)
    for (int i = 0; i < n; ++i)
    {
        int q = start_[i];
        scan(i, [&](int j) { list_[q++] = j; });
        std::sort(list_.begin() + start_[i], list_.begin() + q);
    }
}

template class NeighbourList<2>;
template class NeighbourList<3>;

} // namespace dpm
