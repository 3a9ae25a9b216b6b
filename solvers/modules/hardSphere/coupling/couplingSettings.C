// Reading the coupling sub-dictionary: drag law, void-fraction limits, inlet, jets, outlet, statistics.
#include "couplingSettings.H"
#include "superficialInletVelocityFvPatchVectorField.H"
#include "dpmDictionary.H"
#include "meshGrid.H"
#include "Switch.H"
#include "emptyPolyPatch.H"
#include "wallPolyPatch.H"
#include "volFields.H"
#include "IStringStream.H"
#include "OStringStream.H"
#include "Constant.H"

#include "dpm/core/error.hpp"

namespace Foam
{

namespace
{

//- A scalar keyword with a default that must lie in [lo, hi].
scalar inRange(const dictionary& dict, const word& key, scalar deflt, scalar lo, scalar hi)
{
    const scalar value = dict.getOrDefault<scalar>(key, deflt);
    if (!(value >= lo && value <= hi))
    {
        FatalIOErrorInFunction(dict)
            << "Keyword " << key << " = " << value << " in " << dict.name()
            << " is outside its range [" << lo << ", " << hi << "]" << exit(FatalIOError);
    }
    return value;
}

//- A patch gas flows through: not a wall or an empty (2-D) patch.
label flowPatch(const fvMesh& mesh, const dictionary& dict, const char* what)
{
    const label id = patchIndex(mesh, dict, "patch");
    const polyPatch& pp = mesh.boundaryMesh()[id];
    if (isA<wallPolyPatch>(pp) || isA<emptyPolyPatch>(pp) || pp.size() == 0)
    {
        FatalIOErrorInFunction(dict)
            << "patch " << pp.name() << " in " << dict.name() << " is of type " << pp.type()
            << (pp.size() == 0 ? " with no faces" : "") << ": " << what << " needs a patch of type patch"
            << " (constant/polyMesh/boundary)" << exit(FatalIOError);
    }
    return id;
}

//- The superficial velocity of an inflow patch whose 0/U condition is OpenFOAM's
//  interstitialInletVelocity (U = inletVelocity/alpha, as DPMFoam's cases give it): the
//  inletVelocity into the domain; a negative value when the patch has another condition.
//  Its entries are read as the condition writes them.
scalar interstitialInletVelocity(const fvMesh& mesh, label patch, const dictionary& in)
{
    const fvPatchVectorField& Ub = mesh.lookupObject<volVectorField>("U").boundaryField()[patch];
    if (Ub.type() != "interstitialInletVelocity") return -1;
    OStringStream os;
    Ub.write(os);
    IStringStream is(os.str());
    const dictionary d(is);
    const word alpha = d.getOrDefault<word>("alpha", "alpha");
    const vectorField v("inletVelocity", d, Ub.size());
    const vectorField n(mesh.boundary()[patch].nf());
    const scalarField un(-(v & n));
    const scalar u = average(un);
    const scalar tangential = Ub.size() ? max(mag(v + un*n)) : 0;
    if (alpha != "alpha" || max(mag(un - u)) > 1e-12*mag(u) || tangential > 1e-12*mag(u) || !(u >= 0))
    {
        FatalIOErrorInFunction(in)
            << "0/U's interstitialInletVelocity on patch " << mesh.boundary()[patch].name()
            << " must blow one velocity normal into the domain through the field alpha (found alpha "
            << alpha << ", normal velocity " << min(un) << " to " << max(un) << " m/s, tangential up to "
            << tangential << " m/s): give a uniform normal inletVelocity, or the velocity in " << in.name()
            << exit(FatalIOError);
    }
    return u;
}


inflowSettings readInflow(const dictionary& in, const fvMesh& mesh)
{
    dpmDictionary::checkKeywords(in, {"patch", "superficialVelocity", "uMfMultiple", "fixedVoidFraction"});
    inflowSettings f;
    f.patch = flowPatch(mesh, in, "an inflow");
    const fvPatchVectorField& Ub = mesh.lookupObject<volVectorField>("U").boundaryField()[f.patch];
    const auto* given = isA<superficialInletVelocityFvPatchVectorField>(Ub)
        ? &refCast<const superficialInletVelocityFvPatchVectorField>(Ub) : nullptr;
    const scalar fromU = interstitialInletVelocity(mesh, f.patch, in);
    f.fromBoundaryCondition = fromU >= 0 || given;
    if (in.found("superficialVelocity") + in.found("uMfMultiple") + f.fromBoundaryCondition != 1
     || (given && in.found("fixedVoidFraction")))
    {
        FatalIOErrorInFunction(in)
            << "give either superficialVelocity (m/s) or uMfMultiple (times u_mf) in " << in.name()
            << ", or the patch's velocity in 0/U as interstitialInletVelocity or superficialInletVelocity ("
            << mesh.boundary()[f.patch].name() << " has " << Ub.type() << "): one of them"
            << (given && in.found("fixedVoidFraction") ? " (fixedVoidFraction then in 0/U too)" : "")
            << exit(FatalIOError);
    }
    f.uMfMultiple = given ? given->uMfMultiple() : in.found("uMfMultiple");
    const word key = f.uMfMultiple ? "uMfMultiple" : "superficialVelocity";
    if (given) f.superficial.reset(given->function().clone().ptr());
    else if (f.fromBoundaryCondition) f.superficial.reset(new Function1Types::Constant<scalar>(key, fromU));
    else f.superficial.reset(Function1<scalar>::New(key, in).ptr());
    // the inflow must not turn negative over the run (sampled at every DT, up to 10^5 points)
    const Time& time = mesh.time();
    const scalar t0 = time.startTime().value(), t1 = time.endTime().value();
    const label n = min(max(label((t1 - t0)/time.deltaTValue()), 1), 100000);
    for (label k = 0; k <= n; ++k)
    {
        const scalar t = t0 + (t1 - t0)*k/n, value = f.superficial->value(t);
        if (!(value >= 0 && value < GREAT))
        {
            FatalIOErrorInFunction(in)
                << key << " in " << in.name() << " is " << value << " at t = " << t
                << " s: it must lie in [0, 1e15) over the run (" << t0 << " to " << t1 << " s)"
                << exit(FatalIOError);
        }
    }
    f.fixedEps = given ? given->fixedVoidFraction() : in.getOrDefault<scalar>("fixedVoidFraction", -1);
    if (f.fixedEps > 1)
    {
        FatalIOErrorInFunction(in) << "fixedVoidFraction " << f.fixedEps << " in " << in.name()
            << " must lie in (0, 1]" << exit(FatalIOError);
    }
    return f;
}

//- The word `key` of dict, one of `valid` (deflt when absent); a fatal IO error lists them.
word oneOf(const dictionary& dict, const word& key, const wordList& valid, const word& deflt)
{
    const word value = dict.getOrDefault<word>(key, deflt);
    if (!valid.found(value))
    {
        FatalIOErrorInFunction(dict) << key << ' ' << value << " in " << dict.name() << " must be one of "
            << valid << exit(FatalIOError);
    }
    return value;
}

} // End anonymous namespace


couplingSettings couplingSettings::read(const dictionary& dict, const fvMesh& mesh)
{
    couplingSettings c;
    c.dragModel = dict.get<word>("dragModel");
    dpmDictionary::checkKeywords
    (
        dict, {"dragModel", c.dragModel + "Coeffs", "inlet", "outlet", "minimumFluidizationVoidFraction",
               "minVoidFraction", "maxVoidFractionForDrag", "frozenParticles", "statisticsStartTime", "jets",
               "voidFraction2D", "particleVoidFraction", "particleGasVelocity"}
    );
    const word vf2D = dict.getOrDefault<word>("voidFraction2D", "hoomans");
    if (vf2D != "hoomans" && vf2D != "virtualDepth")
    {
        FatalIOErrorInFunction(dict) << "voidFraction2D " << vf2D << " in " << dict.name()
            << " must be hoomans (eq. 2.48) or virtualDepth (particle volume / eq. 2.50 cell volume)"
            << exit(FatalIOError);
    }
    c.virtualDepthVoidFraction = vf2D == "virtualDepth";
    c.cellVoidFractionAtParticle =
        oneOf(dict, "particleVoidFraction", {"interpolated", "cell"}, "interpolated") == "cell";
    c.interstitialGasVelocityAtParticle =
        oneOf(dict, "particleGasVelocity", {"superficial", "interstitial"}, "superficial") == "interstitial";
    c.statisticsStartTime = inRange(dict, "statisticsStartTime", c.statisticsStartTime, 0, GREAT);
    c.frozenParticles = dict.getOrDefault<Switch>("frozenParticles", false);
    try
    {
        c.drag = dpm::makeDragLaw(c.dragModel, dpmDictionary::readCoefficients(dict.subOrEmptyDict(c.dragModel + "Coeffs")));
    }
    catch (const dpm::Error& e)
    {
        FatalIOErrorInFunction(dict) << e.what() << " (dragModel in " << dict.name() << ")" << exit(FatalIOError);
    }
    c.minVoidFraction = inRange(dict, "minVoidFraction", c.minVoidFraction, 0, 1);
    c.maxVoidFractionForDrag = inRange(dict, "maxVoidFractionForDrag", c.maxVoidFractionForDrag, SMALL, 1);
    c.minimumFluidizationVoidFraction =
        inRange(dict, "minimumFluidizationVoidFraction", c.minimumFluidizationVoidFraction, SMALL, 1 - SMALL);
    if (dict.found("outlet"))
    {
        const dictionary& out = dict.subDict("outlet");
        dpmDictionary::checkKeywords(out, {"patch"});
        c.outletPatch = flowPatch(mesh, out, "the outlet");
    }
    if (dict.found("inlet"))                          // else a closed box
    {
        c.inflows.push_back(readInflow(dict.subDict("inlet"), mesh));
        c.inletGiven = true;
    }
    if (dict.found("jets"))
    {
        for (const entry& e : dict.subDict("jets"))
        {
            if (!e.isDict())
            {
                FatalIOErrorInFunction(dict) << "jets entry " << e.keyword() << " in " << dict.name()
                    << " must be a dictionary { patch ...; superficialVelocity ...; }" << exit(FatalIOError);
            }
            c.inflows.push_back(readInflow(e.dict(), mesh));
        }
    }
    return c;
}

} // End namespace Foam
