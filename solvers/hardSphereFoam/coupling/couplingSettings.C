// Reading the coupling sub-dictionary: drag law, void-fraction limits, inlet, jets, outlet, statistics.
#include "couplingSettings.H"
#include "dpmDictionary.H"
#include "meshGrid.H"
#include "Switch.H"

#include "dpm/core/error.hpp"

namespace Foam
{

namespace
{

inflowSettings readInflow(const dictionary& in, const fvMesh& mesh)
{
    dpmDictionary::checkKeywords(in, {"patch", "superficialVelocity", "uMfMultiple", "fixedVoidFraction"});
    inflowSettings f;
    f.patch = patchIndex(mesh, in, "patch");
    if (in.found("superficialVelocity") == in.found("uMfMultiple"))
    {
        FatalIOErrorInFunction(in)
            << "give either superficialVelocity (m/s) or uMfMultiple (times u_mf) in " << in.name()
            << exit(FatalIOError);
    }
    f.uMfMultiple = in.found("uMfMultiple");
    const word key = f.uMfMultiple ? "uMfMultiple" : "superficialVelocity";
    f.superficial.reset(Function1<scalar>::New(key, in).ptr());
    f.fixedEps = in.getOrDefault<scalar>("fixedVoidFraction", -1);
    if (f.fixedEps > 1)
    {
        FatalIOErrorInFunction(in) << "fixedVoidFraction " << f.fixedEps << " in " << in.name()
            << " must lie in (0, 1]" << exit(FatalIOError);
    }
    return f;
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
               "voidFraction2D"}
    );
    const word vf2D = dict.getOrDefault<word>("voidFraction2D", "hoomans");
    if (vf2D != "hoomans" && vf2D != "virtualDepth")
    {
        FatalIOErrorInFunction(dict) << "voidFraction2D " << vf2D << " in " << dict.name()
            << " must be hoomans (eq. 2.48) or virtualDepth (particle volume / eq. 2.50 cell volume)"
            << exit(FatalIOError);
    }
    c.virtualDepthVoidFraction = vf2D == "virtualDepth";
    c.statisticsStartTime = dict.getOrDefault<scalar>("statisticsStartTime", c.statisticsStartTime);
    c.frozenParticles = dict.getOrDefault<Switch>("frozenParticles", false);
    try
    {
        c.drag = dpm::makeDragLaw(c.dragModel, dpmDictionary::readCoefficients(dict.subOrEmptyDict(c.dragModel + "Coeffs")));
    }
    catch (const dpm::Error& e)
    {
        FatalIOErrorInFunction(dict) << e.what() << " (dragModel in " << dict.name() << ")" << exit(FatalIOError);
    }
    c.minVoidFraction = dict.getOrDefault<scalar>("minVoidFraction", c.minVoidFraction);
    c.maxVoidFractionForDrag = dict.getOrDefault<scalar>("maxVoidFractionForDrag", c.maxVoidFractionForDrag);
    c.minimumFluidizationVoidFraction =
        dict.getOrDefault<scalar>("minimumFluidizationVoidFraction", c.minimumFluidizationVoidFraction);
    if (dict.found("outlet"))
    {
        const dictionary& out = dict.subDict("outlet");
        dpmDictionary::checkKeywords(out, {"patch"});
        c.outletPatch = patchIndex(mesh, out, "patch");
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
