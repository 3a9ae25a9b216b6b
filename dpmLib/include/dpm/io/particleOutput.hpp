// Particle output for ParaView: one HDF5 file per snapshot and an XDMF time series of them.
#pragma once
#include "dpm/core/particles.hpp"

#include <cstddef>
#include <filesystem>
#include <limits>
#include <string>
#include <vector>

namespace dpm {

//- Write the particles at `time` to the HDF5 file `file`: datasets /id (int64, N),
//  /connectivity (int64, 0 ... N - 1: one vertex per cell), /position, /velocity,
//  /angularVelocity (double, N x 3; z = planeZ in 2-D, where the
//  spin about z goes to the third column; zeros without rotation) and /radius (N),
//  and the double attribute `time` on the root group. Positions are taken at `time`
//  (lazy moves applied). Written to file + ".tmp", then renamed, so a reader never
//  sees half a file. Throws dpm::Error naming the file on any failure.
template<int D>
void writeParticlesHDF5(const std::string& file, const ParticleStore<D>& p, double time, double planeZ = 0.0);

//- A time series of particle snapshots in one directory: particles_<k>.h5 (k = 000000,
//  000001, ...) and particles.xdmf (XDMF 2, read by ParaView's Xdmf readers), a temporal
//  collection of Polyvertex grids (with their connectivity, which the Xdmf3 readers need)
//  with the attributes id, velocity, angularVelocity and radius. Paths in the XDMF file
//  are relative to the directory, so it can be moved. 2-D particles lie at z = planeZ
//  (hardSphereFoam: the mid-plane of the one-cell-thick slab).
class ParticleSeries
{
public:
    //- Create `dir` if missing. With `append`, continue the series of an existing
    //  particles.xdmf (restart): its entries are kept and k goes on after them.
    //  Without, the series starts at k = 0; no file is deleted.
    //  With append, entries later than `keepUpTo` are dropped (a restart from an earlier
    //  write time overwrites them).
    explicit ParticleSeries(const std::filesystem::path& dir, bool append = false,
                            double keepUpTo = std::numeric_limits<double>::infinity(),
                            double planeZ = 0.0);

    //- Write the next snapshot and rewrite particles.xdmf listing every snapshot so far.
    template<int D>
    void write(const ParticleStore<D>& p, double time);

    const std::filesystem::path& directory() const { return dir_; }
    //- Times of the snapshots listed, in order.
    std::vector<double> times() const;
    //- File name (no directory) of snapshot k: particles_<k>.h5.
    static std::string snapshotName(std::size_t k);

private:
    struct Entry { double time; std::size_t nParticles; };

    void readIndex();
    void writeIndex() const;

    std::filesystem::path dir_;
    double planeZ_;
    std::vector<Entry> entries_;
};

} // namespace dpm
