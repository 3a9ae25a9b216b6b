// The cell form of the momentum exchange (pU/): drag per cell on the cell gas velocity.
#ifndef cellMomentumExchange_H
#define cellMomentumExchange_H

#include "momentumExchange.H"

namespace Foam
{

template<int D>
class cellMomentumExchange final : public momentumExchange<D>
{
public:
    cellMomentumExchange(particlePhase<D>& phase, const voidFractionExchange<D>& voidFraction, double restartTime)
    : momentumExchange<D>(phase, voidFraction, restartTime) {}
    bool needsCellPressureGradient() const override { return true; }

private:
    //- K = sum Vp beta/(1 - eps) w / V and K Up (eq. 2.34) with the particles' area weights.
    void setCoefficients(gasFields& f) override;
    //- Gas velocity and pressure gradient at the particles from cell values.
    void setParticleForces(const gasFields& f, const volVectorField* gradP) override;
};

} // End namespace Foam

#endif
