// Particle output: HDF5 snapshots read back exactly, the XDMF index of a series, errors.
#include "dpm/core/error.hpp"
#include "dpm/io/particleOutput.hpp"

#include <hdf5.h>
#include <gtest/gtest.h>

#include <fstream>
#include <iterator>
#include <regex>
#include <unistd.h>

using namespace dpm;
namespace fs = std::filesystem;

namespace {

//- A fresh directory per test, removed afterwards.
class ParticleOutput : public ::testing::Test
{
protected:
    void SetUp() override
    {
        dir = fs::temp_directory_path()/("particleOutputTest_" + std::to_string(getpid()) + "_"
              + ::testing::UnitTest::GetInstance()->current_test_info()->name());
        fs::remove_all(dir);
        fs::create_directories(dir);
    }
    void TearDown() override { fs::remove_all(dir); }
    fs::path dir;
};

template<class T>
struct Table
{
    std::vector<hsize_t> dims;
    std::vector<T> values;
};

//- Dataset `name` of an HDF5 file, with a check of its stored type (class and size).
template<class T>
Table<T> readDataset(const fs::path& file, const char* name, hid_t memType, H5T_class_t typeClass)
{
    const hid_t f = H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
    const hid_t set = H5Dopen2(f, name, H5P_DEFAULT);
    const hid_t space = H5Dget_space(set);
    const hid_t type = H5Dget_type(set);
    EXPECT_EQ(H5Tget_class(type), typeClass) << name;
    EXPECT_EQ(H5Tget_size(type), sizeof(T)) << name;
    Table<T> t;
    t.dims.resize(H5Sget_simple_extent_ndims(space));
    H5Sget_simple_extent_dims(space, t.dims.data(), nullptr);
    t.values.resize(H5Sget_simple_extent_npoints(space));
    EXPECT_GE(H5Dread(set, memType, H5S_ALL, H5S_ALL, H5P_DEFAULT, t.values.data()), 0) << name;
    H5Tclose(type);
    H5Sclose(space);
    H5Dclose(set);
    H5Fclose(f);
    return t;
}

Table<double> readDoubles(const fs::path& file, const char* name)
{
    return readDataset<double>(file, name, H5T_NATIVE_DOUBLE, H5T_FLOAT);
}

double readTime(const fs::path& file)
{
    double time = -1;
    const hid_t f = H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
    const hid_t a = H5Aopen_by_name(f, "/", "time", H5P_DEFAULT, H5P_DEFAULT);
    EXPECT_GE(H5Aread(a, H5T_NATIVE_DOUBLE, &time), 0);
    H5Aclose(a);
    H5Fclose(f);
    return time;
}

//- What the file must hold: ids, N x 3 rows and radii.
struct Expected
{
    std::vector<std::int64_t> id;
    std::vector<double> position, velocity, spin, radius;
};

void expectFile(const fs::path& file, const Expected& e, double time)
{
    const hsize_t n = e.id.size();
    const auto id = readDataset<std::int64_t>(file, "id", H5T_NATIVE_INT64, H5T_INTEGER);
    EXPECT_EQ(id.dims, std::vector<hsize_t>{n});
    EXPECT_EQ(id.values, e.id);
    // one vertex per Polyvertex cell, in storage order (what ParaView's Xdmf3 readers read)
    const auto conn = readDataset<std::int64_t>(file, "connectivity", H5T_NATIVE_INT64, H5T_INTEGER);
    EXPECT_EQ(conn.dims, std::vector<hsize_t>{n});
    for (hsize_t i = 0; i < conn.values.size(); ++i) EXPECT_EQ(conn.values[i], static_cast<std::int64_t>(i));
    const std::pair<const char*, const std::vector<double>*> rows[] = {
        {"position", &e.position}, {"velocity", &e.velocity}, {"angularVelocity", &e.spin}};
    for (const auto& [name, values] : rows)
    {
        const auto t = readDoubles(file, name);
        EXPECT_EQ(t.dims, (std::vector<hsize_t>{n, 3})) << name;
        EXPECT_EQ(t.values, *values) << name;
    }
    const auto radius = readDoubles(file, "radius");
    EXPECT_EQ(radius.dims, std::vector<hsize_t>{n});
    EXPECT_EQ(radius.values, e.radius);
    EXPECT_EQ(readTime(file), time);
    EXPECT_FALSE(fs::exists(file.string() + ".tmp"));
}

std::string readText(const fs::path& file)
{
    std::ifstream in(file);
    return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

std::vector<std::string> allMatches(const std::string& text, const std::string& pattern)
{
    std::vector<std::string> m;
    const std::regex re(pattern);
    for (auto i = std::sregex_iterator(text.begin(), text.end(), re); i != std::sregex_iterator(); ++i)
        m.push_back((*i)[1].str());
    return m;
}

ParticleStore<3> twoSpheres()
{
    ParticleStore<3> p;
    p.add({0.1, 0.2, 0.3}, {1.5, -2.5, 0.125}, 1e-3, 2500, 0);
    p.add({0.4, 0.5, 0.6}, {-0.1, 0.2, -0.3}, 2e-3, 2500, 0);
    p.id = {11, 1234567890123};
    return p;
}

} // namespace

// Disks: z = planeZ (default 0), the spin about z in the third column, positions moved to
// the output time.
TEST_F(ParticleOutput, DisksReadBackExactly)
{
    ParticleStore<2> p;
    p.enableRotation(true);
    p.add({0.1, 0.2}, {1.5, -2.5}, 1e-3, 2500, 0, 0.5);
    p.add({0.375, 0.5}, {-0.75, 1.5}, 2e-3, 2500, 0, 0.25); // lazy: valid at 0.25, not 0.5
    p.omega[0] = {3.5, -40.0};
    p.id = {7, 42};
    const double time = 0.5;
    writeParticlesHDF5((dir/"disks.h5").string(), p, time);

    Expected e;
    e.id = {7, 42};
    e.position = {0.1, 0.2, 0, 0.1875, 0.875, 0};         // moved by v (0.5 - 0.25), exact
    e.velocity = {1.5, -2.5, 0, -0.75, 1.5, 0};
    e.spin = {0, 0, 3.5, 0, 0, -40.0};
    e.radius = {1e-3, 2e-3};
    expectFile(dir/"disks.h5", e, time);

    // in hardSphereFoam's slab the disks lie in its mid-plane: z exactly as given
    writeParticlesHDF5((dir/"midPlane.h5").string(), p, time, 0.004745);
    e.position[2] = e.position[5] = 0.004745;
    expectFile(dir/"midPlane.h5", e, time);
}

TEST_F(ParticleOutput, SpheresReadBackExactly)
{
    ParticleStore<3> p = twoSpheres();
    p.enableRotation(true);
    p.omega = {{{1.0, -4.0}, {2.0, 5.0}, {3.0, -6.0}}};
    writeParticlesHDF5((dir/"spheres.h5").string(), p, 0.0);

    Expected e;
    e.id = {11, 1234567890123};
    e.position = {0.1, 0.2, 0.3, 0.4, 0.5, 0.6};
    e.velocity = {1.5, -2.5, 0.125, -0.1, 0.2, -0.3};
    e.spin = {1.0, 2.0, 3.0, -4.0, 5.0, -6.0};
    e.radius = {1e-3, 2e-3};
    expectFile(dir/"spheres.h5", e, 0.0);
}

TEST_F(ParticleOutput, NoRotationWritesZeroSpin)
{
    writeParticlesHDF5((dir/"smooth.h5").string(), twoSpheres(), 0.0);
    EXPECT_EQ(readDoubles(dir/"smooth.h5", "angularVelocity").values, std::vector<double>(6, 0.0));
}

// Three snapshots: three grids with their times and relative file names; a restart
// (append) continues the numbering; other files in the directory are left alone.
TEST_F(ParticleOutput, SeriesListsEverySnapshot)
{
    std::ofstream(dir/"notes.txt") << "keep me";
    const std::vector<double> times = {0.0, 0.1, 0.25};
    {
        ParticleSeries series(dir/"particles");
        for (double t : times) series.write(twoSpheres(), t);
        EXPECT_EQ(series.times(), times);
    }
    const fs::path out = dir/"particles";
    const std::string xdmf = readText(out/"particles.xdmf");
    EXPECT_EQ(allMatches(xdmf, "<Time Value=\"([^\"]*)\"/>"), (std::vector<std::string>{"0", "0.1", "0.25"}));
    EXPECT_EQ(allMatches(xdmf, ">([^<>]*):/position<"),
              (std::vector<std::string>{"particles_000000.h5", "particles_000001.h5", "particles_000002.h5"}));
    EXPECT_EQ(allMatches(xdmf, "TopologyType=\"(Polyvertex)\"").size(), 3u);
    // each topology lists its vertices (without, the Xdmf3 readers show 0 cells)
    EXPECT_EQ(allMatches(xdmf, "<Topology[^>]*>\\s*<DataItem Dimensions=\"2\" NumberType=\"Int\"[^>]*>"
                               "particles_00000[0-2].h5:/(connectivity)</DataItem>\\s*</Topology>").size(), 3u);
    EXPECT_EQ(allMatches(xdmf, "Dimensions=\"(2 3)\"").size(), 3u*3u);   // position, velocity, spin
    EXPECT_EQ(xdmf.find(dir.string()), std::string::npos);             // relative paths only
    for (std::size_t k = 0; k < 3; ++k) EXPECT_EQ(readTime(out/ParticleSeries::snapshotName(k)), times[k]);

    ParticleSeries restarted(out, true);
    EXPECT_EQ(restarted.times(), times);
    restarted.write(twoSpheres(), 0.5);
    EXPECT_EQ(allMatches(readText(out/"particles.xdmf"), "<Time Value=\"([^\"]*)\"/>").size(), 4u);
    EXPECT_EQ(readTime(out/"particles_000003.h5"), 0.5);
    EXPECT_EQ(readText(dir/"notes.txt"), "keep me");
}

TEST_F(ParticleOutput, UnwritablePlacesThrow)
{
    std::ofstream(dir/"blocker") << "a file, not a directory";
    const fs::path bad = dir/"blocker"/"particles";
    try
    {
        ParticleSeries series(bad);
        FAIL() << "no error for " << bad;
    }
    catch (const Error& e)
    {
        EXPECT_NE(std::string(e.what()).find(bad.string()), std::string::npos) << e.what();
    }
    const std::string file = (dir/"missing"/"p.h5").string();
    try
    {
        writeParticlesHDF5(file, twoSpheres(), 0.0);
        FAIL() << "no error for " << file;
    }
    catch (const Error& e)
    {
        EXPECT_NE(std::string(e.what()).find(file), std::string::npos) << e.what();
        std::printf("error message: %s\n", e.what());
    }
}
