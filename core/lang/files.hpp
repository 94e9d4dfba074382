// SPDX-License-Identifier: GPL-2.0-or-later
// core/lang/files.hpp: how mathc-verify reads and writes the files a user names or shares (suites, definitions,
// baselines, caches, history). A file someone else wrote must not stall a read, and a name someone else planted
// must not redirect a write: reads take regular files only, with a size limit, and writes go to a new file that
// replaces the old one by rename, never through an existing name. docs/security.md states the rules.
#pragma once

#include "core/lang/error.hpp"

#include <cstddef>
#include <string>
#include <string_view>

namespace mathc::lang {

// Every function here throws a mathc::error of kind `file` saying why a file could not be read or written: a
// lowercase phrase ("not a regular file (a FIFO)", "No space left on device"), without the path, which the
// caller names in its own message.

/// The contents of `path`, which must be a regular file (a link to one is followed) of at most `limit` bytes.
/// A FIFO, a device, a socket or a folder is refused before a byte is read, so neither `mkfifo` nor `/dev/zero`
/// can stall the reader or fill its memory. `too_large` is the message for the limit.
std::string read_file(const std::string& path, std::size_t limit, const std::string& too_large);

/// Throws unless replace_file(path, ...) may replace what is at `path`: nothing, or a regular file.
/// A command that will write `path` after long work checks it first.
void check_replaceable(const std::string& path);

/// Replaces `path` with `contents`, whole or not at all: the text goes to a new file in the same folder (unnamed
/// with O_TMPFILE where the file system has it, else a fresh name made with O_EXCL | O_NOFOLLOW), which is synced
/// and renamed onto `path`. An existing `path` must be a regular file: a symbolic link, device, FIFO or folder
/// there is refused, not written through. A writer killed midway leaves `path` as it was and, at worst, a
/// `PATH.tmp.PID.N` name that the next replace_file of `path` removes once PID has ended.
void replace_file(const std::string& path, std::string_view contents);

}  // namespace mathc::lang
