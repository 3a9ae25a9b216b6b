// particleModel auto: the cheapest measured model choice within an accuracy on the reference scene nearest the case.
#pragma once
#include "dpm/core/particles.hpp"
#include "dpm/core/settings.hpp"

#include <string>
#include <utility>
#include <vector>

namespace dpm {

//- What a case is doing at its start (or restart), as the choice sees it.
struct SceneIndicators
{
    bool gas = false;                 //- coupled to a gas (hardSphereFoam)
    double uOverUmf = -1;             //- the distributor's superficial velocity over u_mf (-1: unknown)
    double solidsFraction = 0;        //- particle area (2-D) or volume (3-D) over the domain's
    double agitation = 0;             //- granular temperature over g h, h the particles' mass centre above the floor (infinite without gravity)
    double restitution = 1;           //- particle-particle e
    bool particleFlux = false;        //- particles fed or drained: hard spheres only (particleFlux.md)
};

//- One measured point of the speed-accuracy study: a choice on a scene, its cost, the smallest
//  accuracy it meets (max over the scene's measures of |error|, where it exceeds two standard
//  errors; 0 where indistinguishable from the reference) and the dpmProperties entries it sets.
struct ModelChoiceRow
{
    std::string scene, choice;
    double cost = 0;                  //- wall s per simulated s, as measured
    double requiredAccuracy = 0;
    std::vector<std::pair<std::string, std::string>> entries;   //- dotted keys, e.g. softSphereCoeffs.maxOverlap
};

//- What auto chose and why.
struct ModelChoice
{
    std::string scene, why;           //- the nearest scene and the indicators that put the case there
    ModelChoiceRow row;               //- the choice (row.choice "hardSphere" with no entries: the fallback)
    double accuracy = 0;
    bool measured = false;            //- false: no row of the scene met the accuracy (the exact model)
};

//- The table compiled in from studies/speedAccuracy/modelChoices.csv.
const std::string& builtInModelChoices();
//- Rows of a modelChoices.csv text (comment lines start with #); a malformed row throws Error.
std::vector<ModelChoiceRow> parseModelChoices(const std::string& text);
//- Indicators of particles at the start: solids fraction over the domain, agitation T/(g h).
template<int D>
SceneIndicators particleIndicators(const ParticleStore<D>& p, const Settings& s);
//- The reference scene nearest the indicators (enskogGas, haffCooling, settlingBed, bubblingBed), and why.
std::pair<std::string, std::string> nearestScene(const SceneIndicators& in);
//- The cheapest row of the nearest scene whose requiredAccuracy is within accuracy.
ModelChoice chooseModel(const std::vector<ModelChoiceRow>& table, const SceneIndicators& in, double accuracy);
//- Set the choice's entries in s (particleModel, softSphereCoeffs.*, collision.minco,
//  collision.tcModel.contactDuration, neighbourList.skin); another key throws Error listing these.
void applyChoice(Settings& s, const ModelChoiceRow& row);

} // namespace dpm
