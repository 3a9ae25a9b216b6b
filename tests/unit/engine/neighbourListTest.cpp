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

} // namespace

// 300 disks of two sizes in a 2-D box periodic in x, walls in y; 3,000 relocations of random particles
// by up to two diameters (each one remakes its own entries and its neighbours' entries of it), checked
// every 500 and at the end; then a full rebuild gives the same sets.
TEST(NeighbourList, LocalUpdatesKeepExactSymmetricPartitionedLists)
{
    DomainSettings ds;
    ds.dimension = 2;
    ds.hi = {0.03, 0.02, 0};
    ds.periodic = {true, false, false};
    const Box<2> box(ds);
    const int n = 300;
    const double skin = 0.4e-3;
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> u(0, 1);
    std::array<std::vector<double>, 2> c;
    std::vector<double> R(n);
    for (int i = 0; i < n; ++i)
    {
        R[i] = i % 3 == 0 ? 0.75e-3 : 0.5e-3;
        c[0].push_back(0.03*u(rng));
        c[1].push_back(R[i] + (0.02 - 2*R[i])*u(rng));
    }
    NeighbourList<2> nl;
    nl.init(box, n, 64, 0.75e-3, skin);
    nl.buildAll(c, R);
    expectExact<2>(nl, box, c, R, skin);
    for (int k = 1; k <= 3000; ++k)
    {
        const int i = static_cast<int>(u(rng)*n) % n;
        std::array<double, 2> x{c[0][i] + 2e-3*(2*u(rng) - 1), c[1][i] + 2e-3*(2*u(rng) - 1)};
        x[0] += box.wrapShift(0, x[0]);
        x[1] = std::min(std::max(x[1], R[i]), 0.02 - R[i]);
        c[0][i] = x[0];
        c[1][i] = x[1];
        nl.relocate(i, x, R);
        if (k % 500 == 0) expectExact<2>(nl, box, c, R, skin);
    }
    nl.buildAll(c, R);
    expectExact<2>(nl, box, c, R, skin);
}
