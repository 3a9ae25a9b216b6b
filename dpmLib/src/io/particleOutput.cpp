// Particle output: HDF5 snapshots (HDF5 C API) and the XDMF index of a series of them.
#include "dpm/io/particleOutput.hpp"
#include "dpm/core/error.hpp"
#include "hdf5Support.hpp"

#include <hdf5.h>

#include <charconv>
#include <cstdio>
#include <fstream>
#include "dpm/io/fileWrite.hpp"
#include <iterator>
#include <regex>
#include <sstream>
#include <system_error>
#include <utility>

namespace dpm {
namespace {

namespace fs = std::filesystem;
using namespace hdf5;

//- `status` unless it is negative (HDF5's failure), then a dpm::Error naming the file.
template<class T>
T checked(T status, const std::string& file, const std::string& what)
{
    if (status < 0) throw Error("cannot write particle file " + file + ": " + what + hdf5Reason());
    return status;
}


//- File (little endian, portable) and memory types of the values written.
std::pair<hid_t, hid_t> hdf5Types(const double*) { return {H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE}; }
std::pair<hid_t, hid_t> hdf5Types(const std::int64_t*) { return {H5T_STD_I64LE, H5T_NATIVE_INT64}; }

//- Dataset /name of N = data.size()/columns rows (a 1-D dataset when columns == 1).
template<class T>
void writeDataset(hid_t h5, const std::string& name, const std::vector<T>& data,
                  hsize_t columns, const std::string& file)
{
    const hsize_t dims[2] = {data.size()/columns, columns};
    const auto [fileType, memType] = hdf5Types(data.data());
    const std::string what = "dataset /" + name;
    Handle space(checked(H5Screate_simple(columns == 1 ? 1 : 2, dims, nullptr), file, what), H5Sclose);
    Handle set(checked(H5Dcreate2(h5, name.c_str(), fileType, space.get(),
                                  H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), file, what), H5Dclose);
    checked(H5Dwrite(set.get(), memType, H5S_ALL, H5S_ALL, H5P_DEFAULT, data.data()), file, what);
    checked(set.close(), file, what);
}

void writeTimeAttribute(hid_t h5, double time, const std::string& file)
{
    const std::string what = "attribute time";
    Handle space(checked(H5Screate(H5S_SCALAR), file, what), H5Sclose);
    Handle attr(checked(H5Acreate_by_name(h5, "/", "time", H5T_IEEE_F64LE, space.get(),
                                          H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), file, what), H5Aclose);
    checked(H5Awrite(attr.get(), H5T_NATIVE_DOUBLE, &time), file, what);
    checked(attr.close(), file, what);
}

//- N x 3 row-major table of component(c, i), c = 0, 1, 2.
template<class F>
std::vector<double> threeColumns(std::size_t n, F component)
{
    std::vector<double> a(3*n);
    for (std::size_t i = 0; i < n; ++i)
        for (int c = 0; c < 3; ++c) a[3*i + c] = component(c, i);
    return a;
}

//- Component c (x, y, z) of particle i's angular velocity: disks spin about z.
template<int D>
double spin(const ParticleStore<D>& p, int c, std::size_t i)
{
    const int k = (D == 2 ? c - 2 : c);
    return p.rotating && k >= 0 && k < rotationComponents<D> ? p.omega[k][i] : 0.0;
}

//- 0, 1, ..., n - 1: the vertex of each Polyvertex cell (ParaView's Xdmf3 readers need it).
std::vector<std::int64_t> vertexList(std::size_t n)
{
    std::vector<std::int64_t> c(n);
    for (std::size_t i = 0; i < n; ++i) c[i] = static_cast<std::int64_t>(i);
    return c;
}

template<int D>
void writeSnapshot(const std::string& h5Name, const std::string& file, const ParticleStore<D>& p,
                   double time, double planeZ)
{
    const std::size_t n = p.size();
    Handle h5(checked(H5Fcreate(h5Name.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT),
                      file, "creating the file"), H5Fclose);
    writeDataset(h5.get(), "id", p.id, 1, file);
    writeDataset(h5.get(), "connectivity", vertexList(n), 1, file);
    writeDataset(h5.get(), "position", threeColumns(n, [&](int c, std::size_t i)
        { return c < D ? p.positionAt(c, i, time) : planeZ; }), 3, file);
    writeDataset(h5.get(), "velocity", threeColumns(n, [&](int c, std::size_t i)
        { return c < D ? p.v[c][i] : 0.0; }), 3, file);
    writeDataset(h5.get(), "angularVelocity", threeColumns(n, [&](int c, std::size_t i)
        { return spin(p, c, i); }), 3, file);
    writeDataset(h5.get(), "radius", p.radius, 1, file);
    writeTimeAttribute(h5.get(), time, file);
    checked(h5.close(), file, "closing");
}

//- Shortest text that reads back as the same double.
std::string formatDouble(double x)
{
    char buf[32];
    const auto r = std::to_chars(buf, buf + sizeof buf, x);
    return std::string(buf, r.ptr);
}

//- One XDMF DataItem pointing at dataset /name of an HDF5 file.
std::string dataItem(const std::string& h5, const char* name, std::size_t n, int columns, const char* numberType)
{
    const std::string dims = std::to_string(n) + (columns == 1 ? "" : " " + std::to_string(columns));
    return "<DataItem Dimensions=\"" + dims + "\" NumberType=\"" + numberType
         + "\" Precision=\"8\" Format=\"HDF\">" + h5 + ":/" + name + "</DataItem>";
}

struct XdmfAttribute { const char* name; const char* type; int columns; const char* numberType; };

constexpr XdmfAttribute xdmfAttributes[] = {
    {"id", "Scalar", 1, "Int"},
    {"velocity", "Vector", 3, "Float"},
    {"angularVelocity", "Vector", 3, "Float"},
    {"radius", "Scalar", 1, "Float"},
};

//- The Grid of one snapshot: particles as a Polyvertex topology of one point each.
void writeGrid(std::ostream& os, const std::string& h5, double time, std::size_t n)
{
    const std::string name = h5.substr(0, h5.rfind('.'));
    os << "      <Grid Name=\"" << name << "\" GridType=\"Uniform\">\n"
       << "        <Time Value=\"" << formatDouble(time) << "\"/>\n"
       << "        <Topology TopologyType=\"Polyvertex\" NumberOfElements=\"" << n
       << "\" NodesPerElement=\"1\">\n"
       << "          " << dataItem(h5, "connectivity", n, 1, "Int") << "\n"
       << "        </Topology>\n"
       << "        <Geometry GeometryType=\"XYZ\">\n"
       << "          " << dataItem(h5, "position", n, 3, "Float") << "\n"
       << "        </Geometry>\n";
    for (const XdmfAttribute& a : xdmfAttributes)
        os << "        <Attribute Name=\"" << a.name << "\" AttributeType=\"" << a.type
           << "\" Center=\"Node\">\n"
           << "          " << dataItem(h5, a.name, n, a.columns, a.numberType) << "\n"
           << "        </Attribute>\n";
    os << "      </Grid>\n";
}

//- Replace `file` by `text` via file + ".tmp" and a rename.
void writeTextAtomically(const fs::path& file, const std::string& text)
{
    writeFileAtomically(file.string(), text);
}

const char* const indexName = "particles.xdmf";

} // namespace

template<int D>
void writeParticlesHDF5(const std::string& file, const ParticleStore<D>& p, double time, double planeZ)
{
    const std::string tmp = file + ".tmp";
    const QuietHdf5 quiet;
    try
    {
        writeSnapshot(tmp, file, p, time, planeZ);
        renameOver(tmp, file);
    }
    catch (...)
    {
        std::error_code ec;
        fs::remove(tmp, ec);
        throw;
    }
}

ParticleSeries::ParticleSeries(const std::filesystem::path& dir, bool append, double keepUpTo, double planeZ)
    : dir_(dir), planeZ_(planeZ)
{
    std::error_code ec;
    fs::create_directories(dir_, ec);
    if (ec || !fs::is_directory(dir_, ec))
        throw Error("cannot create the particle output directory " + dir_.string()
                    + (ec ? ": " + ec.message() : ""));
    if (append && fs::exists(dir_/indexName)) readIndex();
    // the particle clock (start + steps x DT) may lie a rounding above the directory time
    while (!entries_.empty() && entries_.back().time > keepUpTo*(1 + 1e-12) + 1e-300) entries_.pop_back();
}

std::string ParticleSeries::snapshotName(std::size_t k)
{
    char buf[32];
    std::snprintf(buf, sizeof buf, "particles_%06zu.h5", k);
    return buf;
}

std::vector<double> ParticleSeries::times() const
{
    std::vector<double> t;
    for (const Entry& e : entries_) t.push_back(e.time);
    return t;
}

template<int D>
void ParticleSeries::write(const ParticleStore<D>& p, double time)
{
    writeParticlesHDF5((dir_/snapshotName(entries_.size())).string(), p, time, planeZ_);
    entries_.push_back({time, p.size()});
    writeIndex();
}

void ParticleSeries::writeIndex() const
{
    std::ostringstream os;
    os << "<?xml version=\"1.0\" ?>\n"
       << "<Xdmf Version=\"2.0\">\n"
       << "  <Domain>\n"
       << "    <Grid Name=\"particles\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
    for (std::size_t k = 0; k < entries_.size(); ++k)
        writeGrid(os, snapshotName(k), entries_[k].time, entries_[k].nParticles);
    os << "    </Grid>\n"
       << "  </Domain>\n"
       << "</Xdmf>\n";
    writeTextAtomically(dir_/indexName, os.str());
}

//- The entries of a particles.xdmf written by writeIndex: time and size of each grid.
void ParticleSeries::readIndex()
{
    const fs::path file = dir_/indexName;
    std::ifstream in(file);
    if (!in) throw Error("cannot read " + file.string());
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const std::regex grid("<Time Value=\"([^\"]+)\"/>\\s*<Topology TopologyType=\"Polyvertex\" "
                          "NumberOfElements=\"([0-9]+)\"");
    for (auto m = std::sregex_iterator(text.begin(), text.end(), grid); m != std::sregex_iterator(); ++m)
    {
        const std::string t = (*m)[1].str();
        Entry e{0.0, std::stoul((*m)[2].str())};
        const auto r = std::from_chars(t.data(), t.data() + t.size(), e.time);
        if (r.ec != std::errc() || r.ptr != t.data() + t.size())
            throw Error("cannot continue the particle series: bad time " + t + " in " + file.string());
        entries_.push_back(e);
    }
    const std::string gridTag = "<Grid Name=\"particles_";
    std::size_t grids = 0;
    for (auto pos = text.find(gridTag); pos != std::string::npos; pos = text.find(gridTag, pos + 1)) ++grids;
    if (grids != entries_.size())
        throw Error("cannot continue the particle series: " + file.string()
                    + " was not written by ParticleSeries");
}

template void writeParticlesHDF5<2>(const std::string&, const ParticleStore<2>&, double, double);
template void writeParticlesHDF5<3>(const std::string&, const ParticleStore<3>&, double, double);
template void ParticleSeries::write<2>(const ParticleStore<2>&, double);
template void ParticleSeries::write<3>(const ParticleStore<3>&, double);

} // namespace dpm
