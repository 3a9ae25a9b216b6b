// Building the softSphere pair list from a cell grid (periodic wrap, walls) and merging histories.
#include "dpm/models/softSphere/contactList.hpp"

#include <algorithm>
#include <cmath>

namespace dpm {

namespace {

//- Cells of side >= reach over the box, the particles binned into them (linked lists).
template<int D>
struct CellGrid
{
    std::array<int, D> n{};
    std::array<double, D> h{};
    std::vector<int> head, next;

    CellGrid(const ParticleStore<D>& p, const Box<D>& box, double reach)
    {
        int total = 1;
        for (int d = 0; d < D; ++d)
        {
            n[d] = std::max(1, static_cast<int>(std::floor(box.length[d]/reach)));
            h[d] = box.length[d]/n[d];
            total *= n[d];
        }
        head.assign(total, -1);
        next.assign(p.size(), -1);
        for (std::size_t i = 0; i < p.size(); ++i)
        {
            const int c = cellOf(p, box, i);
            next[i] = head[c];
            head[c] = static_cast<int>(i);
        }
    }

    int coordinate(const Box<D>& box, int d, double x) const
    {
        return std::clamp(static_cast<int>(std::floor((x - box.lo[d])/h[d])), 0, n[d] - 1);
    }

    int cellOf(const ParticleStore<D>& p, const Box<D>& box, std::size_t i) const
    {
        int c = 0, stride = 1;
        for (int d = 0; d < D; ++d) { c += coordinate(box, d, p.r[d][i])*stride; stride *= n[d]; }
        return c;
    }

    //- The distinct cells next to (and including) cell coordinates k, appended to `cells`.
    void around(const Box<D>& box, const std::array<int, D>& k, std::vector<int>& cells) const
    {
        const std::size_t first = cells.size();
        cells.push_back(0);
        int stride = 1;
        for (int d = 0; d < D; ++d)
        {
            std::array<int, 3> along{};
            int nAlong = 0;
            for (int o = -1; o <= 1; ++o)
            {
                int m = k[d] + o;
                if (box.periodic[d]) m = (m + n[d]) % n[d];
                else if (m < 0 || m >= n[d]) continue;
                if (std::find(along.begin(), along.begin() + nAlong, m) == along.begin() + nAlong) along[nAlong++] = m;
            }
            const std::size_t last = cells.size();
            for (std::size_t c = first; c < last; ++c)
                for (int a = 1; a < nAlong; ++a) cells.push_back(cells[c] + along[a]*stride);
            for (std::size_t c = first; c < last; ++c) cells[c] += along[0]*stride;
            stride *= n[d];
        }
    }

    //- Every cell's neighbours (itself included), once: cells [start[c], start[c + 1]).
    void neighbours(const Box<D>& box, std::vector<int>& start, std::vector<int>& cells) const
    {
        const int total = static_cast<int>(head.size());
        start.assign(1, 0);
        cells.clear();
        for (int c = 0; c < total; ++c)
        {
            std::array<int, D> k{};
            int rest = c;
            for (int d = 0; d < D; ++d) { k[d] = rest % n[d]; rest /= n[d]; }
            around(box, k, cells);
            start.push_back(static_cast<int>(cells.size()));
        }
    }
};

} // namespace

template<int D>
void ContactList<D>::build(const ParticleStore<D>& p, const Box<D>& box, double skin)
{
    skin_ = skin;
    double rMax = 0;
    for (double R : p.radius) rMax = std::max(rMax, R);
    const CellGrid<D> grid(p, box, 2.0*rMax + skin);
    std::vector<int> start, cells;
    grid.neighbours(box, start, cells);
    std::vector<PairContact> fresh;
    fresh.reserve(pairs_.size() + pairs_.size()/8 + 16);
    std::vector<int> partners;
    for (std::size_t i = 0; i < p.size(); ++i)
    {
        const int own = grid.cellOf(p, box, i);
        partners.clear();
        for (int a = start[own]; a < start[own + 1]; ++a)
            for (int j = grid.head[cells[a]]; j >= 0; j = grid.next[j])
            {
                if (j <= static_cast<int>(i)) continue;
                double r2 = 0;
                for (int d = 0; d < D; ++d) { const double x = box.minImage(d, p.r[d][i] - p.r[d][j]); r2 += x*x; }
                const double reach = p.radius[i] + p.radius[j] + skin;
                if (r2 < reach*reach) partners.push_back(j);
            }
        std::sort(partners.begin(), partners.end());
        for (int j : partners) fresh.push_back({static_cast<int>(i), j, {}, false});
    }
    // carry the histories over (both lists are sorted by (i, j))
    auto old = pairs_.begin();
    for (PairContact& c : fresh)
    {
        while (old != pairs_.end() && (old->i < c.i || (old->i == c.i && old->j < c.j))) ++old;
        if (old != pairs_.end() && old->i == c.i && old->j == c.j) { c.xi = old->xi; c.touching = old->touching; }
    }
    pairs_.swap(fresh);
    for (int d = 0; d < D; ++d) r0_[d] = p.r[d];
    ++builds_;
}

template<int D>
bool ContactList<D>::stale(const ParticleStore<D>& p, const Box<D>& box) const
{
    if (r0_[0].size() != p.size()) return true;
    const double limit2 = 0.25*skin_*skin_;
    for (std::size_t i = 0; i < p.size(); ++i)
    {
        double s2 = 0;
        for (int d = 0; d < D; ++d) { const double x = box.minImage(d, p.r[d][i] - r0_[d][i]); s2 += x*x; }
        if (s2 > limit2) return true;
    }
    return false;
}

template class ContactList<2>;
template class ContactList<3>;

} // namespace dpm
