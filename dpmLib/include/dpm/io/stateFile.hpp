// Exact run state for restarts: named double and integer arrays in one HDF5 file.
#pragma once
#include "dpm/core/state.hpp"

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace dpm {

//- The format of the state files written now, saved as the entry format.version. 0: the
//  files written before the entry existed (they load: io/stateVersion0.cpp reads their
//  positional arrays by name); a file of a later version than this build reads is refused.
constexpr std::int64_t stateFormatVersion = 1;

//- Collects named arrays and writes them (bit-exact, little-endian IEEE doubles and
//  int64) to `path` + ".tmp", renamed to `path` on commit(): a restart file is never
//  half-written. Writes format.version (stateFormatVersion) first.
class StateWriter final : public StateSink
{
public:
    explicit StateWriter(std::string path);
    ~StateWriter();
    StateWriter(const StateWriter&) = delete;
    StateWriter& operator=(const StateWriter&) = delete;
    using StateSink::put;
    void put(const std::string& name, const std::vector<double>& values) override;
    void putInts(const std::string& name, const std::vector<std::int64_t>& values) override;
    void commit();

private:
    struct File;
    std::string path_;
    std::unique_ptr<File> file_;
};

//- Reads the arrays of a StateWriter's file; a missing name is a dpm::Error naming it.
//  A file of an older format version is read through its translation to the current
//  names (notes() says what the translation chose).
class StateReader final : public StateSource
{
public:
    explicit StateReader(std::string path);
    ~StateReader();
    StateReader(const StateReader&) = delete;
    StateReader& operator=(const StateReader&) = delete;
    bool has(const std::string& name) const override;
    std::vector<double> get(const std::string& name) const override;
    std::vector<std::int64_t> ints(const std::string& name) const override;
    const std::string& path() const override { return path_; }
    //- format.version of the file (0 for files written before it existed).
    std::int64_t formatVersion() const { return version_; }
    //- What reading an older format chose (for the log); empty for the current format.
    const std::vector<std::string>& notes() const { return notes_; }

private:
    bool inFile(const std::string& name) const;
    struct File;
    std::string path_;
    std::unique_ptr<File> file_;
    std::int64_t version_ = 0;
    MemoryState translated_;
    std::vector<std::string> notes_;
};

} // namespace dpm
