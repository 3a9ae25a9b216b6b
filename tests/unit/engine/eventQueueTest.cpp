// Tournament-tree event queue against a brute-force minimum search.
#include "dpm/engine/eventQueue.hpp"
#include "dpm/engine/dynamics.hpp"

#include <gtest/gtest.h>
#include <random>

using namespace dpm;

TEST(EventQueue, MatchesBruteForceUnderRandomUpdates)
{
    for (int n : {1, 2, 3, 7, 64, 1000})
    {
        std::mt19937_64 rng(n);
        std::uniform_real_distribution<double> U(0, 1);
        std::vector<double> t(n);
        for (auto& x : t) x = U(rng) < 0.1 ? never : U(rng);
        EventQueue q;
        q.assign(t);
        for (int k = 0; k < 20000; ++k)
        {
            int best = 0;
            for (int i = 1; i < n; ++i) if (t[i] < t[best]) best = i;   // ties: lowest index
            ASSERT_EQ(q.topTime(), t[best]);
            ASSERT_EQ(q.top(), best);
            const int i = static_cast<int>(rng() % n);
            t[i] = U(rng) < 0.05 ? never : (U(rng) < 0.1 ? t[best] : U(rng));
            q.update(i, t[i]);
        }
    }
}
