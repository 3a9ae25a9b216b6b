// Exact run state for restarts: named double and integer arrays in one HDF5 file.
#pragma once
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace dpm {

//- Collects named arrays and writes them (bit-exact, little-endian IEEE doubles and
//  int64) to `path` + ".tmp", renamed to `path` on commit(): a restart file is never
//  half-written.
class StateWriter
{
public:
    explicit StateWriter(std::string path);
    ~StateWriter();
    StateWriter(const StateWriter&) = delete;
    StateWriter& operator=(const StateWriter&) = delete;
    void put(const std::string& name, const std::vector<double>& values);
    void put(const std::string& name, double value) { put(name, std::vector<double>{value}); }
    void putInts(const std::string& name, const std::vector<std::int64_t>& values);
    void commit();

private:
    struct File;
    std::string path_;
    std::unique_ptr<File> file_;
};

//- Reads the arrays of a StateWriter's file; a missing name is a dpm::Error naming it.
class StateReader
{
public:
    explicit StateReader(std::string path);
    ~StateReader();
    StateReader(const StateReader&) = delete;
    StateReader& operator=(const StateReader&) = delete;
    bool has(const std::string& name) const;
    std::vector<double> get(const std::string& name) const;
    double scalar(const std::string& name) const;
    std::vector<std::int64_t> ints(const std::string& name) const;
    const std::string& path() const { return path_; }

private:
    struct File;
    std::string path_;
    std::unique_ptr<File> file_;
};

} // namespace dpm
