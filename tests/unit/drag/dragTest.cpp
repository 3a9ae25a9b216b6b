// Drag closures: invariants of every registered law, hand-computed values, selection by name, bad input.
#include "dragStates.hpp"

using namespace dpm;
using namespace dpmTest;

// ---------------------------------------------------------------- selection by name

TEST(DragRegistry, ListsEveryLawOnceAndBuildsItByName)
{
    const std::vector<std::string> names = dragLawNames();
    const std::vector<std::string> expected{"ErgunWenYu", "WenYu", "DiFelice", "Happel",
                                            "ModifiedHappel", "KochHill", "Beetstra"};
    EXPECT_EQ(names, expected);
    for (const auto& entry : dragLawTable())
    {
        auto law = makeDragLaw(entry.name);
        ASSERT_TRUE(law);
        EXPECT_EQ(law->name(), entry.name);
        EXPECT_GT(std::string(entry.summary).size(), 10u);
        EXPECT_EQ(expectations().count(entry.name), 1u) << entry.name << " has no expectations";
    }
}

TEST(DragRegistry, UnknownNameListsTheValidOnes)
{
    try
    {
        makeDragLaw("Gidaspow");
        FAIL() << "no error for an unknown drag law";
    }
    catch (const Error& e)
    {
        const std::string msg = e.what();
        EXPECT_NE(msg.find("Gidaspow"), std::string::npos) << msg;
        for (const auto& name : dragLawNames()) EXPECT_NE(msg.find(name), std::string::npos) << msg;
    }
}

TEST(DragRegistry, UnknownCoefficientListsTheValidOnes)
{
    try
    {
        makeDragLaw("WenYu", {{"exponent", 3.0}});
        FAIL() << "no error for an unknown coefficient";
    }
    catch (const Error& e)
    {
        const std::string msg = e.what();
        EXPECT_NE(msg.find("exponent"), std::string::npos) << msg;
        EXPECT_NE(msg.find("n"), std::string::npos) << msg;
        EXPECT_NE(msg.find("alpha"), std::string::npos) << msg;
    }
    EXPECT_THROW(makeDragLaw("Happel", {{"n", 1.0}}), Error);
    EXPECT_THROW(makeDragLaw("Beetstra", {{"n", 1.0}}), Error);
}

TEST(DragRegistry, CoefficientsAreReadAndChecked)
{
    // Keywords reach the settings.
    auto wy = makeDragLaw("WenYu", {{"n", 0.0}});
    EXPECT_EQ(dynamic_cast<const WenYuDrag&>(*wy).settings().n, 0.0);
    auto wyAlpha = makeDragLaw("WenYu", {{"alpha", 4.7}});   // eq. 4.2: n = alpha - 2
    EXPECT_NEAR(dynamic_cast<const WenYuDrag&>(*wyAlpha).settings().n, 2.7, 1e-15);
    auto ewy = makeDragLaw("ErgunWenYu", {{"switchVoidage", 0.75}, {"n", 2.7}});
    EXPECT_EQ(dynamic_cast<const ErgunWenYuDrag&>(*ewy).settings().switchVoidage, 0.75);
    auto kh = makeDragLaw("KochHill", {{"switchReynolds", 20.0}});
    EXPECT_EQ(dynamic_cast<const KochHillDrag&>(*kh).settings().switchReynolds, 20.0);
    // Out of range, non-finite or contradictory.
    EXPECT_THROW(makeDragLaw("WenYu", {{"n", 2.7}, {"alpha", 4.7}}), Error);
    EXPECT_THROW(makeDragLaw("WenYu", {{"n", std::nan("")}}), Error);
    EXPECT_THROW(makeDragLaw("ErgunWenYu", {{"switchVoidage", 1.0}}), Error);
    EXPECT_THROW(makeDragLaw("ErgunWenYu", {{"switchVoidage", 0.0}}), Error);
    EXPECT_THROW(makeDragLaw("DiFelice", {{"alphaDip", -0.1}}), Error);
    EXPECT_THROW(makeDragLaw("KochHill", {{"switchReynolds", -1.0}}), Error);
    EXPECT_THROW(WenYuDrag(WenYuSettings{INFINITY}), Error);
}

TEST(DragRegistry, BadStateIsAnErrorNamingLawAndValue)
{
    auto law = makeDragLaw("ErgunWenYu");
    try
    {
        law->beta(state(1.2, 0.5));
        FAIL() << "no error for eps = 1.2";
    }
    catch (const Error& e)
    {
        const std::string msg = e.what();
        EXPECT_NE(msg.find("ErgunWenYu"), std::string::npos) << msg;
        EXPECT_NE(msg.find("1.2"), std::string::npos) << msg;
        EXPECT_NE(msg.find("(0, 1]"), std::string::npos) << msg;
    }
    EXPECT_THROW(law->beta(state(0.0, 0.5)), Error);
    EXPECT_THROW(law->beta(state(std::nan(""), 0.5)), Error);
    EXPECT_THROW(law->beta(state(0.5, -0.1)), Error);
    EXPECT_THROW(law->forceCoefficient(state(0.5, INFINITY)), Error);
    DragState s = state(0.5, 0.1);
    s.diameter = 0;
    EXPECT_THROW(law->beta(s), Error);
    s = state(0.5, 0.1);
    s.gasViscosity = -1e-5;
    EXPECT_THROW(law->beta(s), Error);
    s = state(0.5, 0.1);
    s.gasDensity = 0;
    EXPECT_THROW(law->beta(s), Error);
}

// ---------------------------------------------------------------- shared pieces

// Eq. 2.37 by hand: Re = 10: Cd = 2.4 (1 + 0.15*10^0.687) = 2.4*1.7296108 = 4.151066
// Re = 2000: 0.44. Cd Re -> 24 at Re = 0 (Stokes).
TEST(DragCommon, SchillerNaumannAndReynolds)
{
    EXPECT_NEAR(schillerNaumannCd(10.0), 2.4*(1.0 + 0.15*std::pow(10.0, 0.687)), 1e-15);
    EXPECT_NEAR(schillerNaumannCd(10.0), 4.151066, 1e-6);
    EXPECT_EQ(schillerNaumannCd(2000.0), 0.44);
    EXPECT_EQ(schillerNaumannCdRe(0.0), 24.0);
    // The thesis's 0.4 % jump at Re = 1000: 24/1000 (1 + 0.15*1000^0.687) = 0.438288
    EXPECT_NEAR(schillerNaumannCd(std::nextafter(1000.0, 0.0)), 0.438288, 1e-6);
    EXPECT_EQ(schillerNaumannCd(1000.0), 0.44);
    // Eq. 2.38: Re_p = eps rho |u-v| d/mu = 0.65*1.18226503919127*0.5*0.949e-3/1.8e-5 = 20.2577830...
    EXPECT_NEAR(particleReynolds(state(0.65, 0.5)), 20.257783039587, 1e-11);
    // Isolated Stokes sphere: F/v = 3 pi mu d.
    EXPECT_NEAR(isolatedSphereForceCoefficient(0.0, dp, rho1, muG), 3*M_PI*muG*dp, 1e-20);
}

// ---------------------------------------------------------------- invariants of every law

class DragInvariants : public ::testing::TestWithParam<std::string>
{
protected:
    void SetUp() override
    {
        law = makeDragLaw(GetParam());
        ASSERT_EQ(expectations().count(GetParam()), 1u) << GetParam() << " has no expectations";
        expected = expectations().at(GetParam());
    }
    std::unique_ptr<DragLaw> law;
    Expected expected;
};

// beta >= 0 and finite over dense to dilute, zero to fast slip, 1 to 50 bar.
TEST_P(DragInvariants, NonNegativeAndFinite)
{
    for (double rho : {rho1, 50*rho1})
        for (double slip : {0.0, 1e-6, 1e-3, 0.1, 0.5, 1.0, 3.0, 10.0, 30.0, 100.0})
            for (double eps = 0.3; eps <= 1.0 + 1e-12; eps += 0.005)
            {
                const double e = std::min(eps, 1.0);
                const double b = law->beta(state(e, slip, rho));
                ASSERT_TRUE(std::isfinite(b) && b >= 0.0) << "eps " << e << " slip " << slip << " beta " << b;
                ASSERT_TRUE(std::isfinite(law->forceCoefficient(state(e, slip, rho))));
            }
    // No particles, no momentum exchange; a single particle still has a drag coefficient.
    EXPECT_EQ(law->beta(state(1.0, 0.7)), 0.0);
    EXPECT_GT(law->forceCoefficient(state(1.0, 0.7)), 0.0);
}

// Zero slip is the Re -> 0 limit (no 0/0 in Cd = 24/Re).
TEST_P(DragInvariants, ZeroSlipIsTheCreepingFlowLimit)
{
    for (double eps : {0.4, 0.7, 0.85, 0.99})
    {
        const double b0 = law->beta(state(eps, 0.0));
        const double b1 = law->beta(state(eps, 1e-12));
        EXPECT_GT(b0, 0.0);
        EXPECT_NEAR(b1/b0, 1.0, 1e-6) << "eps " << eps;
    }
}

// Continuous in eps except at the jumps the law is known to have (e.g. the Ergun/Wen-Yu
// switch at 0.8); each known jump is really there.
TEST_P(DragInvariants, ContinuousInVoidFractionExceptKnownJumps)
{
    std::vector<double> grid;
    for (int k = 0; k < 6400; ++k) grid.push_back(0.36 + 1e-4*k);   // 0.36 ... 0.9999
    // (Not up to 1: Happel's phi^(1/3) and the sqrt(phi) of Koch-Hill and Beetstra are
    // continuous but not Lipschitz at eps = 1; SingleParticleLimit covers that end.)
    for (double rho : {rho1, 50*rho1})
        for (double slip : {0.0, 0.1, 1.0, 10.0})
        {
            auto lnq = [&](double eps) { return std::log(law->forceCoefficient(state(eps, slip, rho))); };
            const auto jumps = discontinuities(lnq, grid, 0.0);
            for (double x : jumps)
                EXPECT_TRUE(near(x, expected.voidageJumps, 1e-12))
                    << GetParam() << " jumps at eps = " << x << " (slip " << slip << ", rho " << rho << ")";
            for (double x : expected.voidageJumps)
                EXPECT_TRUE(near(x, jumps, 1e-12)) << GetParam() << ": no jump at eps = " << x;
        }
}

// Continuous in the slip velocity except Schiller-Naumann's jump at Re_p = 1000.
TEST_P(DragInvariants, ContinuousInSlipExceptSchillerNaumannJump)
{
    std::vector<double> grid;
    for (int k = 0; k <= 14000; ++k) grid.push_back(1e-4*std::exp(1e-3*k));   // 1e-4 ... 120 m/s
    for (double eps : {0.5, 0.9})
    {
        auto lnq = [&](double slip) { return std::log(law->forceCoefficient(state(eps, slip))); };
        const auto jumps = discontinuities(lnq, grid, 0.0);
        std::vector<double> known;
        const bool usesSN = expected.schillerNaumannCd && !(GetParam() == "ErgunWenYu" && eps < 0.8);
        if (usesSN) known.push_back(1000.0*muG/(eps*rho1*dp));   // slip at Re_p = 1000
        for (double x : jumps)
            EXPECT_TRUE(near(x, known, 1e-9)) << GetParam() << " jumps at slip " << x << " (eps " << eps << ")";
        for (double x : known)
            EXPECT_TRUE(near(x, jumps, 1e-9)) << GetParam() << ": no jump at Re_p = 1000 (eps " << eps << ")";
    }
}

// eps -> 1: Vp beta/(1-eps) -> the isolated-sphere drag coefficient 3 pi mu d (Cd Re/24),
// Re = rho |u-v| d/mu: exactly at eps = 1 for the Schiller-Naumann laws, and at Re -> 0
// (Stokes, 3 pi mu d) for all. Koch-Hill and Beetstra carry their own isolated-sphere
// fits: at finite Re they are compared only loosely (within 25 %, Re <= 100).
TEST_P(DragInvariants, SingleParticleLimit)
{
    EXPECT_NEAR(law->forceCoefficient(state(1.0, 0.0))/(3*M_PI*muG*dp), 1.0, 1e-14);
    for (double slip : {0.01, 0.1, 0.5, 1.0, 1.6})   // Re = 0.62 ... 100 at 1 bar
    {
        const double sn = isolatedSphereForceCoefficient(slip, dp, rho1, muG);
        const double at1 = law->forceCoefficient(state(1.0, slip));
        if (expected.schillerNaumannLimit) { EXPECT_NEAR(at1/sn, 1.0, 1e-14) << "slip " << slip; }
        else { EXPECT_NEAR(at1/sn, 1.0, 0.25) << "slip " << slip; }
        // The approach to eps = 1 is continuous (Happel's f = 1 + 1.5 phi^(1/3) + ... is the
        // slowest: bound the deviation by 2 phi^(1/3)).
        for (double phi : {1e-3, 1e-6, 1e-9, 1e-12})
            EXPECT_LT(std::fabs(law->forceCoefficient(state(1.0 - phi, slip))/at1 - 1.0), 2.0*std::cbrt(phi))
                << "phi " << phi << " slip " << slip;
    }
}

// Denser is draggier at fixed slip: the drag per particle grows toward packing. Not so for
// eq. 4.7 as printed: its f(eps) is so flat that eps^2 f(eps), and with it the drag per
// particle, rises from eps = 0.36 to about 0.55 (4.31 -> 4.5) before falling; the test
// pins that instead.
TEST_P(DragInvariants, MoreDragWhenDenser)
{
    if (!expected.denserIsDraggier)
    {
        auto e2f = [](double eps) { return eps*eps*ModifiedHappelDrag::voidageFunction(eps); };
        EXPECT_LT(e2f(0.36), e2f(0.5));
        EXPECT_GT(e2f(0.5), e2f(0.7));
        return;
    }
    for (double slip : {0.0, 0.3, 3.0})
    {
        double last = INFINITY;
        for (double eps = 0.36; eps < 0.79; eps += 0.01)   // within one Ergun/Wen-Yu branch
        {
            const double q = law->forceCoefficient(state(eps, slip));
            EXPECT_LT(q, last) << "eps " << eps << " slip " << slip;
            last = q;
        }
    }
}

INSTANTIATE_TEST_SUITE_P(AllLaws, DragInvariants, ::testing::ValuesIn(dragLawNames()),
                         [](const ::testing::TestParamInfo<std::string>& info) { return info.param; });

// ---------------------------------------------------------------- the thesis's switch at 0.8

// Eq. 2.35 for eps < 0.8, eq. 2.36 for eps >= 0.8 (the thesis: "eps >= 0.80").
TEST(ErgunWenYu, SwitchesAtPointEight)
{
    auto law = makeDragLaw("ErgunWenYu");
    const double below = std::nextafter(0.8, 0.0);
    for (double slip : {0.0, 0.2, 1.0})
    {
        DragState lo = state(below, slip), at = state(0.8, slip);
        EXPECT_DOUBLE_EQ(law->beta(lo), (1 - below)*ergunBetaOverSolidsFraction(lo));
        EXPECT_DOUBLE_EQ(law->beta(at), 0.2*voidageFunctionBetaOverSolidsFraction(at, std::pow(0.8, -2.65)));
    }
    // The jump is real: 1 m/s slip, 1 bar: Ergun 585.93, Wen-Yu 415.95 kg/(m^3 s) (hand
    // values: 150*0.04/0.8*mu/d^2 + 1.75*0.2*rho/d; 0.75 Cd(49.865) 0.8*0.2/d rho 0.8^-2.65).
    EXPECT_NEAR(law->beta(state(below, 1.0)), 585.930, 1e-3);
    EXPECT_NEAR(law->beta(state(0.8, 1.0)), 415.952, 1e-3);
    // Its dilute branch is wenYu with n = 2.65.
    auto wy = makeDragLaw("WenYu", {{"n", 2.65}});
    for (double eps : {0.8, 0.9, 0.999})
        EXPECT_DOUBLE_EQ(law->beta(state(eps, 0.7)), wy->beta(state(eps, 0.7)));
}

