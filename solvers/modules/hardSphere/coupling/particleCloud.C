// Writing the particles as an OpenFOAM passiveParticle cloud with their diameter, velocity, spin, id and density.
#include "particleCloud.H"
#include "couplingError.H"
#include "passiveParticleCloud.H"
#include "IOField.H"

namespace Foam
{

template<int D>
particleCloud<D>::particleCloud(const particlePhase<D>& phase, const word& name)
:
    phase_(phase),
    name_(name),
    planeZ_(0.5*(phase.mesh().bounds().min().z() + phase.mesh().bounds().max().z()))
{}


template<int D>
void particleCloud<D>::write() const
{
    if (name_.empty()) return;
    const fvMesh& mesh = phase_.mesh();
    const auto& part = phase_.sim().particles();
    const double t = phase_.sim().time();
    const label n = label(part.size());
    // origId counts the particles made since the process started; each write makes the
    // cloud anew, so count from 0 (origId = storage index, the same after a restart)
    particle::particleCount_ = 0;
    passiveParticleCloud cloud(mesh, name_, IDLList<passiveParticle>());
    vectorField U(n, Zero), omega(n, Zero);
    scalarField d(n), rho(n);
    labelField id(n);
    for (label i = 0; i < n; ++i)
    {
        vector x(0, 0, planeZ_);
        std::array<double, D> xd{};
        for (int c = 0; c < D; ++c) x[c] = xd[c] = part.positionAt(c, i, t);
        for (int c = 0; c < D; ++c) U[i][c] = part.v[c][i];
        const int cell = phase_.grid().cellOf(xd);
        if (cell < 0) couplingFatal("particle " + std::to_string(part.id[i]) + " lies outside the mesh");
        cloud.addParticle(new passiveParticle(mesh, x, label(cell)));
        // disks spin about z
        for (int c = 0; part.rotating && c < dpm::rotationComponents<D>; ++c)
            omega[i][(D == 2 ? 2 : c)] = part.omega[c][i];
        d[i] = 2*part.radius[i];
        rho[i] = part.mass[i]/(4.0/3.0*constant::mathematical::pi*pow3(part.radius[i]));
        id[i] = label(part.id[i]);
    }
    cloud.write(n > 0);
    IOField<vector>(cloud.fieldIOobject("U", IOobject::NO_READ), U).write(n > 0);
    IOField<vector>(cloud.fieldIOobject("omega", IOobject::NO_READ), omega).write(n > 0);
    IOField<scalar>(cloud.fieldIOobject("d", IOobject::NO_READ), d).write(n > 0);
    IOField<scalar>(cloud.fieldIOobject("rho", IOobject::NO_READ), rho).write(n > 0);
    IOField<label>(cloud.fieldIOobject("id", IOobject::NO_READ), id).write(n > 0);
}


template class particleCloud<2>;
template class particleCloud<3>;

} // End namespace Foam
