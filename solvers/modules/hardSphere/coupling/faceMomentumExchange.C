// Face form: drag coefficients on staggered faces, face void fraction, gas forces from face values.
#include "faceMomentumExchange.H"
#include "couplingError.H"
#include "fvc.H"

#include "dpm/core/geometry.hpp"

namespace Foam
{

template<int D>
faceMomentumExchange<D>::faceMomentumExchange
(
    particlePhase<D>& phase, const voidFractionExchange<D>& voidFraction, double restartTime
)
:
    momentumExchange<D>(phase, voidFraction, restartTime),
    faces_(phase.mesh(), phase.grid(), phase.cellVolume())
{}


template<int D>
void faceMomentumExchange<D>::buildWeights()
{
    momentumExchange<D>::buildWeights();
    faceWeights_.build(this->phase_.grid(), this->phase_.sim().particles().r);
}


template<int D>
void faceMomentumExchange<D>::setCoefficients(gasFields& f)
{
    const auto& p = this->phase_.sim().particles();
    const std::size_t n = p.size();
    this->Kp_.assign(n, 0.0);
    this->interpolateAtParticles(f);
    faces_.values(f.alphaPhi, true, true, faceJ_);      // the previous step's superficial velocities
    setFaceVoidFraction(f.alpha, f.alphaf);
    std::array<std::vector<double>, D> af;
    faces_.values(f.alphaf, false, false, af);
    f.dragKf = dimensionedScalar(f.dragKf.dimensions(), Zero);
    f.dragKUpf = dimensionedScalar(f.dragKUpf.dimensions(), Zero);
    scalarField& kf = f.dragKf.primitiveFieldRef();
    scalarField& kuf = f.dragKUpf.primitiveFieldRef();
    const auto& epsP = this->epsP_;
    const bool interstitial = this->phase_.coupling().interstitialGasVelocityAtParticle;
    if (interstitial) toInterstitial(af, faceJ_);
    for (std::size_t i = 0; i < n; ++i)
    {
        double slip2 = 0;
        for (int d = 0; d < D; ++d)
        {
            const double s = gasVelocityAt(d, i, faceJ_) - p.v[d][i];
            slip2 += s*s;
        }
        this->Kp_[i] = this->particleDragCoefficient(i, std::sqrt(slip2));
        // drag on the gas at face f: w Kp (alphaf u_f/eps_p - v_p.n), u_f = phi_f/|Sf|
        // (superficial), or w Kp (u_f - v_p.n) (interstitial)
        for (int d = 0; d < D; ++d)
        {
            const auto& st = faceWeights_.at(d, i);
            for (int k = 0; k < st.size; ++k)
            {
                const label face = faces_.faceLabel(d, st.cell[k]);
                const double w = st.weight[k]*this->Kp_[i]/faces_.volume(d, st.cell[k]);
                kf[face] += interstitial ? w : w*af[d][st.cell[k]]/epsP[i];
                kuf[face] += w*faces_.sign(d, st.cell[k])*p.v[d][i];
            }
        }
    }
    copyDragToInflowFaces(f.dragKf, f.dragKUpf);
}


template<int D>
double faceMomentumExchange<D>::gasVelocityAt(int d, std::size_t i, const std::array<std::vector<double>, D>& u) const
{
    const double ui = faceWeights_.at(d, i).interpolate(u[d].data());
    return this->phase_.coupling().interstitialGasVelocityAtParticle ? ui : ui/this->epsP_[i];
}


template<int D>
void faceMomentumExchange<D>::toInterstitial
(
    const std::array<std::vector<double>, D>& alphaf, std::array<std::vector<double>, D>& j
)
{
    for (int d = 0; d < D; ++d)
        for (std::size_t k = 0; k < j[d].size(); ++k) j[d][k] /= alphaf[d][k];
}


template<int D>
void faceMomentumExchange<D>::setFaceVoidFraction(const volScalarField& alpha, surfaceScalarField& alphaf) const
{
    alphaf = fvc::interpolate(alpha);
    if (D == 2 && !this->phase_.coupling().virtualDepthVoidFraction) return;
    const auto& p = this->phase_.sim().particles();
    scalarField& a = alphaf.primitiveFieldRef();
    for (int d = 0; d < D; ++d)
        for (const label f : faces_.labels(d)) a[f] = 1.0;
    for (std::size_t i = 0; i < p.size(); ++i)
    {
        const double Vp = dpm::sphereVolumeOfRadius(p.radius[i]);
        for (int d = 0; d < D; ++d)
        {
            const auto& st = faceWeights_.at(d, i);
            for (int k = 0; k < st.size; ++k)
                a[faces_.faceLabel(d, st.cell[k])] -= st.weight[k]*Vp/faces_.volume(d, st.cell[k]);
        }
    }
    const scalar minEps = this->phase_.coupling().minVoidFraction;
    for (int d = 0; d < D; ++d)
        for (const label f : faces_.labels(d))
            if (a[f] < minEps)
            {
                couplingFatal("face void fraction " + std::to_string(a[f]) + " at face " + std::to_string(f)
                    + " is below minVoidFraction " + std::to_string(minEps)
                    + ": the grid is too fine for the particles");
            }
}


template<int D>
void faceMomentumExchange<D>::copyDragToInflowFaces(surfaceScalarField& Kf, surfaceScalarField& KUpf) const
{
    const fvMesh& mesh = this->phase_.mesh();
    for (const inflowSettings& in : this->phase_.coupling().inflows)
    {
        const fvPatch& fp = mesh.boundary()[in.patch];
        scalarField& kb = Kf.boundaryFieldRef()[in.patch];
        scalarField& kub = KUpf.boundaryFieldRef()[in.patch];
        forAll(fp, i)
        {
            const vector& Sf = fp.Sf()[i];
            int d = 0;
            for (int e = 1; e < D; ++e) if (mag(Sf[e]) > mag(Sf[d])) d = e;
            const auto k = faces_.nearest(fp.Cf()[i], d);
            kb[i] = Kf[faces_.faceLabel(d, k)];
            // along +d on the internal face, along the boundary face's outward normal here
            const double up = KUpf[faces_.faceLabel(d, k)]*faces_.sign(d, k);
            kub[i] = Sf[d] > 0 ? up : -up;
        }
    }
}


template<int D>
void faceMomentumExchange<D>::setParticleForces(const gasFields& f, const volVectorField*)
{
    const auto& part = this->phase_.sim().particles();
    auto& drag = this->phase_.dragForce();
    auto& pressure = this->phase_.pressureForce();
    faces_.values(f.alphaPhi, true, true, faceJ_);
    if (this->phase_.coupling().interstitialGasVelocityAtParticle)
    {
        std::array<std::vector<double>, D> af;
        faces_.values(f.alphaf, false, false, af);
        toInterstitial(af, faceJ_);
    }
    faces_.values(surfaceScalarField(fvc::snGrad(f.p)), true, false, faceGrad_);
    // the particles: the gas velocity of particleGasVelocity, face pressure gradient
    for (std::size_t i = 0; i < part.size(); ++i)
    {
        const double Vp = dpm::sphereVolumeOfRadius(part.radius[i]);
        for (int d = 0; d < D; ++d)
        {
            const auto& st = faceWeights_.at(d, i);
            const double F = this->Kp_[i]*(gasVelocityAt(d, i, faceJ_) - part.v[d][i]);
            this->particleGain_[d] += F;
            drag.a[d][i] = F*part.invMass[i];
            pressure.a[d][i] = -Vp*st.interpolate(faceGrad_[d].data())*part.invMass[i];
        }
    }
    // the gas: its face drag terms V (Kf u_f - KUpf) on the final face velocities
    const scalarField& Kf = f.dragKf.primitiveField();
    const scalarField& KUpf = f.dragKUpf.primitiveField();
    const scalarField& alphaf = f.alphaf.primitiveField();
    const scalarField& magSf = this->phase_.mesh().magSf().primitiveField();
    for (int d = 0; d < D; ++d)
        for (std::size_t k = 0; k < faces_.size(d); ++k)
        {
            const label face = faces_.faceLabel(d, k);
            const double uf = f.alphaPhi[face]/(alphaf[face]*magSf[face]);
            this->gasLoss_[d] += faces_.sign(d, k)*faces_.volume(d, k)*(Kf[face]*uf - KUpf[face]);
        }
}


template class faceMomentumExchange<2>;
template class faceMomentumExchange<3>;

} // End namespace Foam
