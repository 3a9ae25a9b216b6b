// The per-cell void fraction from the exact overlaps of cellOverlap.cpp, and particle volumes per cell.
#include "dpm/coupling/voidFraction.hpp"
#include "dpm/core/error.hpp"
#include "dpm/core/geometry.hpp"
#include "overlapPrimitives.hpp"

#include <cmath>
#include <string>
#include <utility>

namespace dpm {

using namespace overlap;

double voidFraction3DFrom2D(double eps2D)
{
    double phi = 1.0 - eps2D;
    phi = phi < 0 ? 0 : (phi > 1 ? 1 : phi);
    return 1.0 - 2.0/std::sqrt(M_PI*std::sqrt(3.0))*phi*std::sqrt(phi);
}

double virtualDepth(double Dp) { return 2.0*std::pow(3.0, -0.75)*Dp; }

double virtualCellVolume(double dx, double dy, double Dp) { return dx*dy*virtualDepth(Dp); }

void ParticleCellWeights::deposit(const std::vector<double>& value, std::vector<double>& cellValue) const
{
    for (std::size_t p = 0; p + 1 < start.size(); ++p)
        for (std::size_t k = start[p]; k < start[p + 1]; ++k)
            cellValue[cell[k]] += fraction[k]*value[p];
}

void particleVolumePerCell(const ParticleCellWeights& w, const std::vector<double>& radius,
                           int nCells, std::vector<double>& volume)
{
    if (radius.size() != w.nParticles())
        throw Error("particleVolumePerCell: " + std::to_string(radius.size()) + " radii for "
                    + std::to_string(w.nParticles()) + " particles");
    volume.assign(nCells, 0.0);
    for (std::size_t p = 0; p < radius.size(); ++p)
    {
        const double Vp = sphereVolumeOfRadius(radius[p]);
        for (std::size_t k = w.start[p]; k < w.start[p + 1]; ++k) volume[w.cell[k]] += w.fraction[k]*Vp;
    }
}

namespace {

// Overlaps of one particle with the cells it touches: cell ranges per direction, cell edges
// relative to the centre (outermost ones at -R and R, interior ones clamped to [-R, R]),
// the primitive at every edge corner, then nested differences over each cell's corners.
// The primitive's pieces that depend on one edge (2-D: g; 3-D: quarter caps) or on two
// (3-D: two-plane corners) are computed once per edge or edge pair, not per corner; the
// values are those of circlePrimitive and spherePrimitive (same terms, same order).
template<int D>
class OverlapKernel
{
public:
    explicit OverlapKernel(const FluidGrid<D>& g) : g_(g) {}

    template<class Emit>
    void particle(const std::array<double, D>& x, double R, Emit&& emit)
    {
        const double full = D == 2 ? diskAreaOfRadius(R) : sphereVolumeOfRadius(R);
        std::array<int, D> i0{}, m{};
        bool single = true;
        for (int d = 0; d < D; ++d)
        {
            int a = g_.rawCell(d, x[d] - R), b = g_.rawCell(d, x[d] + R);
            if (!g_.periodic[d]) { a = g_.fold(d, a); b = g_.fold(d, b); }
            i0[d] = a;
            m[d] = b - a + 1;
            single = single && m[d] == 1;
        }
        if (single)
        {
            std::array<int, D> c{};
            for (int d = 0; d < D; ++d) c[d] = g_.fold(d, i0[d]);
            emit(g_.index(c), full, 1.0);
            return;
        }
        if (fastPath(x, R, i0, m, emit)) return;
        for (int d = 0; d < D; ++d)
        {
            auto& e = edge_[d];
            e.resize(m[d] + 1);
            e[0] = -R;
            for (int k = 1; k < m[d]; ++k) e[k] = clampR(g_.lo[d] + (i0[d] + k)*g_.h[d] - x[d], R);
            e[m[d]] = R;
            auto& one = single_[d];      // per-edge term at |e| (outer edges: none)
            one.resize(m[d] + 1);
            for (int k = 1; k < m[d]; ++k)
                one[k] = D == 2 ? halfChordIntegral(std::abs(e[k]), R) : quarterCap(std::abs(e[k]), R);
        }
        const double invFull = 1.0/full;
        if constexpr (D == 2) circle(R, i0, m, invFull, emit);
        else sphere(R, i0, m, invFull, emit);
    }

private:
    // Interior cell edge k of direction d relative to the centre, clamped to [-R, R].
    double edge(int d, int i, double x, double R) const { return clampR(g_.lo[d] + i*g_.h[d] - x, R); }
    int cellIndex(const std::array<int, D>& i0, const std::array<int, D>& k) const
    {
        std::array<int, D> c{};
        for (int d = 0; d < D; ++d) c[d] = g_.fold(d, i0[d] + k[d]);
        return g_.index(c);
    }
    template<class Emit>
    void emitPositive(const std::array<int, D>& i0, const std::array<int, D>& k, double v, double invFull, Emit& emit) const
    {
        if (v > 0) emit(cellIndex(i0, k), v, v*invFull);
    }

    // The common cases written out: a disk cut by one grid line or by two (a corner), a
    // sphere cut by one grid plane. Same table values and the same nested differences as
    // the general code below, so the same results; fewer branches.
    template<class Emit>
    bool fastPath(const std::array<double, D>& x, double R, const std::array<int, D>& i0,
                  const std::array<int, D>& m, Emit& emit) const
    {
        if constexpr (D == 2)
        {
            if (m[0] > 2 || m[1] > 2) return false;
            const double q = 0.25*M_PI*R*R, invFull = 1.0/diskAreaOfRadius(R);
            if (m[1] == 1 || m[0] == 1)
            {
                const int d = m[0] == 2 ? 0 : 1;
                const double gs = halfChordIntegral(edge(d, i0[d] + 1, x[d], R), R);   // primitive at (e, R)
                std::array<int, 2> k{};
                emitPositive(i0, k, (gs + q) - (-gs - q), invFull, emit);
                k[d] = 1;
                emitPositive(i0, k, (q - gs) - (-q + gs), invFull, emit);
                return true;
            }
            const double ex = edge(0, i0[0] + 1, x[0], R), ey = edge(1, i0[1] + 1, x[1], R);
            const double gx = halfChordIntegral(ex, R), gy = halfChordIntegral(ey, R);   // odd in e
            const double ax = std::abs(ex), ay = std::abs(ey);
            // Primitive at the corner (ex, ey); an edge clamped to +-R (round-off) acts as an outer one.
            const double s = signOf(ex)*signOf(ey);
            const double sc = ax >= R ? (ay >= R ? s*q : s*std::abs(gy))
                            : ay >= R ? s*std::abs(gx)
                            : s*circlePrimitive0(ax, ay, std::abs(gx), std::abs(gy), R);
            emitPositive(i0, {0, 0}, (sc + gy) - (-gx - q), invFull, emit);
            emitPositive(i0, {1, 0}, (gy - sc) - (-q + gx), invFull, emit);
            emitPositive(i0, {0, 1}, (gx + q) - (sc + gy), invFull, emit);
            emitPositive(i0, {1, 1}, (q - gx) - (gy - sc), invFull, emit);
            return true;
        }
        else
        {
            int d = -1;
            for (int k = 0; k < 3; ++k)
            {
                if (m[k] == 1) continue;
                if (m[k] > 2 || d >= 0) return false;
                d = k;
            }
            if (d < 0) return false;
            const double q3 = M_PI*R*R*R/6.0, invFull = 1.0/sphereVolumeOfRadius(R);
            const double e = edge(d, i0[d] + 1, x[d], R), ae = std::abs(e);
            const double ps = signOf(e)*(ae < R ? q3 - quarterCap(ae, R) : q3);       // primitive at (e, R, R)
            std::array<int, 3> k{};
            emitPositive(i0, k, 4.0*ps - (-4.0*q3), invFull, emit);
            k[d] = 1;
            emitPositive(i0, k, 4.0*q3 - 4.0*ps, invFull, emit);
            return true;
        }
    }

    template<class Emit>
    void circle(double R, const std::array<int, 2>& i0, const std::array<int, 2>& m, double invFull, Emit& emit)
    {
        const double q = 0.25*M_PI*R*R;
        const int ny = m[1] + 1;
        prim_.resize(static_cast<std::size_t>(m[0] + 1)*ny);
        for (int a = 0; a <= m[0]; ++a)
        {
            const double ex = edge_[0][a], ax = std::abs(ex);
            const bool xIn = a > 0 && a < m[0] && ax < R;
            for (int b = 0; b <= m[1]; ++b)
            {
                const double ey = edge_[1][b], ay = std::abs(ey);
                const bool yIn = b > 0 && b < m[1] && ay < R;
                const double sign = signOf(ex)*signOf(ey);
                double v;
                if (!xIn && !yIn) v = q;
                else if (!yIn) v = single_[0][a];
                else if (!xIn) v = single_[1][b];
                else v = circlePrimitive0(ax, ay, single_[0][a], single_[1][b], R);
                prim_[a*ny + b] = sign*v;
            }
        }
        for (int a = 0; a < m[0]; ++a)
            for (int b = 0; b < m[1]; ++b)
            {
                const double* p0 = &prim_[a*ny + b];
                const double* p1 = p0 + ny;
                const double area = (p1[1] - p0[1]) - (p1[0] - p0[0]);
                if (area > 0)
                    emit(g_.index({g_.fold(0, i0[0] + a), g_.fold(1, i0[1] + b)}), area, area*invFull);
            }
    }

    // Two-plane corner volumes C(|e_d1|, |e_d2|, 0) for all interior edge pairs of directions d1, d2.
    void pairs(int d1, int d2, double R, std::vector<double>& out) const
    {
        const int n2 = static_cast<int>(edge_[d2].size());
        out.resize(edge_[d1].size()*n2);
        for (int k = 1; k + 1 < static_cast<int>(edge_[d1].size()); ++k)
            for (int l = 1; l + 1 < n2; ++l)
                out[k*n2 + l] = sphereCornerVolume(std::abs(edge_[d1][k]), std::abs(edge_[d2][l]), 0, R);
    }

    template<class Emit>
    void sphere(double R, const std::array<int, 3>& i0, const std::array<int, 3>& m, double invFull, Emit& emit)
    {
        const double q3 = M_PI*R*R*R/6.0;
        const int nz = m[2] + 1, nyz = (m[1] + 1)*nz;
        pairs(0, 1, R, pxy_);
        pairs(0, 2, R, pxz_);
        pairs(1, 2, R, pyz_);
        prim_.resize(static_cast<std::size_t>(m[0] + 1)*nyz);
        for (int a = 0; a <= m[0]; ++a)
        {
            const double ex = edge_[0][a], ax = std::abs(ex);
            const bool xIn = a > 0 && a < m[0] && ax < R;
            for (int b = 0; b <= m[1]; ++b)
            {
                const double ey = edge_[1][b], ay = std::abs(ey);
                const bool yIn = b > 0 && b < m[1] && ay < R;
                for (int c = 0; c <= m[2]; ++c)
                {
                    const double ez = edge_[2][c], az = std::abs(ez);
                    const bool zIn = c > 0 && c < m[2] && az < R;
                    // q3 - Cx - Cy - Cz + Cxy + Cxz + Cyz - Cxyz; terms at an outer edge vanish.
                    double v = q3;
                    if (xIn) v -= single_[0][a];
                    if (yIn) v -= single_[1][b];
                    if (zIn) v -= single_[2][c];
                    if (xIn && yIn) v += pxy_[a*(m[1] + 1) + b];
                    if (xIn && zIn) v += pxz_[a*nz + c];
                    if (yIn && zIn) v += pyz_[b*nz + c];
                    if (xIn && yIn && zIn) v -= sphereCornerVolume(ax, ay, az, R);
                    prim_[a*nyz + b*nz + c] = signOf(ex)*signOf(ey)*signOf(ez)*v;
                }
            }
        }
        for (int a = 0; a < m[0]; ++a)
            for (int b = 0; b < m[1]; ++b)
                for (int c = 0; c < m[2]; ++c)
                {
                    const double* p00 = &prim_[a*nyz + b*nz + c];
                    const double* p01 = p00 + nz;
                    const double* p10 = p00 + nyz;
                    const double* p11 = p10 + nz;
                    const double vol = ((p11[1] - p11[0]) - (p10[1] - p10[0]))
                                     - ((p01[1] - p01[0]) - (p00[1] - p00[0]));
                    if (vol > 0)
                        emit(g_.index({g_.fold(0, i0[0] + a), g_.fold(1, i0[1] + b), g_.fold(2, i0[2] + c)}),
                             vol, vol*invFull);
                }
    }

    const FluidGrid<D>& g_;
    std::array<std::vector<double>, D> edge_, single_;
    std::vector<double> prim_, pxy_, pxz_, pyz_;
};

template<int D, class Position>
void voidFractionImpl(const FluidGrid<D>& g, std::size_t nP, Position&& position,
                      const std::vector<double>& radius, VoidFractionField& out)
{
    const int nC = g.nCells();
    out.solids.assign(nC, 0.0);
    auto& w = out.weights;
    w.clear();
    w.start.reserve(nP + 1);
    OverlapKernel<D> kernel(g);
    for (std::size_t p = 0; p < nP; ++p)
    {
        std::array<double, D> x{};
        for (int d = 0; d < D; ++d) x[d] = position(d, p);
        kernel.particle(x, radius[p], [&](int cell, double measure, double fraction)
        {
            out.solids[cell] += measure;
            w.cell.push_back(cell);
            w.fraction.push_back(fraction);
        });
        w.start.push_back(w.cell.size());
    }
    out.solidsFraction.resize(nC);
    out.eps.resize(nC);
    const double inv = 1.0/g.cellMeasure();
    for (int c = 0; c < nC; ++c)
    {
        const double phi = out.solids[c]*inv;
        out.solidsFraction[c] = phi;
        if constexpr (D == 2) out.eps[c] = voidFraction3DFrom2D(1.0 - phi);
        else out.eps[c] = 1.0 - (phi > 1 ? 1.0 : phi);
    }
}

} // namespace

template<int D>
void computeVoidFraction(const FluidGrid<D>& grid, const typename FluidGrid<D>::Coordinates& r,
                         const std::vector<double>& radius, VoidFractionField& out)
{
    for (int d = 0; d < D; ++d)
        if (r[d].size() != radius.size())
            throw Error("computeVoidFraction: " + std::to_string(r[d].size()) + " coordinates for "
                        + std::to_string(radius.size()) + " radii");
    voidFractionImpl<D>(grid, radius.size(), [&](int d, std::size_t i) { return r[d][i]; }, radius, out);
}

template<int D>
void computeVoidFractionAt(const FluidGrid<D>& grid, const ParticleStore<D>& p, double T, VoidFractionField& out)
{
    voidFractionImpl<D>(grid, p.size(), [&](int d, std::size_t i) { return p.positionAt(d, i, T); },
                        p.radius, out);
}

template void computeVoidFraction<2>(const FluidGrid<2>&, const std::array<std::vector<double>, 2>&,
                                     const std::vector<double>&, VoidFractionField&);
template void computeVoidFraction<3>(const FluidGrid<3>&, const std::array<std::vector<double>, 3>&,
                                     const std::vector<double>&, VoidFractionField&);
template void computeVoidFractionAt<2>(const FluidGrid<2>&, const ParticleStore<2>&, double, VoidFractionField&);
template void computeVoidFractionAt<3>(const FluidGrid<3>&, const ParticleStore<3>&, double, VoidFractionField&);

} // namespace dpm
