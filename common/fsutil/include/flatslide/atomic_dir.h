// Crash-safe writes: a reader finds either the previous complete copy or the
// new complete one, never a half-written or (after a power loss) empty one.
//
// A directory DIR is written as DIR.tmp, every file and directory under it
// is fsynced, the previous DIR is renamed to DIR.old (replacing an older
// DIR.old), DIR.tmp to DIR, and the parent is fsynced. DIR.old stays: the
// previous generation, which load_with_fallback() loads when DIR does not.
// A crash between the two renames leaves DIR.old and no DIR:
// readable_directory() then answers DIR.old.
//
// Errors throw std::runtime_error naming the path and the system's reason.
#pragma once

#include <filesystem>
#include <functional>
#include <string>

namespace flatslide {

// Writes DIR through write(tmp), which fills the (fresh, empty) directory
// tmp = DIR.tmp. A stale DIR.tmp from an earlier crash is removed first.
// If write throws, DIR (or DIR.old) is left as it was, DIR.tmp is removed
// and the exception propagates. The parent of DIR is created if missing.
void write_directory_atomically(const std::filesystem::path& dir,
                                const std::function<void(const std::filesystem::path& tmp)>& write);

// DIR, or DIR.old when DIR is missing and DIR.old exists (a crash between
// the renames of write_directory_atomically). Neither existing: DIR.
std::filesystem::path readable_directory(const std::filesystem::path& dir);

// Writes FILE through write(tmp), which creates the file tmp = FILE.tmp; it
// is fsynced, renamed over FILE, and the parent is fsynced. If write throws,
// FILE is left as it was, FILE.tmp is removed and the exception propagates.
void write_file_atomically(const std::filesystem::path& file,
                           const std::function<void(const std::filesystem::path& tmp)>& write);

// load(readable_directory(DIR)); when that throws and DIR.old (the previous
// generation) exists and was not the one tried, tells `note` which copy
// failed and why, then load(DIR.old). Throws std::runtime_error naming both
// copies and both reasons when neither loads; rethrows the first failure
// when there is no previous generation. `load` should leave its object
// whole either way (the second call overwrites what the first changed).
void load_with_fallback(const std::filesystem::path& dir,
                        const std::function<void(const std::filesystem::path&)>& load,
                        const std::function<void(const std::string&)>& note);

// fsync of one regular file or directory (its entries); throws on failure.
void sync_path(const std::filesystem::path& path);

}  // namespace flatslide
