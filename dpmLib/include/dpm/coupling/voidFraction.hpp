// Void fraction from exact particle-cell overlaps: circle-rectangle areas (2-D), sphere-box volumes (3-D).
#pragma once
#include "dpm/coupling/fluidGrid.hpp"
#include "dpm/core/particles.hpp"

#include <array>
#include <cstddef>
#include <vector>

namespace dpm {

// ---- Exact overlaps (closed form) -------------------------------------------------------------
// Both are inclusion-exclusion of a "primitive": the signed measure of the disk (ball) of
// radius R about the origin inside the box spanned by the origin and (x, y[, z]). A cell's
// overlap is the 4-term (8-term) alternating sum of the primitive at its corners, taken
// relative to the particle centre with coordinates clamped to [-R, R]. The sum over the cells
// of a grid therefore telescopes: it is pi R^2 (4/3 pi R^3) to round-off, and a cell that
// holds the whole particle gets it exactly. This generalises eqs. 2.45-2.47 to any placement.

//- Signed area of the disk |X| <= R inside [0, x] x [0, y] (negative when x y < 0);
//  x, y are clamped to [-R, R]. For 0 <= x, y <= R and x^2 + y^2 > R^2:
//  (x sqrt(R^2-x^2) + y sqrt(R^2-y^2))/2 + R^2 (asin(x/R) + asin(y/R) - pi/2)/2, else x y.
double circlePrimitive(double x, double y, double R);

//- Area of the disk of radius R about (cx, cy) inside the rectangle [x0, x1] x [y0, y1].
double circleRectangleOverlap(double cx, double cy, double R, double x0, double x1, double y0, double y1);

//- Volume of the ball |X| <= R with X > a, Y > b, Z > c, for a, b, c >= 0, in closed form:
//  the integral over z in [c, z_m], z_m = sqrt(R^2-a^2-b^2), of the disk-corner area
//  (eq. 2.45 at radius sqrt(R^2-z^2)), integrated analytically (derivation in the source).
double sphereCornerVolume(double a, double b, double c, double R);

//- Signed volume of the ball |X| <= R inside [0, x] x [0, y] x [0, z]; coordinates clamped to
//  [-R, R]. Inclusion-exclusion of eight sphereCornerVolume terms.
double spherePrimitive(double x, double y, double z, double R);

//- Volume of the ball of radius R about c inside the box [lo, hi].
double sphereBoxOverlap(const std::array<double, 3>& c, double R,
                        const std::array<double, 3>& lo, const std::array<double, 3>& hi);

// ---- 2-D to 3-D ------------------------------------------------------------------------------

//- Eq. 2.48 (Hoomans 2000): eps_3D = 1 - 2/sqrt(pi sqrt 3) (1 - eps_2D)^(3/2). It maps the
//  2-D hexagonal close packing (solids area fraction pi/(2 sqrt 3)) onto the 3-D FCC close
//  packing (solids volume fraction pi/(3 sqrt 2), eps_3D = 0.2595). The solids area fraction
//  1 - eps_2D is clamped to [0, 1], so eps_3D lies in [1 - 2/sqrt(pi sqrt 3), 1] = [0.1426, 1].
double voidFraction3DFrom2D(double eps2D);

//- Eq. 2.50: virtual third dimension of a 2-D cell, 2 3^(-3/4) Dp = 0.877 Dp, so that
//  V_cell = DX DY 2 3^(-3/4) Dp. (It is the depth at which the single-layer volume fraction
//  phi_2D (2/3) Dp/depth equals eq. 2.48 at the 2-D solids fraction phi_2D = pi/4.)
double virtualDepth(double Dp);
double virtualCellVolume(double dx, double dy, double Dp);

// ---- Per-cell solids and void fraction --------------------------------------------------------

//- Which cells each particle overlaps and the fraction of its area (2-D) or volume (3-D)
//  in each; a particle's fractions sum to 1 to round-off. Reusable to deposit any particle
//  quantity on the cells by overlap (solids velocity, particle volume, granular temperature).
struct ParticleCellWeights
{
    std::vector<std::size_t> start{0};   // particle p's entries are [start[p], start[p+1])
    std::vector<int> cell;
    std::vector<double> fraction;

    std::size_t nParticles() const { return start.size() - 1; }
    void clear() { start.assign(1, 0); cell.clear(); fraction.clear(); }
    //- cellValue[c] += fraction * value[p] for every particle p.
    void deposit(const std::vector<double>& value, std::vector<double>& cellValue) const;
};

//- Result of computeVoidFraction; reuse one object every step (no reallocation).
struct VoidFractionField
{
    std::vector<double> solids;          // per cell: solids area (2-D, m^2) or volume (3-D, m^3)
    std::vector<double> solidsFraction;  // solids / cell area (2-D: 1 - eps_2D) or / cell volume (3-D)
    std::vector<double> eps;             // 3-D void fraction: eq. 2.48 of eps_2D in 2-D; 1 - solidsFraction in 3-D
    ParticleCellWeights weights;
};

//- Exact overlap of every particle (centres r, radii) with the cells of grid. Periodic
//  directions wrap; in a non-periodic direction the part of a particle beyond the grid is
//  counted in the boundary cell (so no solids are lost; a particle inside walls never has any).
//  The solids fraction used for eps is clamped to [0, 1].
template<int D>
void computeVoidFraction(const FluidGrid<D>& grid, const typename FluidGrid<D>::Coordinates& r,
                         const std::vector<double>& radius, VoidFractionField& out);

//- The same with the lazily advanced positions of a particle store taken at time T.
template<int D>
void computeVoidFractionAt(const FluidGrid<D>& grid, const ParticleStore<D>& p, double T,
                           VoidFractionField& out);

//- Particle (sphere) volume per cell, sum over particles of fraction 4/3 pi R^3. In 2-D the
//  solids volume fraction for a cell depth W is volume/(DX DY W); with W = virtualDepth(Dp)
//  this is the virtual-depth form of eq. 2.50. In 3-D it equals VoidFractionField::solids.
void particleVolumePerCell(const ParticleCellWeights& w, const std::vector<double>& radius,
                           int nCells, std::vector<double>& volume);

} // namespace dpm
