// Error type of dpmLib: every failure is an exception carrying a message for the user.
#pragma once
#include <stdexcept>
#include <string>

namespace dpm {

//- Raised on impossible input or an invalid particle state (overlap, collapse).
//  The message names what failed and the setting to change.
class Error : public std::runtime_error
{
public:
    explicit Error(const std::string& message) : std::runtime_error(message) {}
};

} // namespace dpm
