// SPDX-License-Identifier: BSD-3-Clause
#include "odtSafeFile.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace odt
{
namespace
{

std::string SystemError(const std::string& what, int error)
{
  return what + ": " + std::strerror(error);
}

/// A fresh name next to `path`: ".NAME.XXXXXX" (hidden, unique), reserved
/// by mkstemp and removed again, so that writers that create their file
/// themselves (netCDF) get a name nobody else uses.
std::string TemporaryName(const std::string& path, std::string& error)
{
  const std::filesystem::path target(path);
  const std::filesystem::path dir = target.has_parent_path() ? target.parent_path() : std::filesystem::path(".");
  std::string pattern = (dir / ("." + target.filename().string() + ".XXXXXX")).string();
  const int fd = mkstemp(pattern.data());
  if (fd < 0)
  {
    error = SystemError("cannot create a file in '" + dir.string() + "'", errno);
    return {};
  }
  close(fd);
  std::remove(pattern.c_str());
  return pattern;
}

/// Flushes `path` to the disk; a full disk or an I/O error shows here at
/// the latest.
std::string Sync(const std::string& path)
{
  const int fd = open(path.c_str(), O_RDONLY);
  if (fd < 0)
  {
    return SystemError("the written file vanished", errno);
  }
  const bool ok = fsync(fd) == 0;
  const int error = errno;
  close(fd);
  return ok ? std::string() : SystemError("cannot flush it to the disk", error);
}

} // namespace

std::string WriteFileSafely(const std::string& requested, const std::function<std::string(const std::string&)>& write)
{
  std::string error;
  struct stat target;
  const bool exists = stat(requested.c_str(), &target) == 0;
  if (exists && !S_ISREG(target.st_mode))
  {
    // A device, FIFO or terminal (/dev/stdout, a pipe): written in place,
    // since renaming over it would replace the device with a file.
    error = write(requested);
    return error.empty() ? error : "cannot write '" + requested + "': " + error;
  }
  // Through a symbolic link: the new file replaces the file it points to,
  // not the link.
  std::error_code ec;
  const std::string path = exists ? std::filesystem::canonical(requested, ec).string() : requested;
  const std::string temporary = TemporaryName(path, error);
  if (temporary.empty())
  {
    return "cannot write '" + requested + "': " + error;
  }
  error = write(temporary);
  struct stat info;
  if (error.empty() && stat(temporary.c_str(), &info) != 0)
  {
    error = "the writer produced no file";
  }
  if (error.empty())
  {
    error = Sync(temporary);
  }
  if (error.empty())
  {
    // mkstemp's 0600 would survive the rename: give the file the mode of
    // the file it replaces, or the one a plain create would have (0666 less
    // the umask).
    const mode_t mask = umask(0);
    umask(mask);
    chmod(temporary.c_str(), exists ? (target.st_mode & 07777) : (0666 & ~mask));
    if (std::rename(temporary.c_str(), path.c_str()) != 0)
    {
      error = SystemError("cannot rename the finished file to it", errno);
    }
  }
  if (!error.empty())
  {
    std::remove(temporary.c_str());
    return "cannot write '" + requested + "': " + error;
  }
  return {};
}

std::string WriteStreamSafely(const std::string& path, const std::function<void(std::ostream&)>& write)
{
  return WriteFileSafely(path, [&](const std::string& temporary) -> std::string {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    if (!out)
    {
      return SystemError("cannot open a temporary file", errno);
    }
    errno = 0;
    write(out);
    out.flush();
    const bool written = static_cast<bool>(out);
    const int error = errno;
    out.close();
    if (!written || out.fail())
    {
      // errno is the best guess at why (ENOSPC for a full disk); the stream
      // itself only knows that it failed.
      return error ? SystemError("writing failed", error) : std::string("writing failed");
    }
    return {};
  });
}

std::string WriteStringSafely(const std::string& path, const std::string& content)
{
  return WriteStreamSafely(path, [&](std::ostream& out) { out.write(content.data(), static_cast<std::streamsize>(content.size())); });
}

bool SameFile(const std::string& a, const std::string& b)
{
  std::error_code ec;
  if (std::filesystem::exists(a, ec) && std::filesystem::exists(b, ec))
  {
    return std::filesystem::equivalent(a, b, ec);
  }
  const auto normal = [](const std::string& p) {
    std::error_code e;
    return std::filesystem::weakly_canonical(std::filesystem::absolute(p, e), e).lexically_normal();
  };
  return normal(a) == normal(b);
}

} // namespace odt
