// Checked writes: every failed write names the file and the OS reason, and leaves no partial file.
#pragma once
#include <string>

namespace dpm {

//- Replace `path` by `text`: written to `path`.tmp, flushed to disk, renamed over `path`.
//  On any failure the .tmp is removed, `path` is left as it was, and an Error names the file
//  and the OS reason (e.g. "No space left on device").
void writeFileAtomically(const std::string& path, const std::string& text);

//- A file opened for appending whole records (a row of a .dat series) with one write each.
//  A failed or short write truncates the file back to its last complete record and throws
//  an Error naming the file and the OS reason: the file never ends in half a row.
class AppendFile
{
public:
    AppendFile() = default;
    //- Create (or replace) `path` with `initial` (written atomically, as writeFileAtomically)
    //  and keep it open for appending.
    AppendFile(const std::string& path, const std::string& initial);
    AppendFile(AppendFile&& other) noexcept;
    AppendFile& operator=(AppendFile&& other) noexcept;
    AppendFile(const AppendFile&) = delete;
    AppendFile& operator=(const AppendFile&) = delete;
    ~AppendFile();

    void append(const std::string& record);
    bool isOpen() const { return fd_ >= 0; }
    const std::string& path() const { return path_; }

private:
    int fd_ = -1;
    std::string path_;
    long long size_ = 0;        // bytes of complete records
};

} // namespace dpm
