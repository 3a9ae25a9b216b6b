// Run summary as a flat JSON object, written atomically (never half-written).
#pragma once
#include <string>
#include <utility>
#include <vector>

namespace dpm {

//- Ordered name/value pairs; values are numbers or strings.
class Summary
{
public:
    void add(const std::string& name, double value);
    void add(const std::string& name, long long value);
    void add(const std::string& name, const std::string& value);
    std::string json() const;
    //- Write to a temporary file next to `path`, then rename over it.
    void write(const std::string& path) const;

private:
    std::vector<std::pair<std::string, std::string>> entries_;
};

} // namespace dpm
