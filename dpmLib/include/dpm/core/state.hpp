// Restart state as named arrays: what a model, a diagnostic or a coupling saves and restores.
#pragma once
#include <cstdint>
#include <map>
#include <string>
#include <utility>
#include <vector>

namespace dpm {

//- Receives named arrays (one name per saved value or array); io/stateFile.hpp
//  writes them to an HDF5 file, tests may keep them in memory.
class StateSink
{
public:
    virtual ~StateSink() = default;
    virtual void put(const std::string& name, const std::vector<double>& values) = 0;
    void put(const std::string& name, double value) { put(name, std::vector<double>{value}); }
    virtual void putInts(const std::string& name, const std::vector<std::int64_t>& values) = 0;
};

//- Gives back the arrays of a StateSink; a missing name is a dpm::Error naming it
//  and where the state comes from.
class StateSource
{
public:
    virtual ~StateSource() = default;
    virtual bool has(const std::string& name) const = 0;
    virtual std::vector<double> get(const std::string& name) const = 0;
    virtual std::vector<std::int64_t> ints(const std::string& name) const = 0;
    //- Where the state comes from (a file name), for messages.
    virtual const std::string& path() const = 0;
    //- A one-value entry; a dpm::Error if it holds another number of values.
    double scalar(const std::string& name) const;
};

//- Named arrays in memory: a restart without files (tests), or the entries a state file
//  of an older format version is translated into (io/stateFile.hpp).
class MemoryState final : public StateSink, public StateSource
{
public:
    explicit MemoryState(std::string where = "memory") : where_(std::move(where)) {}
    using StateSink::put;
    void put(const std::string& name, const std::vector<double>& values) override { reals_[name] = values; }
    void putInts(const std::string& name, const std::vector<std::int64_t>& values) override { ints_[name] = values; }
    bool has(const std::string& name) const override { return reals_.count(name) || ints_.count(name); }
    std::vector<double> get(const std::string& name) const override;
    std::vector<std::int64_t> ints(const std::string& name) const override;
    const std::string& path() const override { return where_; }

private:
    std::string where_;
    std::map<std::string, std::vector<double>> reals_;
    std::map<std::string, std::vector<std::int64_t>> ints_;
};

//- Entries, a list of (name, pointer to a double): each saved as prefix + name.
template<class Entries>
void putScalars(StateSink& w, const std::string& prefix, const Entries& entries)
{
    for (const auto& [name, value] : entries) w.put(prefix + name, *value);
}

//- The inverse of putScalars; a missing entry is a dpm::Error naming it.
template<class Entries>
void getScalars(const StateSource& r, const std::string& prefix, const Entries& entries)
{
    for (const auto& [name, value] : entries) *value = r.scalar(prefix + name);
}

} // namespace dpm
