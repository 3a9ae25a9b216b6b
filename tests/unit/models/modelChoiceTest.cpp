// particleModel auto: the table's parsing, the nearest scene, the cheapest choice within the accuracy, and a Simulation that chooses.
#include "../testSystems.hpp"
#include "dpm/core/error.hpp"
#include "dpm/models/modelChoice.hpp"

#include <gtest/gtest.h>

#include <limits>
#include <set>

using namespace dpm;
using namespace dpmTest;

namespace {

// A hand-made table: the exact model, a relaxed hard-sphere choice that is 5% cheaper (timing
// noise, never worth a switch), a soft choice 5 times cheaper with a 1% error, a stiffer soft
// choice 2 times cheaper within the noise (0), and a second scene.
const char* table =
    "# comment\n"
    "scene,choice,cost,requiredAccuracy,entries\n"
    "settlingBed,hardSphere,10,0,particleModel=hardSphere\n"
    "settlingBed,hardSphere minco 1e-3,9.5,0,particleModel=hardSphere;collision.minco=1e-3\n"
    "settlingBed,softSphere 4%,2,0.01,particleModel=softSphere;softSphereCoeffs.maxOverlap=0.04;"
    "softSphereCoeffs.impactVelocity=0.6\n"
    "settlingBed,softSphere 1%,5,0,particleModel=softSphere;softSphereCoeffs.maxOverlap=0.01\n"
    "enskogGas,hardSphere,1,0,particleModel=hardSphere\n"
    "enskogGas,softSphere 1%,7,0.04,particleModel=softSphere;softSphereCoeffs.maxOverlap=0.01\n";

SceneIndicators resting()
{
    SceneIndicators in;
    in.agitation = 0.01;
    return in;
}

} // namespace

TEST(ModelChoice, ParsesRowsAndRefusesMalformedOnes)
{
    const auto rows = parseModelChoices(table);
    ASSERT_EQ(rows.size(), 6u);
    EXPECT_EQ(rows[2].choice, "softSphere 4%");
    EXPECT_EQ(rows[2].cost, 2);
    EXPECT_EQ(rows[2].requiredAccuracy, 0.01);
    ASSERT_EQ(rows[2].entries.size(), 3u);
    EXPECT_EQ(rows[2].entries[1].first, "softSphereCoeffs.maxOverlap");
    EXPECT_EQ(rows[2].entries[1].second, "0.04");
    EXPECT_THROW(parseModelChoices("h\nsettlingBed,hardSphere,10\n"), Error);                 // 3 fields
    EXPECT_THROW(parseModelChoices("h\nsettlingBed,hardSphere,ten,0,particleModel=hardSphere\n"), Error);
    EXPECT_THROW(parseModelChoices("h\nsettlingBed,hardSphere,10,0,particleModel\n"), Error);   // no '='
}

// The indicators' thresholds: u = u_mf parts a resting bed from a fluidized one, T = g h a
// granular gas from particles that settle (agitation is T/(g h), h the fall height).
TEST(ModelChoice, NearestScene)
{
    SceneIndicators in;
    in.gas = true;
    in.uOverUmf = 3;
    EXPECT_EQ(nearestScene(in).first, "bubblingBed");
    in.uOverUmf = 0.5;
    EXPECT_EQ(nearestScene(in).first, "settlingBed");
    in.uOverUmf = -1;                                   // unknown inflow: fluidized is assumed
    EXPECT_EQ(nearestScene(in).first, "bubblingBed");
    in = SceneIndicators{};
    in.agitation = std::numeric_limits<double>::infinity();
    EXPECT_EQ(nearestScene(in).first, "enskogGas");
    in.restitution = 0.9;
    EXPECT_EQ(nearestScene(in).first, "haffCooling");
    EXPECT_EQ(nearestScene(resting()).first, "settlingBed");
    EXPECT_NE(nearestScene(resting()).second.find("T/(g h) = 0.01"), std::string::npos);
}

TEST(ModelChoice, CheapestWithinTheAccuracy)
{
    const auto rows = parseModelChoices(table);
    EXPECT_EQ(chooseModel(rows, resting(), 0.02).row.choice, "softSphere 4%");     // 1% error allowed
    EXPECT_EQ(chooseModel(rows, resting(), 0.005).row.choice, "softSphere 1%");    // it is not
    SceneIndicators fed = resting();
    fed.particleFlux = true;                            // soft spheres cannot feed or drain
    // minco 1e-3 is 5% cheaper than the exact model: within the timing noise, the exact model stays
    EXPECT_EQ(chooseModel(rows, fed, 0.02).row.choice, "hardSphere");
    SceneIndicators gas;
    gas.agitation = std::numeric_limits<double>::infinity();
    EXPECT_EQ(chooseModel(rows, gas, 0.05).row.choice, "hardSphere");              // cheapest anyway
    SceneIndicators bed;
    bed.gas = true;
    const ModelChoice none = chooseModel(rows, bed, 0.02);                         // no bubblingBed rows
    EXPECT_FALSE(none.measured);
    EXPECT_EQ(none.row.choice, "hardSphere");
    EXPECT_TRUE(none.row.entries.empty());
}

TEST(ModelChoice, ApplySetsTheEntriesAndRefusesOthers)
{
    Settings s;
    s.species[0].radius = 0.5e-3;
    s.softSphere.kn = 1e4;
    const auto rows = parseModelChoices(table);
    applyChoice(s, rows[2]);
    EXPECT_EQ(s.particleModel, "softSphere");
    EXPECT_EQ(s.softSphere.maxOverlap, 0.04);
    EXPECT_EQ(s.softSphere.impactVelocity, 0.6);
    EXPECT_EQ(s.softSphere.kn, 0);                      // the stiffness comes from the overlap
    ModelChoiceRow r{"x", "skin", 1, 0, {{"neighbourList.skin", "1"}, {"collision.minco", "1e-3"}}};
    applyChoice(s, r);
    EXPECT_EQ(s.particleModel, "hardSphere");
    EXPECT_DOUBLE_EQ(s.neighbourList.skin, 1e-3);       // in diameters of the largest species
    EXPECT_EQ(s.minco, 1e-3);
    r.entries = {{"collision.particleParticle.mu", "0"}};   // the material is the user's
    EXPECT_THROW(applyChoice(s, r), Error);
}

// The study's measured table (studies/speedAccuracy/modelChoices.csv, compiled in): its three kinds
// of scene each have rows, and a granular gas, a resting bed and a bubbling bed are given
// different choices at the default accuracy (issue 13's claim; this fails if a new study run
// finds otherwise, and the claim must then be restated).
TEST(ModelChoice, BuiltInTableChoosesDifferentlyPerScene)
{
    const auto rows = parseModelChoices(builtInModelChoices());
    std::set<std::string> scenes;
    for (const auto& r : rows) scenes.insert(r.scene);
    for (const char* s : {"enskogGas", "settlingBed", "bubblingBed"}) EXPECT_EQ(scenes.count(s), 1u) << s;
    SceneIndicators gas, bed;
    gas.agitation = std::numeric_limits<double>::infinity();
    bed.gas = true;
    bed.uOverUmf = 3;
    const double accuracy = AutoModelSettings{}.accuracy;
    const std::set<std::string> chosen{chooseModel(rows, gas, accuracy).row.choice,
                                       chooseModel(rows, resting(), accuracy).row.choice,
                                       chooseModel(rows, bed, accuracy).row.choice};
    EXPECT_EQ(chosen.size(), 3u);
    EXPECT_EQ(chooseModel(rows, gas, accuracy).row.choice, "hardSphere");   // exact, and cheapest
}

// A Simulation with particleModel auto: an elastic gas without gravity runs the exact model, a
// settling box of the same particles with gravity at rest runs the soft one the table gives.
TEST(ModelChoice, SimulationChoosesAtTheStart)
{
    InitialFill fill;
    Settings gas = periodicGas(2, 200, 0.3, 1e-3, 1.0, 0.0, fill, 0.01);
    gas.particleModel = "auto";
    Simulation<2> a = makeSimulation<2>(gas, fill);
    ASSERT_NE(a.modelChoice(), nullptr);
    EXPECT_EQ(a.modelChoice()->scene, "enskogGas");
    EXPECT_EQ(a.model().type(), "hardSphere");
    a.step();

    Settings box = settlingBox2D(0.9, 0.0, 0.0);
    box.particleModel = "auto";
    InitialFill still;
    still.nParticles = 50;
    Simulation<2> b = makeSimulation<2>(box, still);
    ASSERT_NE(b.modelChoice(), nullptr);
    EXPECT_EQ(b.modelChoice()->scene, "settlingBed");
    const auto rows = parseModelChoices(builtInModelChoices());
    EXPECT_EQ(b.model().type(), chooseModel(rows, resting(), box.autoModel.accuracy).row.choice.substr(0, 10));
    for (int k = 0; k < 20; ++k) b.step();

    Settings named = settlingBox2D(0.9, 0.0, 0.0);
    EXPECT_EQ(makeSimulation<2>(named, still).modelChoice(), nullptr);     // a model by name: no choice
}
