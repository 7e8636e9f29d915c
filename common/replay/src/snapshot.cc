// ReplayBuffer::save / load: the versioned binary snapshot (format in
// replay_buffer.h).
#include <array>
#include <cstring>
#include <string_view>

#include "binary_io.h"
#include "flatslide/replay_buffer.h"
#include "flatslide/transition_fields.h"
#include "snapshot_legacy.h"

namespace flatslide {
namespace {

using replay_io::Reader;
using replay_io::Writer;

constexpr char kMagic[8] = {'F', 'S', 'R', 'E', 'P', 'L', 'A', 'Y'};
// Version 3: every field of transition_fields.h (src/snapshot_legacy.h reads
// versions 1 and 2). save() always writes version 3: builds from before it
// cannot read the files it writes.
constexpr uint32_t kVersion = 3;
constexpr std::size_t kMaxRngText = 1 << 16;  // bytes; mt19937_64 needs about 6 KB

// The names of the lists in record order. A version 3 file holds exactly
// these fields: when the lists change, the file layout changes with them.
#define FLATSLIDE_NAME(name, member) #name ","
#define FLATSLIDE_FLAG_NAME(octet, bit, member) #bit ","
constexpr std::string_view kLayout =
    FLATSLIDE_STATE_VALUES(FLATSLIDE_NAME) FLATSLIDE_OBJECT_VALUES(FLATSLIDE_NAME)
        FLATSLIDE_OBJECT_FLAGS(FLATSLIDE_FLAG_NAME) FLATSLIDE_TRANSITION_VALUES(FLATSLIDE_NAME)
            FLATSLIDE_TRANSITION_FLAGS(FLATSLIDE_FLAG_NAME);
#undef FLATSLIDE_NAME
#undef FLATSLIDE_FLAG_NAME

// fnv1a(kLayout) of version 3.
constexpr uint64_t kLayoutV3 = 0xfa35a17e9e0c8331ull;

constexpr uint64_t fnv1a(std::string_view s) {
  uint64_t h = replay_io::kFnvOffset;
  for (char c : s) h = (h ^ static_cast<uint8_t>(c)) * replay_io::kFnvPrime;
  return h;
}
static_assert(fnv1a(kLayout) == kLayoutV3,
              "the fields of transition_fields.h changed, so version 3 snapshots would be misread: "
              "give the new layout a new kVersion, keep a reader for version 3 (snapshot_legacy.h) "
              "and set kLayoutV3 to the new fingerprint");

// One encoding per member type (a member of another type does not compile).
template <class T>
void put(Writer&, const T&) = delete;
void put(Writer& w, double v) { w.f64(v); }
void put(Writer& w, int v) { w.i32(v); }
void put(Writer& w, uint64_t v) { w.u64(v); }
void put(Writer& w, bool v) { w.flag(v); }
void put(Writer& w, ShapeKind v) { w.i32(static_cast<int32_t>(v)); }
void put(Writer& w, const std::array<bool, 4>& v) {
  for (bool b : v) w.flag(b);
}

void get(Reader& r, double& v, const char* what) { v = r.f64(what); }
void get(Reader& r, int& v, const char* what) { v = r.i32(what); }
void get(Reader& r, uint64_t& v, const char* what) { v = r.u64(what); }
void get(Reader& r, bool& v, const char* what) { v = r.flag(what); }
// Unknown kinds are left to validate(), which names the record.
void get(Reader& r, ShapeKind& v, const char* what) { v = static_cast<ShapeKind>(r.i32(what)); }
void get(Reader& r, std::array<bool, 4>& v, const char* what) {
  for (bool& b : v) b = r.flag(what);
}

// Each function below names its record `rec`.
#define FLATSLIDE_PUT(name, member) put(w, rec.member);
#define FLATSLIDE_PUT_FLAG(octet, bit, member) put(w, rec.member);
#define FLATSLIDE_GET(name, member) get(r, rec.member, #name);
#define FLATSLIDE_GET_FLAG(octet, bit, member) get(r, rec.member, #bit);

void write_object(Writer& w, const ObjectRecord& rec) {
  FLATSLIDE_OBJECT_VALUES(FLATSLIDE_PUT)
  FLATSLIDE_OBJECT_FLAGS(FLATSLIDE_PUT_FLAG)
}

void write_state(Writer& w, const StateRecord& rec) {
  FLATSLIDE_STATE_VALUES(FLATSLIDE_PUT)
  w.u32(static_cast<uint32_t>(rec.objects.size()));
  for (const ObjectRecord& o : rec.objects) write_object(w, o);
}

void read_object(Reader& r, ObjectRecord& rec) {
  FLATSLIDE_OBJECT_VALUES(FLATSLIDE_GET)
  FLATSLIDE_OBJECT_FLAGS(FLATSLIDE_GET_FLAG)
}

void read_state(Reader& r, StateRecord& rec) {
  FLATSLIDE_STATE_VALUES(FLATSLIDE_GET)
  const uint32_t n = r.u32("object count");
  if (n > static_cast<uint32_t>(kMaxObjects)) {
    throw SnapshotError("replay snapshot: a state has " + std::to_string(n) + " objects (at most " +
                        std::to_string(kMaxObjects) + ")");
  }
  rec.objects.resize(n);
  for (ObjectRecord& o : rec.objects) read_object(r, o);
}

// Record: state, next, then the Transition lists in order.
void write_transition(Writer& w, const Transition& rec) {
  write_state(w, rec.state);
  write_state(w, rec.next);
  FLATSLIDE_TRANSITION_VALUES(FLATSLIDE_PUT)
  FLATSLIDE_TRANSITION_FLAGS(FLATSLIDE_PUT_FLAG)
}

void read_transition(Reader& r, Transition& rec, uint32_t version) {
  if (version < kVersion) {
    replay_io::legacy::read_transition(r, rec, version);
    return;
  }
  read_state(r, rec.state);
  read_state(r, rec.next);
  FLATSLIDE_TRANSITION_VALUES(FLATSLIDE_GET)
  FLATSLIDE_TRANSITION_FLAGS(FLATSLIDE_GET_FLAG)
}

#undef FLATSLIDE_PUT
#undef FLATSLIDE_PUT_FLAG
#undef FLATSLIDE_GET
#undef FLATSLIDE_GET_FLAG

uint32_t read_header(Reader& r) {
  char magic[8];
  r.bytes(magic, 8, "magic");
  if (std::memcmp(magic, kMagic, 8) != 0) {
    throw SnapshotError("replay snapshot: bad magic (not a FSREPLAY file)");
  }
  const uint32_t version = r.u32("version");
  if (version < replay_io::legacy::kVersionPlain || version > kVersion) {
    throw SnapshotError("replay snapshot: version " + std::to_string(version) +
                        " is not supported (this build reads versions 1 to 3)");
  }
  return version;
}

}  // namespace

void ReplayBuffer::save(std::ostream& out) const {
  Writer w(out);
  w.bytes(kMagic, 8);
  w.u32(kVersion);
  const RateLimiterCounters& c = limiter_.counters();
  w.i64(c.inserts);
  w.i64(c.deletes);
  w.i64(c.samples);
  w.text(rng_.state());
  w.u64(items_.size());
  for (const Transition& t : items_) write_transition(w, t);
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
