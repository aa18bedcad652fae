#include "atomicFile.H"
#include "sphCore/fatalError.H"
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fcntl.h>
#include <unistd.h>

namespace sph
{
std::string tempPathOf(const std::string& path) { return path + ".tmp"; }

void discardTempFile(const std::string& tmp) { std::remove(tmp.c_str()); }

static void syncFile(const std::string& tmp, const std::string& path)
{
    const int fd = ::open(tmp.c_str(), O_RDONLY);
    const bool ok = fd >= 0 && ::fsync(fd) == 0;
    const int err = errno;
    if (fd >= 0) ::close(fd);
    if (!ok)
    {
        discardTempFile(tmp);
        throw FatalError("Cannot write file", "syncing '" + tmp + "' to disk failed: " +
                         std::strerror(err), SourceLocation{path});
    }
}

void commitTempFile(const std::string& tmp, const std::string& path)
{
    syncFile(tmp, path);
    if (std::rename(tmp.c_str(), path.c_str()) != 0)
    {
        const int err = errno;
        discardTempFile(tmp);
        throw FatalError("Cannot write file", "renaming '" + tmp + "' to '" + path + "' failed: " +
                         std::strerror(err), SourceLocation{path});
    }
}
}
