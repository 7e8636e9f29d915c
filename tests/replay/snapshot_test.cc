#include <gtest/gtest.h>

#include <bit>
#include <cstdint>
#include <sstream>
#include <string>
#include <vector>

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
            "replay snapshot: version 7 is not supported (this build reads versions 1 to 3)");
  bytes[8] = 0;
  EXPECT_EQ(load_error(bytes),
            "replay snapshot: version 0 is not supported (this build reads versions 1 to 3)");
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

TEST(SnapshotTest, EveryFieldRoundTripsInVersion3) {
  ReplayBuffer b(small_options());
  const Transition full = testing::every_field_transition();
  const Transition terminal = testing::with_terminal(full);
  b.insert(full);
  b.insert(terminal);
  const std::string bytes = saved(b);
  EXPECT_EQ(bytes[8], 3);
  ReplayBuffer restored(small_options());
  std::istringstream in(bytes);
  restored.load(in);
  ASSERT_EQ(restored.size(), 2u);
  EXPECT_EQ(restored.at(0), full);
  EXPECT_EQ(restored.at(1), terminal);
  // operator== is the oracle: spot-check fields that drifted before.
  EXPECT_EQ(restored.at(0).reward.fall, -0.5);
  EXPECT_EQ(restored.at(0).reward.shaping, 0.125);
  EXPECT_EQ(restored.at(0).action.press.point.y, -0.027);
}

// Snapshots written before version 3 (transition_fields.h), by a writer of
// their layout spelled out here, independent of snapshot.cc.
class LegacyWriter {
 public:
  void raw(const void* p, std::size_t n) {
    const char* c = static_cast<const char*>(p);
    for (std::size_t i = 0; i < n; ++i) hash_ = (hash_ ^ static_cast<uint8_t>(c[i])) * 1099511628211ull;
    out_.append(c, n);
  }
  void u64(uint64_t v) {
    for (int i = 0; i < 8; ++i) u8(static_cast<uint8_t>(v >> (8 * i)));
  }
  void u32(uint32_t v) {
    for (int i = 0; i < 4; ++i) u8(static_cast<uint8_t>(v >> (8 * i)));
  }
  void u8(uint8_t v) { raw(&v, 1); }
  void f64(double v) { u64(std::bit_cast<uint64_t>(v)); }
  void state(const StateRecord& s) {
    f64(s.table.size_x);
    f64(s.table.size_y);
    for (bool g : s.table.graspable) u8(g);
    u32(static_cast<uint32_t>(s.objects.size()));
    for (const ObjectRecord& o : s.objects) {
      u32(static_cast<uint32_t>(o.shape.kind));
      for (double v : {o.shape.size_a, o.shape.size_b, o.shape.thickness, o.pose.x, o.pose.y,
                       o.pose.yaw, o.z, o.tilt}) {
        f64(v);
      }
      u8(o.fell);
      u8(o.target);
    }
  }
  void record(const Transition& t, uint32_t version) {
    state(t.state);
    u32(static_cast<uint32_t>(t.action.chosen.object));
    for (double v : {t.action.chosen.distance, t.action.chosen.angle, t.action.executed_distance}) f64(v);
    u8(t.action.executed);
    for (double v : {t.reward.total, t.reward.sparse, t.reward.extra}) f64(v);
    u32(static_cast<uint32_t>(t.reward.newly_graspable));
    state(t.next);
    u32(static_cast<uint32_t>(t.n_steps));
    f64(t.n_step_return);
    f64(t.discount);
    u8(t.terminal);
    u8(t.truncated);
    u64(t.episode_id);
    u32(static_cast<uint32_t>(t.step));
    u32(static_cast<uint32_t>(t.actor_id));
    u8(t.from_demo_state);
    if (version < 2) return;
    u8(t.action.is_press);
    if (!t.action.is_press) return;
    for (double v : {t.action.press.point.x, t.action.press.point.y, t.action.press.distance,
                     t.action.press.angle}) {
      f64(v);
    }
  }
  // A whole snapshot of `items`: counters inserts = count, none evicted or sampled.
  std::string snapshot(const std::vector<Transition>& items, uint32_t version) {
    raw("FSREPLAY", 8);
    u32(version);
    u64(items.size());
    u64(0);
    u64(0);
    const std::string rng = ReplayBuffer(small_options()).rng().state();
    u32(static_cast<uint32_t>(rng.size()));
    raw(rng.data(), rng.size());
    u64(items.size());
    for (const Transition& t : items) record(t, version);
    u64(hash_);
    return out_;
  }

 private:
  std::string out_;
  uint64_t hash_ = 14695981039346656037ull;
};

// What a version 1 or 2 snapshot gives back: the fields it never stored at
// their defaults.
Transition without_fall_and_shaping(Transition t) {
  t.reward.fall = 0;
  t.reward.shaping = 0;
  return t;
}

std::vector<Transition> load_all(const std::string& bytes) {
  ReplayBuffer b(small_options());
  std::istringstream in(bytes);
  b.load(in);
  std::vector<Transition> out;
  for (std::size_t i = 0; i < b.size(); ++i) out.push_back(b.at(i));
  return out;
}

TEST(SnapshotTest, LoadsVersion1) {
  Transition full = testing::every_field_transition();
  full.action.is_press = false;
  full.action.press = {};
  const Transition terminal = testing::with_terminal(full);
  const std::vector<Transition> got = load_all(LegacyWriter().snapshot({full, terminal}, 1));
  ASSERT_EQ(got.size(), 2u);
  EXPECT_EQ(got[0], without_fall_and_shaping(full));
  EXPECT_EQ(got[1], without_fall_and_shaping(terminal));
}

TEST(SnapshotTest, LoadsVersion2WithPressAndPlainRecords) {
  const Transition press = testing::every_field_transition();
  const Transition plain = make_transition(7, 3);
  const std::vector<Transition> got = load_all(LegacyWriter().snapshot({press, plain}, 2));
  ASSERT_EQ(got.size(), 2u);
  EXPECT_EQ(got[0], without_fall_and_shaping(press));
  EXPECT_EQ(got[1], plain);
}

TEST(SnapshotTest, Version2RecordCutInItsPressFieldsIsTruncated) {
  std::string bytes = LegacyWriter().snapshot({testing::every_field_transition()}, 2);
  bytes.resize(bytes.size() - 8 - 1);  // the checksum and the press angle's last byte
  EXPECT_NE(load_error(bytes).find("truncated while reading press"), std::string::npos)
      << load_error(bytes);
}

}  // namespace
}  // namespace flatslide
