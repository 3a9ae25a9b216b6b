// Cell fields of the particles for ParaView (Theta, Us, solidsFraction) and the time averages (<name>Mean).
#ifndef particleFields_H
#define particleFields_H

#include "particlePhase.H"
#include "volFields.H"

#include "dpm/coupling/cellAverages.hpp"
#include "dpm/core/state.hpp"

#include <memory>
#include <vector>

namespace Foam
{

template<int D>
class particleFields
{
public:
    //- particleFields and timeAverages are the switches of the diagnostics sub-dictionary.
    particleFields(particlePhase<D>& phase, bool particleFields, bool timeAverages);

    //- One sample of every averaged quantity (the caller decides when).
    void accumulate(const std::vector<double>& eps, const volVectorField& U, const volScalarField& p);
    //- After every particle step: Theta, Us, solidsFraction when function objects may read
    //  them (any in system/controlDict); otherwise they are made at write times only.
    void afterStep(const std::vector<double>& eps);
    //- Theta (eqs. 2.52-2.54), Us, solidsFraction and the means for the coming write.
    void update(const std::vector<double>& eps);
    void save(dpm::StateSink& w) const;
    void restore(const dpm::StateSource& r);

private:
    //- The averaged quantities, each once: name, vector or scalar, dimensions of its mean.
    struct quantity { const char* name; bool isVector; dimensionSet dims; };
    static std::vector<quantity> averaged();
    //- Names of the stored averages: scalars as named, vectors per component (Ux, Uy ...).
    static std::vector<std::string> averageNames();
    void updateParticleFields(const std::vector<double>& eps);

    particlePhase<D>& phase_;
    bool everyStep_ = false;
    std::unique_ptr<volScalarField> theta_, solidsFraction_;
    std::unique_ptr<volVectorField> Us_;
    std::unique_ptr<dpm::CellAverages> averages_;
    std::vector<std::unique_ptr<volScalarField>> meanScalars_;
    std::vector<std::unique_ptr<volVectorField>> meanVectors_;
};

} // End namespace Foam

#endif
