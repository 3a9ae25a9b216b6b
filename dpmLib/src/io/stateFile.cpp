// Restart state files: named arrays written and read with the HDF5 C API.
#include "dpm/io/stateFile.hpp"
#include "dpm/core/error.hpp"
#include "hdf5Support.hpp"
#include "stateVersion0.hpp"

#include <cstdio>

namespace dpm {

using namespace hdf5;

struct StateWriter::File { hid_t id = -1; };
struct StateReader::File { hid_t id = -1; };

namespace {

template<class T>
void writeArray(hid_t file, const std::string& name, const std::vector<T>& values, hid_t fileType,
                hid_t memType, const std::string& path)
{
    QuietHdf5 quiet;
    const hsize_t n = values.size();
    Handle space(H5Screate_simple(1, &n, nullptr), H5Sclose);
    Handle set(H5Dcreate2(file, name.c_str(), fileType, space.get(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
               H5Dclose);
    if (space.get() < 0 || set.get() < 0
        || (n > 0 && H5Dwrite(set.get(), memType, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data()) < 0))
        throw Error("cannot write " + name + " to state file " + path + hdf5Reason());
}

template<class T>
std::vector<T> readArray(hid_t file, const std::string& name, hid_t memType, const std::string& path)
{
    QuietHdf5 quiet;
    Handle set(H5Dopen2(file, name.c_str(), H5P_DEFAULT), H5Dclose);
    if (set.get() < 0) throw Error("state file " + path + " has no entry " + name);
    Handle space(H5Dget_space(set.get()), H5Sclose);
    const hssize_t n = H5Sget_simple_extent_npoints(space.get());
    std::vector<T> values(n > 0 ? static_cast<std::size_t>(n) : 0);
    if (n < 0 || (n > 0 && H5Dread(set.get(), memType, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data()) < 0))
        throw Error("cannot read " + name + " from state file " + path + hdf5Reason());
    return values;
}

} // namespace

StateWriter::StateWriter(std::string path) : path_(std::move(path)), file_(std::make_unique<File>())
{
    QuietHdf5 quiet;
    file_->id = H5Fcreate((path_ + ".tmp").c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
    if (file_->id < 0) throw Error("cannot create state file " + path_ + ".tmp" + hdf5Reason());
    putInts("format.version", {stateFormatVersion});
}

StateWriter::~StateWriter()
{
    if (file_->id >= 0)
    {
        H5Fclose(file_->id);
        std::remove((path_ + ".tmp").c_str());
    }
}

void StateWriter::put(const std::string& name, const std::vector<double>& values)
{
    writeArray(file_->id, name, values, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, path_);
}

void StateWriter::putInts(const std::string& name, const std::vector<std::int64_t>& values)
{
    writeArray(file_->id, name, values, H5T_STD_I64LE, H5T_NATIVE_INT64, path_);
}

void StateWriter::commit()
{
    const herr_t status = H5Fclose(file_->id);
    file_->id = -1;
    if (status < 0) throw Error("cannot close state file " + path_ + ".tmp");
    renameOver(path_ + ".tmp", path_);
}

StateReader::StateReader(std::string path) : path_(std::move(path)), file_(std::make_unique<File>())
{
    QuietHdf5 quiet;
    file_->id = H5Fopen(path_.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
    if (file_->id < 0) throw Error("cannot open state file " + path_ + hdf5Reason());
    if (inFile("format.version"))
    {
        const std::vector<std::int64_t> v = ints("format.version");
        if (v.size() != 1) throw Error("state file " + path_ + ": format.version is not a single value");
        version_ = v[0];
    }
    if (version_ > stateFormatVersion)
        throw Error("state file " + path_ + " has format version " + std::to_string(version_)
                    + "; this build reads versions 0 to " + std::to_string(stateFormatVersion)
                    + " (written by a newer hardSphereFoam)");
    if (version_ == 0) translateVersion0(*this, translated_, notes_);
}

StateReader::~StateReader() { if (file_->id >= 0) H5Fclose(file_->id); }

bool StateReader::inFile(const std::string& name) const
{
    QuietHdf5 quiet;
    return H5Lexists(file_->id, name.c_str(), H5P_DEFAULT) > 0;
}

bool StateReader::has(const std::string& name) const { return translated_.has(name) || inFile(name); }

std::vector<double> StateReader::get(const std::string& name) const
{
    if (translated_.has(name)) return translated_.get(name);
    return readArray<double>(file_->id, name, H5T_NATIVE_DOUBLE, path_);
}

std::vector<std::int64_t> StateReader::ints(const std::string& name) const
{
    if (translated_.has(name)) return translated_.ints(name);
    return readArray<std::int64_t>(file_->id, name, H5T_NATIVE_INT64, path_);
}

} // namespace dpm
