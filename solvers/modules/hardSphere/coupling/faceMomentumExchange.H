// The face form of the momentum exchange (pUf/): drag on the face velocities of a staggered grid.
#ifndef faceMomentumExchange_H
#define faceMomentumExchange_H

#include "faceMap.H"
#include "momentumExchange.H"

namespace Foam
{

template<int D>
class faceMomentumExchange final : public momentumExchange<D>
{
public:
    faceMomentumExchange(particlePhase<D>& phase, const voidFractionExchange<D>& voidFraction, double restartTime);
    bool needsCellPressureGradient() const override { return false; }

private:
    //- The face void fraction alphaf (from the particles' staggered weights where volumes
    //  are consistent), and the drag per unit volume on the face-normal velocities,
    //  Kf = sum w Kp alphaf/eps_p / V and KUpf = sum w Kp Up.n / V; the gas velocity at a
    //  particle is the interpolated superficial face velocity (alphaPhi of the last step)
    //  over its void fraction.
    void buildWeights() override;
    void setCoefficients(gasFields& f) override;
    //- Gas velocity and pressure gradient at the particles from face values, and the
    //  gas's loss from dragKf, dragKUpf on the final face velocities.
    void setParticleForces(const gasFields& f, const volVectorField* gradP) override;
    //- The gas velocity along d at particle i from face values u: interpolated, over the
    //  particle's void fraction when u is superficial (particleGasVelocity superficial),
    //  as it is when u is interstitial (particleGasVelocity interstitial, eq. 2.39)
    double gasVelocityAt(int d, std::size_t i, const std::array<std::vector<double>, D>& u) const;
    //- Superficial face velocities j to interstitial ones, j/alphaf, face by face.
    static void toInterstitial(const std::array<std::vector<double>, D>& alphaf, std::array<std::vector<double>, D>& j);
    //- Interpolated, and where the gas void fraction is particle volume over cell volume
    //  (3-D, or 2-D with voidFraction2D virtualDepth) 1 - sum Vp w / V with the particles'
    //  staggered weights, so that the pressure force the particles get and the one the gas
    //  gets at the faces add up to the whole (sum of grad p over the faces).
    void setFaceVoidFraction(const volScalarField& alpha, surfaceScalarField& alphaf) const;
    //- The distributor's (and jets') boundary faces get the drag of the internal face next
    //  to them: the particles of the half cell by the boundary act on that face's control
    //  volume, and the fixed-flux pressure gradient of the boundary face (constrainPressure)
    //  must carry their resistance too, or the pressure drop over that half cell is lost.
    void copyDragToInflowFaces(surfaceScalarField& Kf, surfaceScalarField& KUpf) const;

    faceMap<D> faces_;
    dpm::FaceWeights<D> faceWeights_;
    std::array<std::vector<double>, D> faceJ_, faceGrad_;
};

} // End namespace Foam

#endif
