#include "flatslide/atomic_dir.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <stdexcept>
#include <string>
#include <system_error>

namespace flatslide {
namespace fs = std::filesystem;
using Writer = std::function<void(const fs::path&)>;

namespace {

[[noreturn]] void fail(const std::string& what, const fs::path& path, const std::error_code& ec) {
  throw std::runtime_error("cannot " + what + " " + path.string() + ": " + ec.message());
}

[[noreturn]] void fail_errno(const std::string& what, const fs::path& path, int err) {
  fail(what, path, std::error_code(err, std::generic_category()));
}

// "a/b/" names the directory b, like "a/b".
fs::path without_trailing_slash(const fs::path& p) {
  return p.has_filename() ? p : p.parent_path();
}

fs::path with_suffix(const fs::path& p, const char* suffix) {
  fs::path r = p;
  r += suffix;
  return r;
}

fs::path parent_of(const fs::path& p) { return p.has_parent_path() ? p.parent_path() : "."; }

bool path_exists(const fs::path& p) {
  std::error_code ec;
  const fs::file_status st = fs::symlink_status(p, ec);
  if (ec && st.type() != fs::file_type::not_found) fail("inspect", p, ec);
  return fs::exists(st);
}

void remove_tree(const fs::path& p) {
  std::error_code ec;
  fs::remove_all(p, ec);
  if (ec) fail("remove", p, ec);
}

// After a failed write: the temporary is of no use, and may be large.
void discard(const fs::path& tmp) noexcept {
  std::error_code ignored;
  fs::remove_all(tmp, ignored);
}

void rename_path(const fs::path& from, const fs::path& to) {
  std::error_code ec;
  fs::rename(from, to, ec);
  if (ec) fail("rename " + from.string() + " to", to, ec);
}

// Every regular file and directory under root, and root: their data and
// entries are on disk before root is renamed into place.
void sync_tree(const fs::path& root) {
  std::error_code ec;
  for (fs::recursive_directory_iterator it(root, ec), end; !ec && it != end; it.increment(ec)) {
    const fs::file_status st = it->symlink_status(ec);
    if (ec) fail("inspect", it->path(), ec);
    if (fs::is_regular_file(st) || fs::is_directory(st)) sync_path(it->path());
  }
  if (ec) fail("list", root, ec);
  sync_path(root);
}

// tmp (complete and synced) becomes dir, and the copy it replaces becomes
// dir.old, the previous generation. The previous complete copy is always
// findable by readable_directory: as dir until the first rename, as dir.old
// after it. With dir missing, a dir.old left by an earlier crash is that
// copy, so it stays. Why a kept generation: a copy that is complete on disk
// can still be unreadable (a bad sector, a bug in a writer, a hand edit),
// and load_with_fallback then has the one before it; the cost is a second
// copy on disk (the replay snapshot of a 2-hour run: about 180 MB).
void swap_in(const fs::path& tmp, const fs::path& dir, const fs::path& old) {
  if (path_exists(dir)) {
    remove_tree(old);
    rename_path(dir, old);
  }
  rename_path(tmp, dir);
  sync_path(parent_of(dir));
}

}  // namespace

void sync_path(const fs::path& path) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) fail_errno("open", path, errno);
  if (::fsync(fd) != 0) {
    const int err = errno;
    ::close(fd);
    fail_errno("fsync", path, err);
  }
  ::close(fd);
}

void write_directory_atomically(const fs::path& dir_in, const Writer& write) {
  const fs::path dir = without_trailing_slash(dir_in);
  const fs::path tmp = with_suffix(dir, ".tmp"), old = with_suffix(dir, ".old");
  remove_tree(tmp);  // a stale one from an earlier crash
  std::error_code ec;
  fs::create_directories(tmp, ec);
  if (ec) fail("create", tmp, ec);
  try {
    write(tmp);
    sync_tree(tmp);
  } catch (...) {
    discard(tmp);
    throw;
  }
  swap_in(tmp, dir, old);
}

fs::path readable_directory(const fs::path& dir) {
  const fs::path old = with_suffix(without_trailing_slash(dir), ".old");
  return !path_exists(dir) && path_exists(old) ? old : dir;
}

void load_with_fallback(const fs::path& dir_in, const std::function<void(const fs::path&)>& load,
                        const std::function<void(const std::string&)>& note) {
  const fs::path dir = without_trailing_slash(dir_in);
  const fs::path first = readable_directory(dir), old = with_suffix(dir, ".old");
  try {
    load(first);
    return;
  } catch (const std::exception& e) {
    if (first == old || !path_exists(old)) throw;
    note(first.string() + " could not be loaded (" + e.what() +
         "); loading the previous generation " + old.string());
    try {
      load(old);
    } catch (const std::exception& e2) {
      throw std::runtime_error(first.string() + ": " + e.what() + "; and " + old.string() +
                               ": " + e2.what());
    }
  }
}

void write_file_atomically(const fs::path& file, const Writer& write) {
  const fs::path tmp = with_suffix(file, ".tmp");
  remove_tree(tmp);  // a stale one from an earlier crash
  try {
    write(tmp);
    sync_path(tmp);
  } catch (...) {
    discard(tmp);
    throw;
  }
  rename_path(tmp, file);
  sync_path(parent_of(file));
}

}  // namespace flatslide
