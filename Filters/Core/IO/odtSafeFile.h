// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file odtSafeFile.h
 * @brief Writing a file so that it is either complete or untouched: no
 *        truncated or empty file after a full disk, a failed writer or a
 *        crash half-way.
 *
 * The content goes to a new temporary file in the target's directory (so
 * that the final rename stays on one filesystem and is atomic), is flushed
 * to the disk and checked (stream state, close, fsync: a full disk shows in
 * one of them), and only then renamed over the target. On any failure the
 * temporary file is removed, the target is left as it was, and the reason
 * names the file and the system's error. The new file gets the mode of the
 * file it replaces; through a symbolic link, the linked file is replaced.
 * A target that exists and is not a regular file (a device such as
 * /dev/stdout, a FIFO) is written in place, with the same checks.
 */
#ifndef odtSafeFile_h
#define odtSafeFile_h

#include <functional>
#include <ostream>
#include <string>

namespace odt
{

/**
 * Writes `path` through `write`, which gets the name of a temporary file next
 * to `path` (not yet existing) and returns an empty string on success or the
 * reason of its failure. The file it wrote is checked to exist, synced and
 * renamed to `path`. Returns the reason of a failure, empty on success.
 */
std::string WriteFileSafely(const std::string& path, const std::function<std::string(const std::string&)>& write);

/// WriteFileSafely with `write` filling a stream (opened in binary mode).
std::string WriteStreamSafely(const std::string& path, const std::function<void(std::ostream&)>& write);

/// WriteFileSafely of `content`.
std::string WriteStringSafely(const std::string& path, const std::string& content);

/**
 * True when `a` and `b` name the same file: the same existing file (also
 * through links), or, if one does not exist, the same normalised absolute
 * path.
 */
bool SameFile(const std::string& a, const std::string& b);

} // namespace odt

#endif
