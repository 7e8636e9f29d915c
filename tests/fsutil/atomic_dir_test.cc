#include "flatslide/atomic_dir.h"

#include <gtest/gtest.h>

#include <fstream>
#include <iterator>
#include <set>
#include <stdexcept>
#include <string>
#include <system_error>

namespace flatslide {
namespace {

namespace fs = std::filesystem;

fs::path fresh_dir(const std::string& name) {
  const fs::path dir = fs::path(::testing::TempDir()) / "fsutil_test" / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

void put(const fs::path& file, const std::string& text) {
  fs::create_directories(file.parent_path());
  std::ofstream(file) << text;
}

std::string get(const fs::path& file) {
  std::ifstream in(file);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// The names directly in `dir`, sorted.
std::set<std::string> names(const fs::path& dir) {
  std::set<std::string> out;
  for (const auto& e : fs::directory_iterator(dir)) out.insert(e.path().filename().string());
  return out;
}

void write_one(const fs::path& dir, const std::string& name, const std::string& text) {
  write_directory_atomically(dir, [&](const fs::path& tmp) { put(tmp / name, text); });
}

std::string message_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}

TEST(AtomicDirTest, AFreshWriteLeavesOnlyTheDirectory) {
  const fs::path root = fresh_dir("fresh");
  write_directory_atomically(root / "ckpt", [&](const fs::path& tmp) {
    EXPECT_EQ(tmp, root / "ckpt.tmp");
    EXPECT_TRUE(fs::is_empty(tmp));
    put(tmp / "a.txt", "alpha");
  });
  EXPECT_EQ(get(root / "ckpt" / "a.txt"), "alpha");
  EXPECT_EQ(names(root), std::set<std::string>{"ckpt"});
  EXPECT_EQ(names(root / "ckpt"), std::set<std::string>{"a.txt"});
}

TEST(AtomicDirTest, AnOverwriteKeepsExactlyTheNewContent) {
  const fs::path root = fresh_dir("overwrite");
  write_directory_atomically(root / "ckpt", [](const fs::path& tmp) {
    put(tmp / "a.txt", "old a");
    put(tmp / "b.txt", "old b");
  });
  write_one(root / "ckpt", "a.txt", "new a");
  EXPECT_EQ(get(root / "ckpt" / "a.txt"), "new a");
  EXPECT_EQ(names(root / "ckpt"), std::set<std::string>{"a.txt"});
  EXPECT_EQ(names(root), (std::set<std::string>{"ckpt", "ckpt.old"}));  // no .tmp
  EXPECT_EQ(get(root / "ckpt.old" / "a.txt"), "old a");  // the previous generation
  write_one(root / "ckpt", "a.txt", "newest a");
  EXPECT_EQ(get(root / "ckpt.old" / "a.txt"), "new a");  // one generation kept, not more
}

TEST(AtomicDirTest, AWriterThatThrowsLeavesThePreviousDirectoryIntact) {
  const fs::path root = fresh_dir("throws");
  write_one(root / "ckpt", "a.txt", "complete");
  EXPECT_THROW(write_directory_atomically(root / "ckpt",
                                          [](const fs::path& tmp) {
                                            put(tmp / "a.txt", "half");
                                            throw std::logic_error("writer failed");
                                          }),
               std::logic_error);
  EXPECT_EQ(get(root / "ckpt" / "a.txt"), "complete");
  EXPECT_EQ(names(root), std::set<std::string>{"ckpt"});
}

TEST(AtomicDirTest, ACrashBetweenTheRenamesIsReadBackFromOld) {
  const fs::path root = fresh_dir("crash");
  put(root / "ckpt.old" / "a.txt", "previous");  // DIR renamed away, DIR.tmp not yet in
  EXPECT_EQ(readable_directory(root / "ckpt"), root / "ckpt.old");
  EXPECT_EQ(get(readable_directory(root / "ckpt") / "a.txt"), "previous");
}

TEST(AtomicDirTest, ReadableDirectoryPrefersDirAndAnswersDirWhenNothingExists) {
  const fs::path root = fresh_dir("prefer");
  EXPECT_EQ(readable_directory(root / "ckpt"), root / "ckpt");
  put(root / "ckpt.old" / "a.txt", "older");
  put(root / "ckpt" / "a.txt", "newer");
  EXPECT_EQ(readable_directory(root / "ckpt"), root / "ckpt");
}

// After that crash DIR.old is the only complete copy: it must survive a
// failed write and stay until the next copy is in place.
TEST(AtomicDirTest, AfterACrashBetweenTheRenamesOldSurvivesUntilTheNewIsInPlace) {
  const fs::path root = fresh_dir("after_crash");
  put(root / "ckpt.old" / "a.txt", "previous");
  EXPECT_THROW(write_directory_atomically(
                   root / "ckpt", [](const fs::path&) { throw std::runtime_error("no space"); }),
               std::runtime_error);
  EXPECT_EQ(get(readable_directory(root / "ckpt") / "a.txt"), "previous");
  write_directory_atomically(root / "ckpt", [&](const fs::path& tmp) {
    EXPECT_TRUE(fs::exists(root / "ckpt.old" / "a.txt"));
    put(tmp / "a.txt", "next");
  });
  EXPECT_EQ(get(root / "ckpt" / "a.txt"), "next");
  EXPECT_EQ(get(root / "ckpt.old" / "a.txt"), "previous");
}

// A loader that refuses the text "corrupt".
void load_text(const fs::path& dir, std::string& into) {
  const std::string text = get(dir / "a.txt");
  if (text == "corrupt") throw std::runtime_error("bad checksum");
  into = text;
}

TEST(LoadWithFallbackTest, AnUnreadableNewestFallsBackToThePreviousAndSaysWhy) {
  const fs::path root = fresh_dir("fallback");
  write_one(root / "ckpt", "a.txt", "first");
  write_one(root / "ckpt", "a.txt", "second");
  put(root / "ckpt" / "a.txt", "corrupt");
  std::string loaded, note;
  load_with_fallback(root / "ckpt", [&](const fs::path& p) { load_text(p, loaded); },
                     [&](const std::string& why) { note = why; });
  EXPECT_EQ(loaded, "first");
  EXPECT_NE(note.find("bad checksum"), std::string::npos) << note;
  EXPECT_NE(note.find("ckpt.old"), std::string::npos) << note;
}

TEST(LoadWithFallbackTest, AReadableNewestIsLoadedWithoutANote) {
  const fs::path root = fresh_dir("fallback_ok");
  write_one(root / "ckpt", "a.txt", "first");
  write_one(root / "ckpt", "a.txt", "second");
  std::string loaded, note;
  load_with_fallback(root / "ckpt", [&](const fs::path& p) { load_text(p, loaded); },
                     [&](const std::string& why) { note = why; });
  EXPECT_EQ(loaded, "second");
  EXPECT_EQ(note, "");
}

TEST(LoadWithFallbackTest, BothUnreadableNamesBothAndNoPreviousRethrows) {
  const fs::path root = fresh_dir("fallback_both");
  write_one(root / "ckpt", "a.txt", "corrupt");
  std::string loaded;
  const auto load = [&](const fs::path& p) { load_text(p, loaded); };
  const auto quiet = [](const std::string&) {};
  EXPECT_EQ(message_of([&] { load_with_fallback(root / "ckpt", load, quiet); }), "bad checksum");
  write_one(root / "ckpt", "a.txt", "corrupt");
  const std::string both = message_of([&] { load_with_fallback(root / "ckpt", load, quiet); });
  EXPECT_NE(both.find("ckpt.old: bad checksum"), std::string::npos) << both;
  EXPECT_EQ(loaded, "");
}

TEST(AtomicDirTest, AStaleTmpFromAnEarlierCrashIsIgnoredAndReplaced) {
  const fs::path root = fresh_dir("stale");
  write_one(root / "ckpt", "a.txt", "complete");
  put(root / "ckpt.tmp" / "junk" / "half.bin", "half-written");
  EXPECT_EQ(readable_directory(root / "ckpt"), root / "ckpt");
  write_directory_atomically(root / "ckpt", [](const fs::path& tmp) {
    EXPECT_TRUE(fs::is_empty(tmp));
    put(tmp / "a.txt", "fresh");
  });
  EXPECT_EQ(names(root / "ckpt"), std::set<std::string>{"a.txt"});
  EXPECT_EQ(get(root / "ckpt" / "a.txt"), "fresh");
  EXPECT_EQ(names(root), (std::set<std::string>{"ckpt", "ckpt.old"}));
}

TEST(AtomicDirTest, NestedSubdirectoriesAreWrittenAndSynced) {
  const fs::path root = fresh_dir("nested");
  write_directory_atomically(root / "ckpt", [](const fs::path& tmp) {
    put(tmp / "agent" / "actor.bin", "weights");
    put(tmp / "agent" / "deeper" / "critic.bin", "more weights");
    fs::create_directories(tmp / "agent" / "empty");
    put(tmp / "learner.txt", "counters");
  });
  EXPECT_EQ(get(root / "ckpt" / "agent" / "actor.bin"), "weights");
  EXPECT_EQ(get(root / "ckpt" / "agent" / "deeper" / "critic.bin"), "more weights");
  EXPECT_TRUE(fs::is_directory(root / "ckpt" / "agent" / "empty"));
  EXPECT_EQ(names(root / "ckpt" / "agent"),
            (std::set<std::string>{"actor.bin", "deeper", "empty"}));
}

// A regular file where the parent directory should be: not writable, even
// for root (which ignores permission bits).
TEST(AtomicDirTest, AnUnwritableParentGivesAnErrorNamingThePath) {
  const fs::path root = fresh_dir("unwritable");
  put(root / "parent", "a file, not a directory");
  const std::string why =
      message_of([&] { write_one(root / "parent" / "ckpt", "a.txt", "never written"); });
  EXPECT_NE(why.find((root / "parent" / "ckpt.tmp").string()), std::string::npos) << why;
  EXPECT_NE(why.find(std::make_error_code(std::errc::not_a_directory).message()),
            std::string::npos)
      << why;
  EXPECT_EQ(get(root / "parent"), "a file, not a directory");
}

TEST(AtomicDirTest, SyncPathOfAMissingFileNamesItAndTheReason) {
  const fs::path root = fresh_dir("sync_missing");
  EXPECT_NO_THROW(sync_path(root));
  const std::string why = message_of([&] { sync_path(root / "missing"); });
  EXPECT_EQ(why, "cannot open " + (root / "missing").string() + ": " +
                     std::make_error_code(std::errc::no_such_file_or_directory).message());
}

TEST(AtomicFileTest, AWriteReplacesTheFileAndLeavesNoTmp) {
  const fs::path root = fresh_dir("file_write");
  put(root / "w.bin", "old");
  put(root / "w.bin.tmp", "stale from a crash");
  write_file_atomically(root / "w.bin", [&](const fs::path& tmp) {
    EXPECT_EQ(tmp, root / "w.bin.tmp");
    EXPECT_FALSE(fs::exists(tmp));
    put(tmp, "new");
  });
  EXPECT_EQ(get(root / "w.bin"), "new");
  EXPECT_EQ(names(root), std::set<std::string>{"w.bin"});
}

TEST(AtomicFileTest, AWriterThatThrowsLeavesTheFileAsItWas) {
  const fs::path root = fresh_dir("file_throws");
  put(root / "w.bin", "complete");
  EXPECT_THROW(write_file_atomically(root / "w.bin",
                                     [](const fs::path& tmp) {
                                       put(tmp, "half");
                                       throw std::logic_error("writer failed");
                                     }),
               std::logic_error);
  EXPECT_EQ(get(root / "w.bin"), "complete");
  EXPECT_EQ(names(root), std::set<std::string>{"w.bin"});
}

TEST(AtomicFileTest, AWriterThatWritesNothingIsAnErrorNamingTheTmp) {
  const fs::path root = fresh_dir("file_nothing");
  const std::string why = message_of([&] { write_file_atomically(root / "w.bin", [](auto&) {}); });
  EXPECT_NE(why.find((root / "w.bin.tmp").string()), std::string::npos) << why;
  EXPECT_FALSE(fs::exists(root / "w.bin"));
}

}  // namespace
}  // namespace flatslide
