// The demonstration buffer's recording and its file (replay/demonstrations.h):
// the recording does not depend on the number of threads, a file round trip
// is exact, and a file that does not match, is cut short or is corrupt is
// refused with a message naming the file and what is wrong; the recording
// thread (demonstration_thread.h) keeps a failure for the serving loop.
#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <memory>
#include <stdexcept>
#include <thread>

#include "flatslide/demonstration_thread.h"
#include "flatslide/demonstrations.h"

namespace flatslide {
namespace {

CurriculumConfig small_counts() {
  CurriculumConfig c;
  c.min_objects = 2;
  c.max_objects = 3;
  return c;
}

DemonstrationFileInfo info_for(const AppConfig& app, const CurriculumConfig& c, int episodes) {
  DemonstrationFileInfo info;
  info.episodes = episodes;
  info.seed = 11;
  info.n_step = 3;
  info.gamma = 0.95;
  info.settings = demonstration_settings(app, c);
  return info;
}

std::filesystem::path temp_file(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / ("flatslide_demos_" + name);
  std::filesystem::remove_all(dir);
  return dir / "b_d.replay";
}

TEST(DemonstrationsTest, ThreadsDoNotChangeTheRecording) {
  const AppConfig app;
  const CurriculumConfig c = small_counts();
  DemonstrationSummary one, two;
  const auto a = expert_demonstrations(app, c, 5, 3, 0.95, 11, &one, 1);
  const auto b = expert_demonstrations(app, c, 5, 3, 0.95, 11, &two, 2);
  ASSERT_FALSE(a.empty());
  EXPECT_EQ(a, b);
  EXPECT_EQ(one.episodes, 5);
  EXPECT_EQ(two.episodes, 5);
  EXPECT_EQ(one.successes, two.successes);
  EXPECT_EQ(one.transitions, a.size());
}

TEST(DemonstrationsTest, AFileRoundTripIsExactAndMismatchesAreNamed) {
  const AppConfig app;
  const CurriculumConfig c = small_counts();
  const auto path = temp_file("round_trip");
  const DemonstrationFileInfo info = info_for(app, c, 3);
  const auto recorded = expert_demonstrations(app, c, 3, 3, 0.95, 11);
  EXPECT_NE(demonstration_file_mismatch(path, info).find("does not exist"), std::string::npos);
  write_demonstration_file(path, recorded, info);
  EXPECT_EQ(demonstration_file_mismatch(path, info), "");
  DemonstrationFileInfo found;
  EXPECT_EQ(read_demonstration_file(path, info, &found), recorded);
  EXPECT_EQ(found.transitions, recorded.size());

  DemonstrationFileInfo other = info;
  other.episodes = 4;
  EXPECT_NE(demonstration_file_mismatch(path, other).find("episodes is 3 in the file, 4"),
            std::string::npos);
  AppConfig reseeded = app;
  reseeded.seed += 1;  // the world seed: the recorder draws from info.seed
  EXPECT_EQ(demonstration_settings(reseeded, c), info.settings);
  AppConfig heavier = app;
  heavier.reward.fall_penalty += 1;
  other = info;
  other.settings = demonstration_settings(heavier, c);
  try {
    read_demonstration_file(path, other);
    FAIL() << "a file of other settings was read";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("b_d.replay.txt: settings"), std::string::npos)
        << e.what();
  }
}

TEST(DemonstrationsTest, ACorruptFileIsRefusedNamingIt) {
  const AppConfig app;
  const CurriculumConfig c = small_counts();
  const auto path = temp_file("corrupt");
  const DemonstrationFileInfo info = info_for(app, c, 2);
  write_demonstration_file(path, expert_demonstrations(app, c, 2, 3, 0.95, 11), info);
  {
    std::fstream f(path, std::ios::in | std::ios::out | std::ios::binary);
    f.seekp(100);
    f.put('\x5a');
  }
  try {
    read_demonstration_file(path, info);
    FAIL() << "a corrupt file was read";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(path.string()), std::string::npos) << e.what();
  }
  std::filesystem::resize_file(path, 50);
  EXPECT_THROW(read_demonstration_file(path, info), std::runtime_error);
}

}  // namespace
}  // namespace flatslide

namespace flatslide {
namespace {

// Waits (at most 10 s: the test's own sources are instant) for the thread.
bool wait_done(DemonstrationThread& t) {
  for (int i = 0; i < 1000 && !t.done(); ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return t.done();
}

// A source of `n` one-transition episodes that throws at episode `fail_at`.
DemonstrationThread::Source counting_source(int n, int fail_at) {
  auto made = std::make_shared<int>(0);
  return {[made, n] { return *made >= n; },
          [made, fail_at] {
            if (*made == fail_at) throw std::runtime_error("scene generation failed");
            ++*made;
            Transition t;
            t.step = *made;
            return std::vector<Transition>{t};
          },
          [made] {
            DemonstrationSummary s;
            s.episodes = *made;
            return s;
          }};
}

TEST(DemonstrationThreadTest, ACompleteRecordingHandsOverEveryEpisode) {
  DemonstrationThread t(counting_source(5, -1));
  ASSERT_TRUE(wait_done(t));
  EXPECT_EQ(t.take().size(), 5u);
  EXPECT_EQ(t.summary().episodes, 5);
  EXPECT_EQ(t.error(), "");
}

TEST(DemonstrationThreadTest, AFailingSourceEndsTheRecordingWithItsError) {
  DemonstrationThread t(counting_source(5, 2));
  ASSERT_TRUE(wait_done(t));  // the process is still here: nothing terminated it
  EXPECT_EQ(t.take().size(), 2u);
  EXPECT_EQ(t.summary().episodes, 2);
  EXPECT_EQ(t.error(), "scene generation failed");
}

}  // namespace
}  // namespace flatslide
