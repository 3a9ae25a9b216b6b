// Verlet lists under local updates: after any sequence of relocations each list holds exactly the pairs
// within the cutoff (against all pairs by brute force), symmetrically, lower indices before higher ones.
#include "dpm/engine/neighbourList.hpp"

#include <gtest/gtest.h>

#include <random>
#include <set>

using namespace dpm;

namespace {

//- Checks every list of n particles with centres c against the brute-force set of pairs closer than
//  R_i + R_j + skin (minimum image where periodic); the partition and the total count.
template<int D>
void expectExact(const NeighbourList<D>& nl, const Box<D>& box, const std::array<std::vector<double>, D>& c,
                 const std::vector<double>& R, double skin)
{
    const int n = static_cast<int>(R.size());
    std::size_t total = 0;
    for (int i = 0; i < n; ++i)
    {
        std::set<int> expected, listed;
        for (int j = 0; j < n; ++j)
        {
            if (j == i) continue;
            double r2 = 0;
            for (int d = 0; d < D; ++d) { const double dx = box.minImage(d, c[d][i] - c[d][j]); r2 += dx*dx; }
            if (r2 < (R[i] + R[j] + skin)*(R[i] + R[j] + skin)) expected.insert(j);
        }
        for (const int* k = nl.begin(i); k != nl.end(i); ++k)
        {
            EXPECT_TRUE(listed.insert(*k).second) << "particle " << i << " lists " << *k << " twice";
            if (k < nl.beginUpper(i)) EXPECT_LT(*k, i) << "particle " << i << ": a higher index in the lower part";
            else EXPECT_GT(*k, i) << "particle " << i << ": a lower index in the higher part";
        }
        ASSERT_EQ(listed, expected) << "particle " << i;
        total += listed.size();
    }
    EXPECT_EQ(nl.totalEntries(), total);
}

//- n particles of two sizes (R 0.5 and 0.75 mm, skin 0.4 mm: cutoff 1.9 mm) at random in the box of
//  ds, 3,000 relocations of random particles by up to two diameters (each one remakes its own entries
//  and edits its neighbours' lists), checked every 500 and at the end; then a full rebuild gives the
//  same sets. Walls keep the centres inside.
template<int D>
void relocateAndCheck(const DomainSettings& ds, int n, int capacity)
{
    const Box<D> box(ds);
    const double skin = 0.4e-3;
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> u(0, 1);
    std::array<std::vector<double>, D> c;
    std::vector<double> R(n);
    auto inside = [&](int d, double x, double r)
    { return box.periodic[d] ? x + box.wrapShift(d, x) : std::min(std::max(x, ds.lo[d] + r), ds.hi[d] - r); };
    for (int i = 0; i < n; ++i)
    {
        R[i] = i % 3 == 0 ? 0.75e-3 : 0.5e-3;
        for (int d = 0; d < D; ++d) c[d].push_back(inside(d, ds.lo[d] + (ds.hi[d] - ds.lo[d])*u(rng), R[i]));
    }
    NeighbourList<D> nl;
    nl.init(box, n, capacity, 0.75e-3, skin);
    nl.buildAll(c, R);
    expectExact<D>(nl, box, c, R, skin);
    for (int k = 1; k <= 3000; ++k)
    {
        const int i = static_cast<int>(u(rng)*n) % n;
        std::array<double, D> x{};
        for (int d = 0; d < D; ++d) { x[d] = inside(d, c[d][i] + 2e-3*(2*u(rng) - 1), R[i]); c[d][i] = x[d]; }
        nl.relocate(i, x, R);
        if (k % 500 == 0) expectExact<D>(nl, box, c, R, skin);
    }
    nl.buildAll(c, R);
    expectExact<D>(nl, box, c, R, skin);
}

} // namespace

// 300 disks in a 2-D box periodic in x (15 cells), walls in y (10 cells).
TEST(NeighbourList, LocalUpdatesKeepExactSymmetricPartitionedLists)
{
    DomainSettings ds;
    ds.dimension = 2;
    ds.hi = {0.03, 0.02, 0};
    ds.periodic = {true, false, false};
    relocateAndCheck<2>(ds, 300, 64);
}

// 300 spheres in 3-D: periodic in x (6 cells) and in a narrow z (5 mm, 2 cells: a neighbour cell is
// both below and above, so the relocations' search cannot leave it out by distance), walls in y (5
// cells, the cells next to them only partly in reach).
TEST(NeighbourList, LocalUpdatesKeepExactListsIn3DWithANarrowPeriodicDirection)
{
    DomainSettings ds;
    ds.dimension = 3;
    ds.hi = {0.012, 0.01, 0.005};
    ds.periodic = {true, false, true};
    relocateAndCheck<3>(ds, 300, 128);
}
