// Particles -> gas: the void fraction of every cell (eqs. 2.44-2.48, or the virtual depth of eq. 2.50).
#ifndef voidFractionExchange_H
#define voidFractionExchange_H

#include "particlePhase.H"
#include "volFields.H"

#include "dpm/coupling/voidFraction.hpp"

namespace Foam
{

template<int D>
class voidFractionExchange
{
public:
    explicit voidFractionExchange(particlePhase<D>& phase) : phase_(phase) {}

    //- The void fraction for the particles now (all at the current time between steps):
    //  exact overlaps, then eq. 2.48 in 2-D, or with voidFraction2D virtualDepth
    //  eps = 1 - particle volume / virtual cell volume (eq. 2.50), the volumes the
    //  particles' -Vp grad p is counted with.
    void compute();

    //- compute(), then alpha: a fatal error below minVoidFraction (the grid is too fine),
    //  the inflows' fixedVoidFraction in the cells next to them.
    void write(volScalarField& alpha);

    //- Per-cell void fraction of the last compute().
    const std::vector<double>& eps() const { return vf_.eps; }

private:
    particlePhase<D>& phase_;
    dpm::VoidFractionField vf_;
    std::vector<double> volume_;
};

} // End namespace Foam

#endif
