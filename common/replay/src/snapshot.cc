// ReplayBuffer::save / load: the versioned binary snapshot (format in
// replay_buffer.h).
#include <cstring>

#include "binary_io.h"
#include "flatslide/replay_buffer.h"

namespace flatslide {
namespace {

using replay_io::Reader;
using replay_io::Writer;

constexpr char kMagic[8] = {'F', 'S', 'R', 'E', 'P', 'L', 'A', 'Y'};
// Version 1: records without the press fields. Version 2 (ArbitraryTD3's
// press-and-drag actions): every record ends with u8 is_press and, when set,
// 4 x f64 press (point.x, point.y, distance, angle). save() writes version 1
// when no record is a press (byte-identical to earlier builds, readable by
// them), version 2 otherwise; load() reads both.
constexpr uint32_t kVersionPlain = 1;
constexpr uint32_t kVersionPress = 2;
constexpr std::size_t kMaxRngText = 1 << 16;  // bytes; mt19937_64 needs about 6 KB

void write_state(Writer& w, const StateRecord& s) {
  w.f64(s.table.size_x);
  w.f64(s.table.size_y);
  for (bool g : s.table.graspable) w.flag(g);
  w.u32(static_cast<uint32_t>(s.objects.size()));
  for (const ObjectRecord& o : s.objects) {
    w.i32(static_cast<int32_t>(o.shape.kind));
    w.f64(o.shape.size_a);
    w.f64(o.shape.size_b);
    w.f64(o.shape.thickness);
    w.f64(o.pose.x);
    w.f64(o.pose.y);
    w.f64(o.pose.yaw);
    w.f64(o.z);
    w.f64(o.tilt);
    w.flag(o.fell);
    w.flag(o.target);
  }
}

void write_press(Writer& w, const ActionRecord& a) {
  w.flag(a.is_press);
  if (!a.is_press) return;
  w.f64(a.press.point.x);
  w.f64(a.press.point.y);
  w.f64(a.press.distance);
  w.f64(a.press.angle);
}

void read_press(Reader& r, ActionRecord& a) {
  a.is_press = r.flag("press flag");
  if (!a.is_press) return;
  a.press.point.x = r.f64("press");
  a.press.point.y = r.f64("press");
  a.press.distance = r.f64("press");
  a.press.angle = r.f64("press");
}

void write_transition(Writer& w, const Transition& t, uint32_t version) {
  write_state(w, t.state);
  w.i32(t.action.chosen.object);
  w.f64(t.action.chosen.distance);
  w.f64(t.action.chosen.angle);
  w.f64(t.action.executed_distance);
  w.flag(t.action.executed);
  w.f64(t.reward.total);
  w.f64(t.reward.sparse);
  w.f64(t.reward.extra);
  w.i32(t.reward.newly_graspable);
  write_state(w, t.next);
  w.i32(t.n_steps);
  w.f64(t.n_step_return);
  w.f64(t.discount);
  w.flag(t.terminal);
  w.flag(t.truncated);
  w.u64(t.episode_id);
  w.i32(t.step);
  w.i32(t.actor_id);
  w.flag(t.from_demo_state);
  if (version >= kVersionPress) write_press(w, t.action);
}

void read_state(Reader& r, StateRecord& s) {
  s.table.size_x = r.f64("table size");
  s.table.size_y = r.f64("table size");
  for (bool& g : s.table.graspable) g = r.flag("table graspable flags");
  const uint32_t n = r.u32("object count");
  if (n > static_cast<uint32_t>(kMaxObjects)) {
    throw SnapshotError("replay snapshot: a state has " + std::to_string(n) + " objects (at most " +
                        std::to_string(kMaxObjects) + ")");
  }
  s.objects.resize(n);
  for (ObjectRecord& o : s.objects) {
    o.shape.kind = static_cast<ShapeKind>(r.i32("shape kind"));
    o.shape.size_a = r.f64("shape");
    o.shape.size_b = r.f64("shape");
    o.shape.thickness = r.f64("shape");
    o.pose.x = r.f64("pose");
    o.pose.y = r.f64("pose");
    o.pose.yaw = r.f64("pose");
    o.z = r.f64("object z");
    o.tilt = r.f64("object tilt");
    o.fell = r.flag("object fell flag");
    o.target = r.flag("object target flag");
  }
}

void read_transition(Reader& r, Transition& t, uint32_t version) {
  read_state(r, t.state);
  t.action.chosen.object = r.i32("action");
  t.action.chosen.distance = r.f64("action");
  t.action.chosen.angle = r.f64("action");
  t.action.executed_distance = r.f64("action");
  t.action.executed = r.flag("action executed flag");
  t.reward.total = r.f64("reward");
  t.reward.sparse = r.f64("reward");
  t.reward.extra = r.f64("reward");
  t.reward.newly_graspable = r.i32("reward");
  read_state(r, t.next);
  t.n_steps = r.i32("n_steps");
  t.n_step_return = r.f64("n_step_return");
  t.discount = r.f64("discount");
  t.terminal = r.flag("terminal flag");
  t.truncated = r.flag("truncated flag");
  t.episode_id = r.u64("episode id");
  t.step = r.i32("step");
  t.actor_id = r.i32("actor id");
  t.from_demo_state = r.flag("from_demo_state flag");
  if (version >= kVersionPress) read_press(r, t.action);
}

uint32_t read_header(Reader& r) {
  char magic[8];
  r.bytes(magic, 8, "magic");
  if (std::memcmp(magic, kMagic, 8) != 0) {
    throw SnapshotError("replay snapshot: bad magic (not a FSREPLAY file)");
  }
  const uint32_t version = r.u32("version");
  if (version != kVersionPlain && version != kVersionPress) {
    throw SnapshotError("replay snapshot: version " + std::to_string(version) +
                        " is not supported (this build reads versions 1 and 2)");
  }
  return version;
}

}  // namespace

void ReplayBuffer::save(std::ostream& out) const {
  Writer w(out);
  w.bytes(kMagic, 8);
  bool press = false;
  for (const Transition& t : items_) press = press || t.action.is_press;
  const uint32_t version = press ? kVersionPress : kVersionPlain;
  w.u32(version);
  const RateLimiterCounters& c = limiter_.counters();
  w.i64(c.inserts);
  w.i64(c.deletes);
  w.i64(c.samples);
  w.text(rng_.state());
  w.u64(items_.size());
  for (const Transition& t : items_) write_transition(w, t, version);
  const uint64_t hash = w.hash();
  w.u64(hash);
  if (!out) throw std::runtime_error("ReplayBuffer::save: the stream failed");
}

void ReplayBuffer::load(std::istream& in) {
  Reader r(in);
  const uint32_t version = read_header(r);
  RateLimiterCounters c;
  c.inserts = r.i64("rate limiter counters");
  c.deletes = r.i64("rate limiter counters");
  c.samples = r.i64("rate limiter counters");
  ReplayRng rng(0);
  const std::string rng_text = r.text(kMaxRngText, "generator state");
  const uint64_t count = r.u64("record count");
  std::deque<Transition> items;
  std::size_t bytes = 0;
  for (uint64_t i = 0; i < count; ++i) {
    Transition& t = items.emplace_back();
    read_transition(r, t, version);
    if (std::string e = validate(t); !e.empty()) {
      throw SnapshotError("replay snapshot: record " + std::to_string(i) + " is invalid: " + e);
    }
    bytes += approx_bytes(t);
  }
  const uint64_t expected = r.hash();
  if (r.u64("checksum") != expected) throw SnapshotError("replay snapshot: bad checksum");
  try {
    rng.set_state(rng_text);
    if (c.inserts - c.deletes != static_cast<int64_t>(count)) {
      throw std::invalid_argument("counters say " + std::to_string(c.inserts - c.deletes) +
                                  " items, the snapshot holds " + std::to_string(count));
    }
    limiter_.set_counters(c);
  } catch (const std::invalid_argument& e) {
    throw SnapshotError(std::string("replay snapshot: ") + e.what());
  }
  // Commit (nothing below throws).
  rng_ = rng;
  items_ = std::move(items);
  bytes_ = bytes;
  evict_over_caps();
}

}  // namespace flatslide
