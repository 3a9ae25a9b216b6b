// Writing the particles' cell fields and accumulating the time averages of gas and particle fields.
#include "particleFields.H"

#include "couplingError.H"
#include "OStringStream.H"

#include <regex>
#include "dpm/diagnostics/flowStructure.hpp"

namespace Foam
{

namespace
{

//- The function objects of system/controlDict (its `functions` sub-dictionaries).
std::vector<const dictionary*> functionObjects(const Time& t)
{
    std::vector<const dictionary*> fos;
    const dictionary* fns = t.controlDict().subDictPtr("functions");
    if (fns) for (const entry& e : *fns) if (e.isDict()) fos.push_back(&e.dict());
    return fos;
}

//- The fields a fieldAverage function object averages: each name of its `fields` list
//  followed by its item dictionary ("alpha { mean on; }").
wordList averagedFields(const dictionary& fo)
{
    wordList names;
    if (fo.getOrDefault<word>("type", "") != "fieldAverage" || !fo.found("fields")) return names;
    OStringStream os;
    os << fo.lookupEntry("fields", keyType::LITERAL);
    const std::string text = os.str();
    const std::regex item("([A-Za-z_][A-Za-z0-9_.:]*)\\s*\\{");
    for (auto m = std::sregex_iterator(text.begin(), text.end(), item); m != std::sregex_iterator(); ++m)
        names.append(word((*m)[1].str()));
    return names;
}

} // End anonymous namespace

template<int D>
std::vector<typename particleFields<D>::quantity> particleFields<D>::averaged()
{
    return {{"alpha", false, dimless}, {"p", false, dimPressure}, {"solidsFraction", false, dimless},
            {"Theta", false, sqr(dimVelocity)}, {"U", true, dimVelocity}, {"Us", true, dimVelocity}};
}


template<int D>
std::vector<std::string> particleFields<D>::averageNames()
{
    std::vector<std::string> names;
    for (const quantity& q : averaged())
    {
        if (!q.isVector) names.push_back(q.name);
        else for (int d = 0; d < D; ++d) names.push_back(std::string(q.name) + "xyz"[d]);
    }
    return names;
}


template<int D>
particleFields<D>::particleFields(particlePhase<D>& phase, bool particleFields, bool timeAverages)
:
    phase_(phase)
{
    const fvMesh& mesh = phase.mesh();
    auto io = [&](const word& name)
    {
        return IOobject(name, mesh.time().timeName(), mesh, IOobject::NO_READ, IOobject::AUTO_WRITE);
    };
    // a fieldAverage of the same field would write the same <name>Mean, and one would
    // silently overwrite the other
    const std::vector<const dictionary*> fos = functionObjects(mesh.time());
    for (const dictionary* fo : fos)
        for (const word& f : averagedFields(*fo))
            for (const quantity& q : averaged())
                if (timeAverages && f == q.name)
                    couplingFatal("the fieldAverage function object " + fo->dictName() + " in system/controlDict"
                                  " averages " + f + " into " + f + "Mean, which diagnostics.timeAverages in"
                                  " constant/dpmProperties writes too: switch timeAverages off (fieldAverage"
                                  " averages every step) or leave " + f + " out of the function object");
    // function objects (fieldAverage, probes, ...) read Theta, Us and solidsFraction at every step
    everyStep_ = particleFields && !fos.empty();
    if (timeAverages)
    {
        averages_ = std::make_unique<dpm::CellAverages>();
        for (const quantity& q : averaged())
        {
            const word name = word(q.name) + "Mean";
            if (q.isVector)
                meanVectors_.push_back(std::make_unique<volVectorField>(io(name), mesh, dimensionedVector(q.dims, Zero)));
            else
                meanScalars_.push_back(std::make_unique<volScalarField>(io(name), mesh, dimensionedScalar(q.dims, Zero)));
        }
    }
    if (!particleFields) return;
    theta_ = std::make_unique<volScalarField>(io("Theta"), mesh, dimensionedScalar(sqr(dimVelocity), Zero));
    solidsFraction_ = std::make_unique<volScalarField>(io("solidsFraction"), mesh, dimensionedScalar(dimless, Zero));
    Us_ = std::make_unique<volVectorField>(io("Us"), mesh, dimensionedVector(dimVelocity, Zero));
}


template<int D>
void particleFields<D>::accumulate(const std::vector<double>& eps, const volVectorField& U, const volScalarField& p)
{
    if (!averages_) return;
    const int nc = phase_.grid().nCells();
    const dpm::CellMotion<D> cm = dpm::cellMotion(phase_.grid(), phase_.sim().particles());
    std::vector<double> a(nc);
    for (const quantity& q : averaged())
    {
        const std::string name = q.name;
        if (name == "alpha") averages_->add(name, eps);
        else if (name == "solidsFraction") { for (int c = 0; c < nc; ++c) a[c] = 1.0 - eps[c]; averages_->add(name, a); }
        else if (name == "Theta") averages_->add(name, cm.theta);
        else if (name == "p") { for (int c = 0; c < nc; ++c) a[c] = p[c]; averages_->add(name, a); }
        else if (name == "U")
            for (int d = 0; d < D; ++d) { for (int c = 0; c < nc; ++c) a[c] = U[c][d]; averages_->add(name + "xyz"[d], a); }
        else if (name == "Us")
            for (int d = 0; d < D; ++d) averages_->add(name + "xyz"[d], cm.meanVelocity[d]);
    }
    averages_->endSample();
}


template<int D>
void particleFields<D>::afterStep(const std::vector<double>& eps)
{
    if (everyStep_) updateParticleFields(eps);
}


template<int D>
void particleFields<D>::updateParticleFields(const std::vector<double>& eps)
{
    if (!theta_) return;
    const dpm::CellMotion<D> cm = dpm::cellMotion(phase_.grid(), phase_.sim().particles());
    scalarField& th = theta_->primitiveFieldRef();
    scalarField& fs = solidsFraction_->primitiveFieldRef();
    vectorField& us = Us_->primitiveFieldRef();
    forAll(th, c)
    {
        th[c] = cm.theta[c];
        fs[c] = 1.0 - eps[c];
        us[c] = Zero;
        for (int d = 0; d < D; ++d) us[c][d] = cm.meanVelocity[d][c];
    }
    theta_->correctBoundaryConditions();
    solidsFraction_->correctBoundaryConditions();
    Us_->correctBoundaryConditions();
}


template<int D>
void particleFields<D>::update(const std::vector<double>& eps)
{
    if (!everyStep_) updateParticleFields(eps);
    if (!averages_ || averages_->samples() == 0) return;
    std::size_t ks = 0, kv = 0;
    for (const quantity& q : averaged())
    {
        if (!q.isVector)
        {
            const std::vector<double> m = averages_->mean(q.name);
            scalarField& f = meanScalars_[ks]->primitiveFieldRef();
            forAll(f, c) f[c] = m[c];
            meanScalars_[ks++]->correctBoundaryConditions();
            continue;
        }
        vectorField& f = meanVectors_[kv]->primitiveFieldRef();
        f = Zero;
        for (int d = 0; d < D; ++d)
        {
            const std::vector<double> m = averages_->mean(std::string(q.name) + "xyz"[d]);
            forAll(f, c) f[c][d] = m[c];
        }
        meanVectors_[kv++]->correctBoundaryConditions();
    }
}


template<int D>
void particleFields<D>::save(dpm::StateSink& w) const
{
    if (averages_) averages_->save(w);
}


template<int D>
void particleFields<D>::restore(const dpm::StateSource& r)
{
    if (averages_) averages_->restore(r, averageNames());
}


template class particleFields<2>;
template class particleFields<3>;

} // End namespace Foam
