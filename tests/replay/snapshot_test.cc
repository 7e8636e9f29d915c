#include <gtest/gtest.h>

#include <sstream>
#include <string>

#include "flatslide/replay_buffer.h"
#include "replay_test_util.h"

namespace flatslide {
namespace {

using testing::make_transition;

BufferOptions small_options() {
  BufferOptions o;
  o.capacity_transitions = 8;
  o.limiter = {/*samples_per_insert=*/2.0, /*tolerance=*/16.0, /*min_size_to_sample=*/3};
  o.seed = 2024;
  return o;
}

// 10 inserts (2 evicted), some samples: every counter is non-trivial.
ReplayBuffer used_buffer() {
  ReplayBuffer b(small_options());
  std::vector<Transition> batch;
  for (uint64_t id = 0; id < 10; ++id) {
    Transition t = make_transition(id, /*objects=*/1 + static_cast<int>(id % 3));
    t.actor_id = static_cast<int>(id % 2);
    t.truncated = id == 4;
    b.insert(t);
    if (b.can_sample(3)) b.sample(3, batch);
  }
  return b;
}

std::vector<uint64_t> ids(const std::vector<Transition>& batch) {
  std::vector<uint64_t> out;
  for (const Transition& t : batch) out.push_back(t.episode_id);
  return out;
}

std::string saved(const ReplayBuffer& b) {
  std::ostringstream out;
  b.save(out);
  return out.str();
}

// Loads `bytes` into a fresh buffer; returns the SnapshotError's message.
std::string load_error(const std::string& bytes) {
  ReplayBuffer b(small_options());
  std::istringstream in(bytes);
  try {
    b.load(in);
  } catch (const SnapshotError& e) {
    return e.what();
  }
  return "";
}

// Offset of the first record: magic, version, counters, generator text, count.
std::size_t first_record_offset(const ReplayBuffer& b) {
  return 8 + 4 + 3 * 8 + 4 + b.rng().state().size() + 8;
}

TEST(SnapshotTest, RoundTripKeepsContentsCountersAndGenerator) {
  ReplayBuffer original = used_buffer();
  ReplayBuffer restored(small_options());
  std::istringstream in(saved(original));
  restored.load(in);
  ASSERT_EQ(restored.size(), original.size());
  for (std::size_t i = 0; i < original.size(); ++i) EXPECT_EQ(restored.at(i), original.at(i));
  const BufferStats a = original.stats(), b = restored.stats();
  EXPECT_EQ(b.inserts, a.inserts);
  EXPECT_EQ(b.samples, a.samples);
  EXPECT_EQ(b.evictions, a.evictions);
  EXPECT_EQ(b.bytes, a.bytes);
  EXPECT_TRUE(restored.rng() == original.rng());
  // The rate limiter resumes where it was.
  EXPECT_EQ(restored.can_sample(5), original.can_sample(5));
  EXPECT_EQ(restored.can_insert(4), original.can_insert(4));
}

TEST(SnapshotTest, SamplesAfterLoadEqualThoseWithoutSaveAndLoad) {
  ReplayBuffer original = used_buffer();
  ReplayBuffer restored(small_options());
  std::istringstream in(saved(original));
  restored.load(in);
  std::vector<Transition> x, y;
  for (int round = 0; round < 3; ++round) {
    original.insert(make_transition(100 + round));
    restored.insert(make_transition(100 + round));
    original.sample(4, x);
    restored.sample(4, y);
    EXPECT_EQ(ids(x), ids(y)) << "round " << round;
    EXPECT_TRUE(x == y) << "round " << round;
  }
}

TEST(SnapshotTest, LoadIntoSmallerCapsEvictsTheOldest) {
  BufferOptions o = small_options();
  o.capacity_transitions = 5;
  ReplayBuffer b(o);
  std::istringstream in(saved(used_buffer()));  // 8 items, ids 2..9
  b.load(in);
  EXPECT_EQ(b.size(), 5u);
  EXPECT_EQ(b.at(0).episode_id, 5u);
  EXPECT_EQ(b.stats().evictions, 5);
}

TEST(SnapshotTest, EmptyBufferRoundTrips) {
  ReplayBuffer b(small_options());
  std::istringstream in(saved(ReplayBuffer(small_options())));
  b.load(in);
  EXPECT_EQ(b.size(), 0u);
}

TEST(SnapshotTest, TruncatedFileIsReportedAsTruncated) {
  const std::string bytes = saved(used_buffer());
  for (std::size_t cut : {std::size_t{0}, std::size_t{5}, std::size_t{20}, bytes.size() / 2,
                          bytes.size() - 1}) {
    const std::string message = load_error(bytes.substr(0, cut));
    EXPECT_NE(message.find("truncated while reading"), std::string::npos)
        << "cut at " << cut << ": " << message;
  }
}

TEST(SnapshotTest, BadMagicIsReported) {
  std::string bytes = saved(used_buffer());
  bytes[0] = 'X';
  EXPECT_EQ(load_error(bytes), "replay snapshot: bad magic (not a FSREPLAY file)");
}

TEST(SnapshotTest, UnsupportedVersionIsReported) {
  std::string bytes = saved(used_buffer());
  bytes[8] = 7;  // version is the little-endian u32 after the magic
  EXPECT_EQ(load_error(bytes),
            "replay snapshot: version 7 is not supported (this build reads versions 1 and 2)");
}

TEST(SnapshotTest, FlippedBitIsReportedAsBadChecksum) {
  const ReplayBuffer b = used_buffer();
  std::string bytes = saved(b);
  // Lowest mantissa byte of object 0's pose.x in record 0: still a valid
  // transition, only the checksum can tell.
  const std::size_t pose_x = first_record_offset(b) + 8 + 8 + 4 + 4 + 4 + 3 * 8;
  bytes[pose_x] = static_cast<char>(bytes[pose_x] ^ 1);
  EXPECT_EQ(load_error(bytes), "replay snapshot: bad checksum");
  std::string tail = saved(b);
  tail.back() = static_cast<char>(tail.back() ^ 0x10);
  EXPECT_EQ(load_error(tail), "replay snapshot: bad checksum");
}

TEST(SnapshotTest, InvalidRecordIsReportedWithItsIndex) {
  const ReplayBuffer b = used_buffer();
  std::string bytes = saved(b);
  const std::size_t kind = first_record_offset(b) + 8 + 8 + 4 + 4;  // object 0's shape kind
  bytes[kind] = 99;
  EXPECT_EQ(load_error(bytes),
            "replay snapshot: record 0 is invalid: state.objects[0].shape.kind 99 is no shape");
}

TEST(SnapshotTest, FailedLoadLeavesTheBufferUnchanged) {
  ReplayBuffer b = used_buffer();
  const Transition oldest = b.at(0);
  const BufferStats before = b.stats();
  std::string bytes = saved(ReplayBuffer(small_options()));
  bytes.pop_back();
  std::istringstream in(bytes);
  EXPECT_THROW(b.load(in), SnapshotError);
  EXPECT_EQ(b.at(0), oldest);
  EXPECT_EQ(b.stats().inserts, before.inserts);
  EXPECT_EQ(b.stats().samples, before.samples);
}

// ArbitraryTD3's press actions need version 2; buffers without any keep
// writing version 1 (readable by earlier builds).
TEST(SnapshotTest, PressRecordsRoundTripAsVersion2AndPlainOnesStayVersion1) {
  ReplayBuffer b(small_options());
  Transition plain = make_transition(1);
  Transition press = make_transition(2);
  press.action.is_press = true;
  press.action.chosen.object = -1;  // the pad hit no object
  press.action.press = {{0.05, -0.03}, 0.08, 1.25};
  b.insert(plain);
  EXPECT_EQ(saved(b)[8], 1);
  b.insert(press);
  const std::string bytes = saved(b);
  EXPECT_EQ(bytes[8], 2);
  ReplayBuffer restored(small_options());
  std::istringstream in(bytes);
  restored.load(in);
  ASSERT_EQ(restored.size(), 2u);
  EXPECT_EQ(restored.at(0), plain);
  EXPECT_EQ(restored.at(1), press);
  EXPECT_EQ(restored.at(1).action.press.point.y, -0.03);
}

}  // namespace
}  // namespace flatslide
