// Checked writes (POSIX): atomic replacement via .tmp + rename, and whole-record appends.
#include "dpm/io/fileWrite.hpp"
#include "dpm/core/error.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fcntl.h>
#include <unistd.h>
#include <utility>

namespace dpm {

namespace {

//- Write all of `text` to `fd`; false (errno set) on a failed or short write.
bool writeAll(int fd, const std::string& text)
{
    std::size_t done = 0;
    while (done < text.size())
    {
        const ssize_t n = ::write(fd, text.data() + done, text.size() - done);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0)
        {
            if (n == 0) errno = ENOSPC;
            return false;
        }
        done += static_cast<std::size_t>(n);
    }
    return true;
}

[[noreturn]] void fail(const std::string& what, const std::string& path, int err, const std::string& after)
{
    throw Error("cannot " + what + " " + path + ": " + std::strerror(err) + after);
}

//- Write `text` to `path`.tmp and rename it over `path`; returns the open descriptor of the
//  new file when `keepOpen` (for appending), else -1.
int replaceFile(const std::string& path, const std::string& text, bool keepOpen)
{
    const std::string tmp = path + ".tmp";
    const std::string kept = " (" + path + " is left as it was; no .tmp remains)";
    const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
    if (fd < 0) fail("create", tmp, errno, kept);
    if (!writeAll(fd, text) || ::fsync(fd) != 0)
    {
        const int err = errno;
        ::close(fd);
        ::unlink(tmp.c_str());
        fail("write", tmp, err, kept);
    }
    if (!keepOpen && ::close(fd) != 0)
    {
        const int err = errno;
        ::unlink(tmp.c_str());
        fail("write", tmp, err, kept);
    }
    if (std::rename(tmp.c_str(), path.c_str()) != 0)
    {
        const int err = errno;
        if (keepOpen) ::close(fd);
        ::unlink(tmp.c_str());
        fail("rename " + tmp + " to", path, err, kept);
    }
    return keepOpen ? fd : -1;
}

} // namespace

void writeFileAtomically(const std::string& path, const std::string& text)
{
    replaceFile(path, text, false);
}

AppendFile::AppendFile(const std::string& path, const std::string& initial)
:
    fd_(replaceFile(path, initial, true)), path_(path), size_(static_cast<long long>(initial.size()))
{}

AppendFile::AppendFile(AppendFile&& o) noexcept
:
    fd_(std::exchange(o.fd_, -1)), path_(std::move(o.path_)), size_(o.size_)
{}

AppendFile& AppendFile::operator=(AppendFile&& o) noexcept
{
    if (this != &o)
    {
        if (fd_ >= 0) ::close(fd_);
        fd_ = std::exchange(o.fd_, -1);
        path_ = std::move(o.path_);
        size_ = o.size_;
    }
    return *this;
}

AppendFile::~AppendFile()
{
    if (fd_ >= 0) ::close(fd_);
}

void AppendFile::append(const std::string& record)
{
    if (fd_ < 0) throw Error("cannot write " + path_ + ": the file is not open");
    if (!writeAll(fd_, record))
    {
        const int err = errno;
        // no half row: back to the last complete record
        const bool cut = ::ftruncate(fd_, size_) == 0;
        ::close(fd_);
        fd_ = -1;
        fail("write", path_, err, cut ? " (the file keeps its rows up to the last complete one)"
                                      : " (and cannot truncate it back to its last complete row)");
    }
    size_ += static_cast<long long>(record.size());
}

} // namespace dpm
