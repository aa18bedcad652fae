// Atomic replacement of a file: write "<path>.tmp", then commitTempFile()
// syncs it to disk and renames it over <path> (rename is atomic on POSIX), so
// readers see the old or the new complete file, never a partial one.
#pragma once
#include <string>

namespace sph
{
std::string tempPathOf(const std::string& path);  // "<path>.tmp"

// fsync + rename(tmp, path). On failure removes tmp and throws FatalError naming path.
void commitTempFile(const std::string& tmp, const std::string& path);

// Removes tmp, ignoring errors (cleanup after a failed write).
void discardTempFile(const std::string& tmp);
}
