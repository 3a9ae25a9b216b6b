// Cell form: drag coefficients spread to cells, gas velocity and pressure gradient interpolated from cells.
#include "cellMomentumExchange.H"
#include "fvc.H"

#include "dpm/core/geometry.hpp"

namespace Foam
{

template<int D>
void cellMomentumExchange<D>::setCoefficients(gasFields& f)
{
    const auto& p = this->phase_.sim().particles();
    const std::size_t n = p.size();
    const double V = this->phase_.cellVolume();
    this->Kp_.assign(n, 0.0);
    this->interpolateAtParticles(f);
    scalarField& k = f.dragK.primitiveFieldRef();
    vectorField& ku = f.dragKUp.primitiveFieldRef();
    k = 0;
    ku = Zero;
    const double* u = &f.U.primitiveField()[0][0];
    for (std::size_t i = 0; i < n; ++i)
    {
        const auto& st = this->weights_[i];
        double slip2 = 0;
        for (int d = 0; d < D; ++d)
        {
            const double s = st.interpolate(u, 3, d) - p.v[d][i];
            slip2 += s*s;
        }
        this->Kp_[i] = this->particleDragCoefficient(i, std::sqrt(slip2));
        st.spread(this->Kp_[i]/V, k.data());
        for (int d = 0; d < D; ++d) st.spread(this->Kp_[i]*p.v[d][i]/V, &ku[0][0], 3, d);
    }
    f.dragK.correctBoundaryConditions();
    f.dragKUp.correctBoundaryConditions();
    f.alphaf = fvc::interpolate(f.alpha);
}


template<int D>
void cellMomentumExchange<D>::setParticleForces(const gasFields& f, const volVectorField* gradP)
{
    const auto& part = this->phase_.sim().particles();
    auto& drag = this->phase_.dragForce();
    auto& pressure = this->phase_.pressureForce();
    const double* u = &f.U.primitiveField()[0][0];
    const double* gp = &gradP->primitiveField()[0][0];
    // What the gas loses, sum over cells of V (K u - K Up), equals what the particles
    // gain, sum of Kp (u_p - v_p), because each particle's weights sum to one.
    for (std::size_t i = 0; i < part.size(); ++i)
    {
        const auto& st = this->weights_[i];
        const double Vp = dpm::sphereVolumeOfRadius(part.radius[i]);
        for (int d = 0; d < D; ++d)
        {
            const double ui = st.interpolate(u, 3, d);
            const double F = this->Kp_[i]*(ui - part.v[d][i]);
            this->particleGain_[d] += F;
            for (int k = 0; k < st.size; ++k)
                this->gasLoss_[d] += st.weight[k]*this->Kp_[i]*(u[3*st.cell[k] + d] - part.v[d][i]);
            drag.a[d][i] = F*part.invMass[i];
            pressure.a[d][i] = -Vp*st.interpolate(gp, 3, d)*part.invMass[i];
        }
    }
}


template class cellMomentumExchange<2>;
template class cellMomentumExchange<3>;

} // End namespace Foam
