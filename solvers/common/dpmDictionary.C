// Reading constant/dpmProperties into dpm::Settings and dpm::InitialFill.
#include "dpmDictionary.H"
#include "dpm/core/threads.hpp"
#include "Enum.H"
#include "Switch.H"
#include "vectorList.H"

#include "dpm/engine/collision.hpp"
#include "dpm/core/error.hpp"
#include "dpm/models/particleModel.hpp"

#include <algorithm>

namespace
{

using namespace Foam;

const Enum<dpm::InitialFill::Type> fillTypeNames
({
    {dpm::InitialFill::Type::randomFill, "randomFill"},
    {dpm::InitialFill::Type::packedBed, "packedBed"},
    {dpm::InitialFill::Type::list, "list"},
});

std::array<double, 3> toArray(const vector& v) { return {v.x(), v.y(), v.z()}; }

//- A scalar that must lie in [lo, hi].
scalar readInRange(const dictionary& dict, const word& key, scalar lo, scalar hi, scalar deflt, bool required)
{
    const scalar value = required ? dict.get<scalar>(key) : dict.getOrDefault<scalar>(key, deflt);
    if (!(value >= lo && value <= hi))
    {
        FatalIOErrorInFunction(dict)
            << "Keyword " << key << " = " << value << " in " << dict.name()
            << " is outside its range [" << lo << ", " << hi << "]"
            << exit(FatalIOError);
    }
    return value;
}

//- softSphereCoeffs (defaults in dpm::SoftSphereSettings; read whatever the model).
void readSoftSphere(const dictionary& dict, dpm::SoftSphereSettings& s)
{
    dpmDictionary::checkKeywords
    (
        dict,
        {
            "kn", "maxOverlap", "impactVelocity", "stepsPerContact", "tangentialStiffnessRatio", "overlapLimit",
            "normalLaw", "youngsModulus", "poissonRatio"
        }
    );
    s.normalLaw = dict.getOrDefault<word>("normalLaw", word(s.normalLaw));
    if (s.normalLaw != "linear" && s.normalLaw != "hertz")
    {
        FatalIOErrorInFunction(dict)
            << "Unknown normalLaw " << s.normalLaw << " in " << dict.name() << "; valid: linear, hertz"
            << exit(FatalIOError);
    }
    const bool hertz = s.normalLaw == "hertz";
    for (const word& k : hertz ? wordList{"kn", "maxOverlap"} : wordList{"youngsModulus", "poissonRatio"})
    {
        if (dict.found(k))
        {
            FatalIOErrorInFunction(dict)
                << k << " in " << dict.name() << " does not apply to normalLaw " << s.normalLaw
                << (hertz ? ": the Hertz law's stiffness comes from youngsModulus and poissonRatio"
                          : ": set normalLaw hertz for them")
                << exit(FatalIOError);
        }
    }
    if (hertz)
    {
        s.youngsModulus = readInRange(dict, "youngsModulus", SMALL, 1e15, s.youngsModulus, true);
        s.poissonRatio = readInRange(dict, "poissonRatio", 0, 0.4999, s.poissonRatio, false);
    }
    s.kn = readInRange(dict, "kn", 0, GREAT, s.kn, false);
    s.maxOverlap = readInRange(dict, "maxOverlap", SMALL, 0.5, s.maxOverlap, false);
    s.impactVelocity = readInRange(dict, "impactVelocity", SMALL, GREAT, s.impactVelocity, false);
    s.stepsPerContact = static_cast<int>(readInRange(dict, "stepsPerContact", 1, 1e6, s.stepsPerContact, false));
    s.tangentialStiffnessRatio = readInRange(dict, "tangentialStiffnessRatio", 0, 10, s.tangentialStiffnessRatio, false);
    s.overlapLimit = readInRange(dict, "overlapLimit", SMALL, 1, s.overlapLimit, false);
}

dpm::CollisionCoefficients readCollisionCoefficients(const dictionary& dict)
{
    dpmDictionary::checkKeywords(dict, {"e", "mu", "beta0"});
    dpm::CollisionCoefficients c;
    c.e = readInRange(dict, "e", 0, 1, 1, true);                  // eq. 2.17
    c.mu = readInRange(dict, "mu", 0, GREAT, 0, false);           // eq. 2.18
    c.beta0 = readInRange(dict, "beta0", 0, 1, 0, false);         // eq. 2.19
    return c;
}

void readDomain(const dictionary& dict, dpm::Settings& s)
{
    dpmDictionary::checkKeywords(dict, {"min", "max", "periodic"});
    s.domain.lo = toArray(dict.get<vector>("min"));
    s.domain.hi = toArray(dict.get<vector>("max"));
    const wordList periodic(dict.getOrDefault<wordList>("periodic", wordList()));
    const wordList axes({"x", "y", "z"});
    for (const word& axis : periodic)
    {
        const label d = axes.find(axis);
        if (d < 0 || d >= s.domain.dimension)
        {
            FatalIOErrorInFunction(dict)
                << "periodic direction " << axis << " in " << dict.name() << " is not one of "
                << SubList<word>(axes, s.domain.dimension) << exit(FatalIOError);
        }
        s.domain.periodic[d] = true;
    }
    for (label d = 0; d < s.domain.dimension; ++d)
    {
        if (!(s.domain.hi[d] > s.domain.lo[d]))
        {
            FatalIOErrorInFunction(dict)
                << "max must exceed min in every direction in " << dict.name() << exit(FatalIOError);
        }
    }
}

void readSpecies(const dictionary& dict, dpm::Settings& s)
{
    s.species.clear();
    for (const entry& e : dict)
    {
        if (!e.isDict())
        {
            FatalIOErrorInFunction(dict)
                << "species entry " << e.keyword() << " in " << dict.name()
                << " must be a dictionary { diameter ...; density ...; }" << exit(FatalIOError);
        }
        const dictionary& sd = e.dict();
        dpmDictionary::checkKeywords(sd, {"diameter", "density"});
        dpm::Species sp;
        sp.name = e.keyword();
        sp.radius = 0.5*readInRange(sd, "diameter", SMALL, GREAT, 0, true);
        sp.density = readInRange(sd, "density", SMALL, GREAT, 0, true);
        s.species.push_back(sp);
    }
    if (s.species.empty())
    {
        FatalIOErrorInFunction(dict) << "no species in " << dict.name() << exit(FatalIOError);
    }
}

void readNeighbourList(const dictionary& dict, dpm::Settings& s)
{
    dpmDictionary::checkKeywords(dict, {"skin", "updateInterval", "rebuildOnSkinExit", "size", "sortInterval"});
    double dMax = 0;
    for (const auto& sp : s.species) dMax = std::max(dMax, 2.0*sp.radius);
    const scalar skin = dict.getOrDefault<scalar>("skin", 0.5);
    if (!(skin > 0))
    {
        FatalIOErrorInFunction(dict)
            << "neighbour list too small: skin = " << skin << " (in particle diameters) in "
            << dict.name() << " must be > 0 (typical 0.2 to 1)" << exit(FatalIOError);
    }
    if (!(skin <= 10))
    {
        FatalIOErrorInFunction(dict)
            << "skin = " << skin << " (in particle diameters) in " << dict.name()
            << " is outside its range (0, 10]: each particle's list would hold of the order of skin^dimension"
            << " neighbours (typical 0.2 to 1)" << exit(FatalIOError);
    }
    s.neighbourList.skin = skin*dMax;
    s.neighbourList.updateInterval =
        readInRange(dict, "updateInterval", VSMALL, GREAT, GREAT, false);
    s.neighbourList.rebuildOnSkinExit = dict.getOrDefault<Switch>("rebuildOnSkinExit", true);
    s.neighbourList.capacity = dict.getOrDefault<label>("size", 0);     // 0: estimate
    // steps between Morton re-orderings of the engine's storage (speed only); 0: never
    s.neighbourList.sortInterval = dict.getOrDefault<label>("sortInterval", s.neighbourList.sortInterval);
    if (s.neighbourList.sortInterval < 0)
    {
        FatalIOErrorInFunction(dict)
            << "sortInterval " << s.neighbourList.sortInterval << " in " << dict.name()
            << " must be >= 0 (steps between re-orderings of the particle storage; 0: never)"
            << exit(FatalIOError);
    }
    if (s.neighbourList.capacity < 0)
    {
        FatalIOErrorInFunction(dict)
            << "size " << s.neighbourList.capacity << " in " << dict.name()
            << " must be >= 1 (neighbours per particle), or 0 for the estimate" << exit(FatalIOError);
    }
}

} // End anonymous namespace


void Foam::dpmDictionary::checkKeywords(const dictionary& dict, const wordList& allowed)
{
    for (const entry& e : dict)
    {
        if (!allowed.found(e.keyword()))
        {
            FatalIOErrorInFunction(dict)
                << "Unknown keyword " << e.keyword() << " in " << dict.name() << nl
                << "Valid keywords: " << allowed << exit(FatalIOError);
        }
    }
}


dpm::Settings Foam::dpmDictionary::readSettings
(
    const dictionary& dict,
    const vector& g,
    scalar deltaT,
    const wordList& extraKeywords,
    DomainFrom domainFrom,
    const polyMesh* mesh
)
{
    if (domainFrom == DomainFrom::mesh && dict.found("domain"))
    {
        FatalIOErrorInFunction(dict)
            << "domain in " << dict.name() << " is not used by hardSphereFoam: the particles' domain"
            << " is the mesh (constant/polyMesh, made by blockMesh from system/blockMeshDict; its cyclic"
            << " patches make a direction periodic). Remove the domain entry from constant/dpmProperties"
            << " and change the mesh instead" << exit(FatalIOError);
    }
    wordList allowed
    (
        {"particleModel", "softSphereCoeffs", "autoCoeffs", "dimension", "domain", "species", "collision", "neighbourList",
         "externalAcceleration", "initialParticles", "nThreads", "progressInterval", "diagnostics", "particleFlux"}
    );
    allowed.append(extraKeywords);
    checkKeywords(dict, allowed);
    dpm::Settings s;
    s.particleModel = dict.getOrDefault<word>("particleModel", word(s.particleModel));
    std::vector<std::string> models = dpm::particleModelNames();
    models.push_back("auto");               // the cheapest measured choice (dpm/models/modelChoice.hpp)
    if (std::find(models.begin(), models.end(), s.particleModel) == models.end())
    {
        FatalIOErrorInFunction(dict)
            << "Unknown particleModel " << s.particleModel << " in " << dict.name()
            << "; valid models: " << wordList(models.begin(), models.end()) << exit(FatalIOError);
    }
    const dictionary& autoDict = dict.subOrEmptyDict("autoCoeffs");
    checkKeywords(autoDict, {"accuracy"});
    s.autoModel.accuracy = readInRange(autoDict, "accuracy", 0, 1, s.autoModel.accuracy, false);
    readSoftSphere(dict.subOrEmptyDict("softSphereCoeffs"), s.softSphere);
    s.domain.dimension = dict.get<label>("dimension");
    if (s.domain.dimension != 2 && s.domain.dimension != 3)
    {
        FatalIOErrorInFunction(dict)
            << "dimension " << s.domain.dimension << " in " << dict.name()
            << " must be 2 (disks in the x-y plane) or 3" << exit(FatalIOError);
    }
    if (domainFrom == DomainFrom::dictionary)
    {
        readDomain(dict.subDict("domain"), s);
    }
    readSpecies(dict.subDict("species"), s);
    const dictionary& coll = dict.subDict("collision");
    checkKeywords(coll, {"particleParticle", "particleWall", "minco", "maxCollisionsPerParticleStep", "tcModel"});
    s.particleParticle = readCollisionCoefficients(coll.subDict("particleParticle"));
    s.particleWall = readCollisionCoefficients(coll.subDict("particleWall"));
    // minco gDT: the normal speed gravity gives in one step, |g| deltaT (set once both are known)
    const entry* mincoEntry = coll.findEntry("minco", keyType::LITERAL);
    const bool mincoGDT = mincoEntry && mincoEntry->isStream() && mincoEntry->stream().size()
        && mincoEntry->stream()[0].isWord();
    if (mincoGDT && mincoEntry->stream()[0].wordToken() != "gDT")
    {
        FatalIOErrorInFunction(coll)
            << "minco " << mincoEntry->stream()[0].wordToken() << " in " << coll.name() << ": give a normal"
            << " speed (m/s) or gDT (|g| deltaT, the speed gravity gives in one step)" << exit(FatalIOError);
    }
    if (!mincoGDT) s.minco = readInRange(coll, "minco", 0, GREAT, 1e-4, false);
    s.maxCollisionsPerParticleStep = readInRange(coll, "maxCollisionsPerParticleStep", 1, GREAT, 1e4, false);
    if (coll.found("tcModel"))
    {
        // the TC model (hardSphere only): collisions within contactDuration of a particle's
        // previous one are elastic
        const dictionary& tc = coll.subDict("tcModel");
        checkKeywords(tc, {"contactDuration"});
        s.tcContactDuration = readInRange(tc, "contactDuration", 0, GREAT, 0, true);
    }
    readNeighbourList(dict.subOrEmptyDict("neighbourList"), s);
    if (dict.found("particleFlux")) readParticleFlux(dict.subDict("particleFlux"), s, mesh);
    s.gravity = toArray(g);
    const vector aExternal = dict.getOrDefault<vector>("externalAcceleration", Zero);
    checkAcceleration(aExternal, "externalAcceleration", dict.name());
    s.externalAcceleration = toArray(aExternal);
    if (!(deltaT > 0 && deltaT < GREAT))
    {
        FatalErrorInFunction
            << "deltaT " << deltaT << " in system/controlDict must be > 0 (the time step DT, s)"
            << exit(FatalError);
    }
    s.deltaT = deltaT;
    if (mincoGDT)
    {
        s.minco = mag(g)*deltaT;
        if (!(s.minco > 0))
        {
            FatalIOErrorInFunction(coll)
                << "minco gDT in " << coll.name() << " needs gravity (|g| = " << mag(g) << "): give a speed (m/s)"
                << exit(FatalIOError);
        }
        Info<< "minco gDT: " << s.minco << " m/s (|g| " << mag(g) << " m/s2 x deltaT " << deltaT << " s)" << endl;
    }
    const bool threadsGiven = dict.found("nThreads");
    s.nThreads = dict.getOrDefault<label>("nThreads", dpm::defaultThreads());
    if (s.nThreads < 0)
    {
        FatalIOErrorInFunction(dict)
            << "nThreads " << s.nThreads << " in " << dict.name()
            << " must be >= 0 (0: OMP_NUM_THREADS or all cores)" << exit(FatalIOError);
    }
    Info<< "Threads: " << dpm::threadsOrigin(s.nThreads, threadsGiven).c_str() << endl;
    const std::string spin = dpm::idleThreadWarning(s.nThreads);
    if (!spin.empty()) WarningInFunction << spin << endl;
    checkTimeStep(s);
    return s;
}


dpm::DiagnosticsSettings Foam::dpmDictionary::readDiagnostics
(
    const dictionary& dpmProperties,
    const wordList& extraSwitches
)
{
    const dictionary& dict = dpmProperties.subOrEmptyDict("diagnostics");
    wordList allowed({"energyBudget", "flowStructure", "particleOutput", "sampleInterval", "probes",
                      "histogramBins", "tracers"});
    allowed.append(extraSwitches);
    checkKeywords(dict, allowed);
    dpm::DiagnosticsSettings d;
    d.energyBudget = dict.getOrDefault<Switch>("energyBudget", false);
    d.flowStructure = dict.getOrDefault<Switch>("flowStructure", false);
    d.particleOutput = dict.getOrDefault<Switch>("particleOutput", false);
    d.sampleInterval = readInRange(dict, "sampleInterval", 0, GREAT, 0, false);
    for (const vector& x : dict.getOrDefault<vectorList>("probes", vectorList())) d.probes.push_back(toArray(x));
    d.histogramBins = static_cast<int>(readInRange(dict, "histogramBins", 2, 100000, 50, false));
    for (const label id : dict.getOrDefault<labelList>("tracers", labelList())) d.tracers.push_back(id);
    return d;
}

Foam::scalar Foam::dpmDictionary::readProgressInterval(const dictionary& dpmProperties)
{
    return readInRange(dpmProperties, "progressInterval", 0, GREAT, 10, false);
}


std::map<std::string, double> Foam::dpmDictionary::readCoefficients(const dictionary& dict)
{
    std::map<std::string, double> coeffs;
    for (const entry& e : dict)
    {
        const scalar value = dict.get<scalar>(e.keyword());
        if (!(value >= 0 && value < GREAT))
        {
            FatalIOErrorInFunction(dict)
                << "coefficient " << e.keyword() << " = " << value << " in " << dict.name()
                << " is outside its range [0, 1e15) (the drag laws' coefficients are exponents,"
                << " constants and switch values, none negative)" << exit(FatalIOError);
        }
        coeffs[e.keyword()] = value;
    }
    return coeffs;
}


dpm::InitialFill Foam::dpmDictionary::readInitialFill
(
    const dictionary& dpmProperties,
    const dpm::Settings& s
)
{
    const dictionary& dict = dpmProperties.subDict("initialParticles");
    checkKeywords
    (
        dict,
        {"type", "species", "nParticles", "solidsFraction", "granularTemperature", "seed",
         "region", "gap", "positions", "velocities"}
    );
    dpm::InitialFill f;
    f.type = fillTypeNames.get("type", dict);
    const word speciesName = dict.getOrDefault<word>("species", word(s.species[0].name));
    f.species = -1;
    for (size_t k = 0; k < s.species.size(); ++k) if (s.species[k].name == speciesName) f.species = k;
    if (f.species < 0)
    {
        FatalIOErrorInFunction(dict)
            << "species " << speciesName << " in " << dict.name() << " is not defined in species {}"
            << exit(FatalIOError);
    }
    f.nParticles = dict.getOrDefault<label>("nParticles", 0);
    f.solidsFraction = readInRange(dict, "solidsFraction", 0, 1, 0, false);
    f.granularTemperature = readInRange(dict, "granularTemperature", 0, GREAT, 0, false);
    f.seed = dict.getOrDefault<label>("seed", 1);
    f.packedGap = readInRange(dict, "gap", 0, 1, 0.01, false);
    if (dict.found("region"))
    {
        const dictionary& r = dict.subDict("region");
        checkKeywords(r, {"min", "max"});
        f.regionGiven = true;
        f.regionLo = toArray(r.get<vector>("min"));
        f.regionHi = toArray(r.get<vector>("max"));
    }
    if (f.type == dpm::InitialFill::Type::list)
    {
        for (const vector& x : dict.get<vectorList>("positions")) f.positions.push_back(toArray(x));
        for (const vector& v : dict.getOrDefault<vectorList>("velocities", vectorList()))
        {
            if (!(cmptMax(cmptMag(v)) <= GREAT))
            {
                FatalIOErrorInFunction(dict)
                    << "velocity " << v << " in velocities of " << dict.name() << " (particle "
                    << label(f.velocities.size()) << "): each component must lie in [-1e15, 1e15]"
                    << " m/s" << exit(FatalIOError);
            }
            f.velocities.push_back(toArray(v));
        }
    }
    else if (f.nParticles <= 0 && f.solidsFraction <= 0)
    {
        FatalIOErrorInFunction(dict)
            << "give nParticles > 0 or solidsFraction in (0, 1] in " << dict.name()
            << exit(FatalIOError);
    }
    return f;
}
