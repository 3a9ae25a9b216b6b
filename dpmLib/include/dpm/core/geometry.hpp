// Geometry of one particle, the single definition of its volumes and areas (named by radius or diameter).
#pragma once
#include <cmath>

namespace dpm {

//- Volume of a sphere of radius R (disks carry sphere mass and volume).
inline double sphereVolumeOfRadius(double R) { return 4.0/3.0*M_PI*R*R*R; }

//- Volume of a sphere of diameter d (the same formula, at R = d/2, exact in binary).
inline double sphereVolumeOfDiameter(double d) { return sphereVolumeOfRadius(0.5*d); }

//- Area of a disk of radius R (the 2-D solids area of eqs. 2.45-2.47).
inline double diskAreaOfRadius(double R) { return M_PI*R*R; }

} // namespace dpm
