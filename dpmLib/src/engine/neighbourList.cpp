// Neighbour lists: cell-grid binning of list centres, global builds and local relocations.
#include "dpm/engine/neighbourList.hpp"
#include "dpm/core/error.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace dpm {

int defaultNeighbourCapacity(int dimension, double minRadius, double maxRadius, double skin)
{
    if (!std::isfinite(minRadius) || minRadius <= 0) return 4;  // no particles (yet)
    const double reach = (2.0*maxRadius + skin + minRadius)/minRadius;
    const double packing = dimension == 2 ? 0.907 : 0.741;
    return static_cast<int>(std::ceil(packing*std::pow(reach, dimension))) + 4;
}

template<int D>
void NeighbourList<D>::init(const Box<D>& box, int n, int capacity, double maxRadius, double skin)
{
    box_ = box;
    skin_ = skin;
    capacity_ = capacity;
    const double cutoff = 2.0*maxRadius + skin;
    cutoff_ = cutoff;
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
        c_[d].assign(n, 0.0);
    }
    head_.assign(nTotal, -1);
    makeStencils();
    next_.assign(n, -1);
    prev_.assign(n, -1);
    cellOf_.assign(n, -1);
    mark_.assign(n, 0u);
    stamp_ = 0;
    list_.assign(static_cast<std::size_t>(n)*capacity_, -1);
    count_.assign(n, 0);
    lower_.assign(n, 0);
    total_ = 0;
}

template<int D>
int NeighbourList<D>::cellIndex(const std::array<double, D>& x) const
{
    int c = 0;
    for (int d = D - 1; d >= 0; --d)
    {
        const int k = std::clamp(static_cast<int>((x[d] - box_.lo[d])*invCellSize_[d]), 0, nCells_[d] - 1);
        c = c*nCells_[d] + k;
    }
    return c;
}

template<int D>
void NeighbourList<D>::insertInCell(int i, int cell)
{
    cellOf_[i] = cell;
    prev_[i] = -1;
    next_[i] = head_[cell];
    if (head_[cell] >= 0) prev_[head_[cell]] = i;
    head_[cell] = i;
}

template<int D>
void NeighbourList<D>::removeFromCell(int i)
{
    if (prev_[i] >= 0) next_[prev_[i]] = next_[i];
    else head_[cellOf_[i]] = next_[i];
    if (next_[i] >= 0) prev_[next_[i]] = prev_[i];
}

template<int D>
void NeighbourList<D>::makeStencils()
{
    for (int d = 0; d < D; ++d)
    {
        axisNeighbours_[d].assign(nCells_[d], {0, 0, 0});
        axisCount_[d].assign(nCells_[d], 0);
        for (int k = 0; k < nCells_[d]; ++k)
        {
            auto& nb = axisNeighbours_[d][k];
            int& count = axisCount_[d][k];
            for (int o = -1; o <= 1; ++o)
            {
                int kk = k + o;
                if (box_.periodic[d]) kk = (kk + nCells_[d]) % nCells_[d];
                else if (kk < 0 || kk >= nCells_[d]) continue;
                if (std::find(nb.begin(), nb.begin() + count, kk) == nb.begin() + count) nb[count++] = kk;
            }
        }
    }
}

// The cells of i's stencil that lie within the cutoff of i's centre (a corner cell of the 3 x 3 x 3
// is out of reach about half the time), in the order of an odometer over the directions, x fastest.
template<int D>
template<class Visit>
void NeighbourList<D>::forEachNear(int i, Visit&& visit) const
{
    const std::array<int, 3>* nb[D];
    int nNb[D];
    double gap2[D][3];      // per direction and stencil entry: squared distance from the centre to its cells
    for (int d = 0, c = cellOf_[i]; d < D; ++d)
    {
        const int k = c % nCells_[d];
        c /= nCells_[d];
        nb[d] = &axisNeighbours_[d][k];
        nNb[d] = axisCount_[d][k];
        const double f = std::clamp((c_[d][i] - box_.lo[d])*invCellSize_[d] - k, 0.0, 1.0);
        const double below = f/invCellSize_[d], above = (1.0 - f)/invCellSize_[d];
        const int n = nCells_[d];
        for (int e = 0; e < nNb[d]; ++e)
        {
            // with fewer than 3 cells a direction a neighbour is both below and above: no pruning
            const int kk = (*nb[d])[e];
            gap2[d][e] = n < 3 || kk == k ? 0.0 : (kk == (k + n - 1) % n ? below*below : above*above);
        }
    }
    const double reach2 = cutoff_*cutoff_*(1.0 + 1e-6);     // a margin for the round-off of the gaps
    const int* const head = head_.data();
    const int* const next = next_.data();
    auto visitCell = [&](int cell) { for (int j = head[cell]; j >= 0; j = next[j]) if (j != i) visit(j); };
    if constexpr (D == 2)
    {
        for (int b = 0; b < nNb[1]; ++b)
            for (int a = 0; a < nNb[0]; ++a)
                if (gap2[1][b] + gap2[0][a] < reach2) visitCell((*nb[1])[b]*nCells_[0] + (*nb[0])[a]);
    }
    else
    {
        for (int c = 0; c < nNb[2]; ++c)
            for (int b = 0; b < nNb[1]; ++b)
                for (int a = 0; a < nNb[0]; ++a)
                    if (gap2[2][c] + gap2[1][b] + gap2[0][a] < reach2)
                        visitCell(((*nb[2])[c]*nCells_[1] + (*nb[1])[b])*nCells_[0] + (*nb[0])[a]);
    }
}

// Branch-free: each candidate is written, and kept by adding the test's outcome (most candidates of
// the 3^D cells are out of reach, at random: a branch on the test mispredicts often). The centres are
// read through local pointers, which the writes to out cannot alias. More than capacity found: out
// holds capacity + 1 entries, which both callers report as an overflow.
template<int D>
void NeighbourList<D>::findNeighbours(int i, const std::vector<double>& radius, std::vector<int>& out) const
{
    out.resize(capacity_ + 1);
    int* const found = out.data();
    const double* c[D];
    double ci[D];
    for (int d = 0; d < D; ++d) { c[d] = c_[d].data(); ci[d] = c_[d][i]; }
    const double* const R = radius.data();
    const double Ri = R[i];
    const Box<D>& box = box_;
    int m = 0;
    bool overflowed = false;
    forEachNear(i, [&](int j)
    {
        double r2 = 0;
        for (int d = 0; d < D; ++d)
        {
            const double dx = box.minImage(d, ci[d] - c[d][j]);
            r2 += dx*dx;
        }
        const double cut = Ri + R[j] + skin_;
        found[m] = j;
        m += r2 < cut*cut;
        if (m > capacity_) { overflowed = true; m = capacity_; }
    });
    out.resize(overflowed ? capacity_ + 1 : m);
}

template<int D>
void NeighbourList<D>::overflow(int i) const
{
    std::ostringstream os;
    os << "neighbour list too small for the particles: particle " << i << " has more than "
       << capacity_ << " neighbours within the skin. Raise neighbourList size or lower skin";
    throw Error(os.str());
}

template<int D>
void NeighbourList<D>::add(int i, int j)
{
    if (count_[i] == capacity_) overflow(i);
    int* first = list_.data() + static_cast<std::size_t>(i)*capacity_;
    if (j < i)                      // into the lower part: its first higher entry moves to the end
    {
        first[count_[i]] = first[lower_[i]];
        first[lower_[i]++] = j;
    }
    else first[count_[i]] = j;
    ++count_[i];
    ++total_;
}

template<int D>
void NeighbourList<D>::remove(int i, int j)
{
    int* first = list_.data() + static_cast<std::size_t>(i)*capacity_;
    int* last = first + count_[i] - 1;
    int* const mid = first + lower_[i];             // j is looked for in its part only
    int* const end = j < i ? mid : last + 1;
    int* it = std::find(j < i ? first : mid, end, j);
    if (it == end) return;
    if (it < first + lower_[i])     // from the lower part: its last entry fills the gap, the list's last fills that
    {
        int* lastLower = first + --lower_[i];
        *it = *lastLower;
        *lastLower = *last;
    }
    else *it = *last;
    --count_[i];
    --total_;
}

template<int D>
void NeighbourList<D>::buildAll(const std::array<std::vector<double>, D>& c, const std::vector<double>& radius)
{
    const int n = static_cast<int>(radius.size());
    std::fill(head_.begin(), head_.end(), -1);
    for (int i = n - 1; i >= 0; --i)
    {
        std::array<double, D> x{};
        for (int d = 0; d < D; ++d) { x[d] = c[d][i] + box_.wrapShift(d, c[d][i]); c_[d][i] = x[d]; }
        insertInCell(i, cellIndex(x));
    }
    int overflowed = -1;
    #pragma omp parallel
    {
        std::vector<int> found;
        #pragma omp for schedule(static)
        for (int i = 0; i < n; ++i)
        {
            findNeighbours(i, radius, found);
            if (static_cast<int>(found.size()) > capacity_) { overflowed = i; continue; }
            std::sort(found.begin(), found.end());
            std::copy(found.begin(), found.end(), list_.begin() + static_cast<std::size_t>(i)*capacity_);
            count_[i] = static_cast<int>(found.size());
            lower_[i] = static_cast<int>(std::lower_bound(found.begin(), found.end(), i) - found.begin());
        }
    }
    if (overflowed >= 0) overflow(overflowed);
    total_ = 0;
    for (int i = 0; i < n; ++i) total_ += count_[i];
}

// Only the neighbours that change are edited: i is removed from the lists of those it leaves and added
// to those of the new ones (most stay: i moved by skin/2 at most); i's own list is remade.
template<int D>
void NeighbourList<D>::relocate(int i, const std::array<double, D>& x, const std::vector<double>& radius)
{
    std::array<double, D> w{};
    for (int d = 0; d < D; ++d) { w[d] = x[d] + box_.wrapShift(d, x[d]); c_[d][i] = w[d]; }
    const int cell = cellIndex(w);
    if (cell != cellOf_[i]) { removeFromCell(i); insertInCell(i, cell); }
    static thread_local std::vector<int> found;
    findNeighbours(i, radius, found);
    if (stamp_ >= 0xfffffff0u) { std::fill(mark_.begin(), mark_.end(), 0u); stamp_ = 0; }
    const unsigned isNew = stamp_ += 2, isKept = isNew + 1;
    for (int j : found) mark_[j] = isNew;
    for (const int* k = begin(i); k != end(i); ++k)
    {
        if (mark_[*k] == isNew) mark_[*k] = isKept;
        else remove(*k, i);
    }
    total_ -= count_[i];
    count_[i] = 0;
    lower_[i] = 0;
    for (int j : found)
    {
        add(i, j);
        if (mark_[j] == isNew) add(j, i);
    }
}

template class NeighbourList<2>;
template class NeighbourList<3>;

} // namespace dpm
