// Each drag law by hand against its formula (Table 4.1, eqs. 2.35-2.38, 4.2, 4.7), and the Wen-Yu exponent.
#include "dragStates.hpp"

using namespace dpm;
using namespace dpmTest;

// ---------------------------------------------------------------- each law by hand

// Point A: eps 0.65, slip 0.5 m/s, 1 bar: Re_p = 20.2577830396, Cd = 2.58863971971.
// Point B: eps 0.9, slip 1.2 m/s, 1 bar: Re_p = 67.3181713316, Cd = 1.32056043753.
// Point C: eps 0.45, slip 0.3 m/s, 21 bar: Re_p = 176.710199745, Cd = 0.848520275997.
// All for d = 0.949 mm, mu = 1.8e-5 Pa s. The expected betas were evaluated from the
// formulas written out below (independently of the library, in double precision).

TEST(DragValues, ErgunWenYu)
{
    auto law = makeDragLaw("ErgunWenYu");
    // A (Ergun): 150*0.35^2/0.65*mu/d^2 + 1.75*0.35*rho/d*0.5 = 946.533836868502
    EXPECT_NEAR(law->beta(state(0.65, 0.5)), 946.533836868502, 1e-12*946.5);
    // B (Wen-Yu): 0.75*1.32056043753*0.9*0.1/d*rho*1.2*0.9^-2.65 = 176.177030601791
    EXPECT_NEAR(law->beta(state(0.9, 1.2)), 176.177030601791, 1e-12*176.2);
}

TEST(DragValues, WenYu)
{
    auto law = makeDragLaw("WenYu");   // n = 2.7
    // A: 0.75*2.58863971971*0.65*0.35/d*rho*0.5*0.65^-2.7 = 880.37327659249
    EXPECT_NEAR(law->beta(state(0.65, 0.5)), 880.37327659249, 1e-12*880.4);
    // B: 0.75*1.32056043753*0.9*0.1/d*rho*1.2*0.9^-2.7 = 177.107584680727
    EXPECT_NEAR(law->beta(state(0.9, 1.2)), 177.107584680727, 1e-12*177.1);
    // C (21 bar): 0.75*0.848520275997*0.45*0.55/d*rho21*0.3*0.45^-2.7 = 10676.1357735739
    EXPECT_NEAR(law->beta(state(0.45, 0.3, rho21)), 10676.1357735739, 1e-12*10676.1);
}

TEST(DragValues, DiFelice)
{
    auto law = makeDragLaw("DiFelice");
    // A: alpha = 4.7 - 0.65 exp(-(1.5 - log10 20.2578)^2/2) = 4.06204418891616,
    //    beta = 0.75 Cd 0.65*0.35/d rho 0.5 * 0.65^(2 - alpha) = 668.827066263637
    EXPECT_NEAR(dynamic_cast<const DiFeliceDrag&>(*law).alpha(20.257783039587), 4.06204418891616, 1e-13);
    EXPECT_NEAR(law->beta(state(0.65, 0.5)), 668.827066263637, 1e-12*668.8);
    // B: alpha = 4.08406776064144, beta = 165.979192253618
    EXPECT_NEAR(law->beta(state(0.9, 1.2)), 165.979192253618, 1e-12*166.0);
    // At Re = 10^1.5 the dip is full: alpha = 4.05.
    EXPECT_NEAR(dynamic_cast<const DiFeliceDrag&>(*law).alpha(std::pow(10.0, 1.5)), 4.05, 1e-14);
}

TEST(DragValues, Happel)
{
    auto law = makeDragLaw("Happel");
    // A: gamma = 0.35^(1/3); f = (3 + 2 g^5)/(3 - 4.5 g + 4.5 g^5 - 3*0.35^2) = 13.7519965074673,
    //    beta = 0.75 Cd 0.65*0.35/d rho 0.5 * 0.65^2 f = 1598.54689342203
    EXPECT_NEAR(HappelDrag::voidageFunction(0.65), 13.7519965074673, 1e-12*13.75);
    EXPECT_NEAR(law->beta(state(0.65, 0.5)), 1598.54689342203, 1e-12*1598.5);
    // C (21 bar): f = 55.8052010430261, beta = 13969.7160949561
    EXPECT_NEAR(law->beta(state(0.45, 0.3, rho21)), 13969.7160949561, 1e-12*13969.7);
    EXPECT_EQ(HappelDrag::voidageFunction(1.0), 1.0);
}

TEST(DragValues, ModifiedHappel)
{
    auto law = makeDragLaw("ModifiedHappel");
    // A: f = (3 + 25*0.35^1.5)/(3 - 4.5*0.35^0.5 + 4.5*0.35^1.5 - 3*0.35^2) = 9.0644643360244,
    //    beta = 0.75 Cd 0.65*0.35/d rho 0.5 * 0.65^2 f = 1053.66310244615
    EXPECT_NEAR(ModifiedHappelDrag::voidageFunction(0.65), 9.0644643360244, 1e-12*9.06);
    EXPECT_NEAR(law->beta(state(0.65, 0.5)), 1053.66310244615, 1e-12*1053.7);
    // C (21 bar): f = 22.3410029215169, beta = 5592.62330852543
    EXPECT_NEAR(law->beta(state(0.45, 0.3, rho21)), 5592.62330852543, 1e-12*5592.6);
    EXPECT_EQ(ModifiedHappelDrag::voidageFunction(1.0), 1.0);
    // Less sensitive to voidage than Wen-Yu (section 4.3.2): less drag when dense, more when dilute.
    auto wy = makeDragLaw("WenYu");
    EXPECT_LT(law->beta(state(0.45, 0.3)), wy->beta(state(0.45, 0.3)));
    EXPECT_GT(law->beta(state(0.9, 0.3)), wy->beta(state(0.9, 0.3)));
}

TEST(DragValues, KochHill)
{
    auto law = makeDragLaw("KochHill");
    // A: phi = 0.35, Re = Re_p/2 = 10.1288915198;
    //    F0 = (1 + 3 sqrt(0.175) + 135/64*0.35 ln 0.35 + 16.14*0.35)/(1 + 0.681*0.35 - 8.48*0.35^2
    //         + 8.16*0.35^3) = 12.9756030094985, F1 = 0.110 + 5.1e-4 e^(4.06) = 0.139566898650269,
    //    F3 = 0.0673 + 0.212*0.35 + 0.0232/0.65^5 = 0.341449904792172; Re > F3/F1 = 2.4465:
    //    F = F0 + F3 Re = 16.4341120545822, beta = 18 mu 0.65^2 0.35 F/d^2 = 874.28612637907
    EXPECT_NEAR(dynamic_cast<const KochHillDrag&>(*law).normalisedForce(0.35, 10.1288915197935),
                16.4341120545822, 1e-12*16.4);
    EXPECT_NEAR(law->beta(state(0.65, 0.5)), 874.28612637907, 1e-12*874.3);
    // C (21 bar): phi = 0.55 (dense branch F0 = 10*0.55/0.45^3 = 60.3566529492456),
    //    Re = 88.3550998726602, F = F0 + F3 Re = 187.690569871041, beta = 7520.43142199649
    EXPECT_NEAR(law->beta(state(0.45, 0.3, rho21)), 7520.43142199649, 1e-12*7520.4);
    // Below the crossover the quadratic branch: phi = 0.35, Re = 1: F = F0 + F1.
    EXPECT_NEAR(dynamic_cast<const KochHillDrag&>(*law).normalisedForce(0.35, 1.0),
                12.9756030094985 + 0.139566898650269, 1e-12*13.1);
}

// Table 4.1's literal switch at Re = 20 (switchReynolds 20) makes F jump tenfold; the
// default switches where the branches meet and is continuous there.
TEST(DragValues, KochHillSwitchAtTwenty)
{
    KochHillDrag table41(KochHillSettings{20.0}), crossover;
    const double phi = 0.1, below = std::nextafter(20.0, 0.0);
    // phi = 0.1: F0 = 2.82322922780193, F1 = 0.111626865970819, F3 = 0.127789403715558
    //   Re just below 20: F0 + 400 F1 = 47.4740; just above: F0 + 20 F3 = 5.3790.
    EXPECT_NEAR(table41.normalisedForce(phi, below), 47.47397, 1e-4);
    EXPECT_NEAR(table41.normalisedForce(phi, 20.000001), 5.37902, 1e-4);
    // Crossover at Re* = F3/F1 = 1.14479075090189: both branches give F0 + F3 Re*.
    const double reStar = 0.127789403715558/0.111626865970819;
    EXPECT_NEAR(crossover.normalisedForce(phi, reStar*(1 - 1e-12)),
                crossover.normalisedForce(phi, reStar*(1 + 1e-12)), 1e-10);
    EXPECT_EQ(crossover.normalisedForce(phi, 20.000001), table41.normalisedForce(phi, 20.000001));
}

TEST(DragValues, Beetstra)
{
    auto law = makeDragLaw("Beetstra");
    // A: phi = 0.35, Re = 20.2577830396:
    //    F = 10*0.35/0.65^2 + 0.65^2 (1 + 1.5 sqrt 0.35)
    //      + 0.413 Re/(24*0.65^2) (1/0.65 + 3*0.35*0.65 + 8.4 Re^-0.343)/(1 + 10^1.05 Re^-1.2)
    //      = 12.3819837368264,  beta = 18 mu 0.65*0.35 F/d^2 = 1013.40773687957
    EXPECT_NEAR(BeetstraDrag::normalisedForce(0.35, 20.257783039587), 12.3819837368264, 1e-12*12.4);
    EXPECT_NEAR(law->beta(state(0.65, 0.5)), 1013.40773687957, 1e-12*1013.4);
    // B: F = 6.78313302930285, beta = 219.626848220767
    EXPECT_NEAR(law->beta(state(0.9, 1.2)), 219.626848220767, 1e-12*219.6);
    // Stokes limit of the array: F(phi, 0) = 10 phi/(1-phi)^2 + (1-phi)^2 (1 + 1.5 sqrt phi).
    EXPECT_NEAR(BeetstraDrag::normalisedForce(0.35, 0.0), 3.5/0.4225 + 0.4225*(1 + 1.5*std::sqrt(0.35)), 1e-13);
}

// ---------------------------------------------------------------- Wen-Yu exponent

// n = 0 (section 6.3: "no effect of neighbour particles on the drag"): the total gas force
// on a particle of a uniform suspension, drag/eps (the rest of it being the mean pressure
// gradient), equals the isolated Schiller-Naumann sphere at the same slip:
//     Vp beta/(1-eps) |u-v| / eps = Cd(Re_p) pi/8 d^2 rho |u-v|^2.
TEST(WenYu, ZeroExponentIsNoGroupEffect)
{
    auto law = makeDragLaw("WenYu", {{"n", 0.0}});
    for (double eps : {0.4, 0.6, 0.8, 0.95, 1.0})
        for (double slip : {0.05, 0.5, 2.0})
        {
            const DragState s = state(eps, slip);
            const double dragOverEps = law->forceCoefficient(s)*slip/eps;
            const double isolated = schillerNaumannCd(particleReynolds(s))*M_PI/8*dp*dp*rho1*slip*slip;
            EXPECT_NEAR(dragOverEps/isolated, 1.0, 1e-13) << "eps " << eps << " slip " << slip;
        }
}

// Other exponents scale the n = 0 drag by eps^-n; alpha of eq. 4.2 is n + 2.
TEST(WenYu, ExponentScalesByVoidagePower)
{
    auto n0 = makeDragLaw("WenYu", {{"n", 0.0}});
    for (double n : {-2.0, 2.7, 6.0})
    {
        auto law = makeDragLaw("WenYu", {{"n", n}});
        auto viaAlpha = makeDragLaw("WenYu", {{"alpha", n + 2.0}});
        for (double eps : {0.4, 0.7, 0.95})
        {
            const DragState s = state(eps, 0.4);
            EXPECT_NEAR(law->beta(s)/n0->beta(s), std::pow(eps, -n), 1e-13*std::pow(eps, -n));
            EXPECT_DOUBLE_EQ(viaAlpha->beta(s), law->beta(s));
        }
    }
}
