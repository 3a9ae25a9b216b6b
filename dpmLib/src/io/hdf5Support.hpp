// Small RAII helpers around the HDF5 C API shared by the HDF5 writers of dpmLib (private).
#pragma once
#include "dpm/core/error.hpp"

#include <hdf5.h>

#include <filesystem>
#include <string>
#include <system_error>

namespace dpm {
namespace hdf5 {

//- An HDF5 identifier closed when it goes out of scope; close() reports the status.
class Handle
{
public:
    using Closer = herr_t (*)(hid_t);
    Handle(hid_t id, Closer closer) : id_(id), closer_(closer) {}
    Handle(const Handle&) = delete;
    Handle& operator=(const Handle&) = delete;
    ~Handle() { if (id_ >= 0) closer_(id_); }
    hid_t get() const { return id_; }
    herr_t close() { const herr_t s = closer_(id_); id_ = -1; return s; }

private:
    hid_t id_;
    Closer closer_;
};

//- Turns off HDF5's printing of its error stack (errors become dpm::Error) while alive.
class QuietHdf5
{
public:
    QuietHdf5() { H5Eget_auto2(H5E_DEFAULT, &func_, &data_); H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr); }
    QuietHdf5(const QuietHdf5&) = delete;
    QuietHdf5& operator=(const QuietHdf5&) = delete;
    ~QuietHdf5() { H5Eset_auto2(H5E_DEFAULT, func_, data_); }

private:
    H5E_auto2_t func_ = nullptr;
    void* data_ = nullptr;
};

//- The innermost (most specific) message on HDF5's current error stack.
inline std::string hdf5Reason()
{
    std::string reason;
    auto innermost = [](unsigned n, const H5E_error2_t* e, void* out) -> herr_t
    {
        if (n == 0 && e->desc) *static_cast<std::string*>(out) = e->desc;
        return 0;
    };
    H5Ewalk2(H5E_DEFAULT, H5E_WALK_UPWARD, innermost, &reason);
    return reason.empty() ? "" : " (" + reason + ")";
}

//- Rename `from` to `to`, replacing `to` (atomic on one file system).
inline void renameOver(const std::filesystem::path& from, const std::filesystem::path& to)
{
    std::error_code ec;
    std::filesystem::rename(from, to, ec);
    if (ec) throw Error("cannot rename " + from.string() + " to " + to.string() + ": " + ec.message());
}

} // namespace hdf5
} // namespace dpm
