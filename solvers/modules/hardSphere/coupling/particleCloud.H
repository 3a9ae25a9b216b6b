// The particles as an OpenFOAM lagrangian cloud at write times (<time>/lagrangian/<name>/), for foamToVTK and ParaView.
#ifndef particleCloud_H
#define particleCloud_H

#include "particlePhase.H"

namespace Foam
{

//- Writes <time>/lagrangian/<name>/ as OpenFOAM v1912 writes a cloud: coordinates
//  (barycentric) and positions (the v1706 format, which ParaView's OpenFOAM reader
//  and foamToVTK read), origProcId, origId, and the fields d (diameter, m), U (m/s),
//  omega (rad/s), id (dpmLib's particle id, fixed for a particle's life) and rho
//  (kg/m3). 2-D disks lie in the mid-plane of the one-cell-thick slab.
template<int D>
class particleCloud
{
public:
    //- An empty name switches the output off.
    particleCloud(const particlePhase<D>& phase, const word& name);

    const word& name() const { return name_; }
    //- 2-D: the z of the slab's mid-plane, where the particles are shown.
    scalar planeZ() const { return planeZ_; }
    //- The particles at the current time into the current time directory.
    void write() const;

private:
    const particlePhase<D>& phase_;
    const word name_;
    scalar planeZ_;     //- 2-D: z of the mid-plane of the slab
};

} // End namespace Foam

#endif
