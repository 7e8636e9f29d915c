// The messages between the processes of the distributed system (actor,
// replay, learner, evaluator, monitor), as plain C++ types. The process
// cores know only these; common/transport carries them over Fast DDS
// (idl/flatslide.idl) and rejects what fails validate() below.
//
// Topics (transport.h names them; QoS in deploy/dds/profiles.xml):
//   transitions   TransitionBatch     actors -> replay
//   episodes      EpisodeResult       actors -> learner (curriculum), monitor
//   weights       WeightsPacket       learner -> actors, evaluator, bridge (late joiners get the last)
//   curriculum    CurriculumBroadcast learner -> actors (late joiners get the last)
//   sample_request SampleRequest      learner -> replay
//   sample_reply/<learner id> SampleReply  replay -> that learner only
//   command       Command             learner -> replay (checkpoint a snapshot), run_local -> all (stop)
//   status        StatusReport        every process, once a second (heartbeat)
//   eval          EvalReport          evaluator -> monitor, learner
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "flatslide/curriculum.h"
#include "flatslide/transition.h"

namespace flatslide::protocol {

// Every message carries it; a receiver drops any other value. 2: the
// transition carries the press-and-drag fields (idl/flatslide.idl), so a
// process of an older build is refused instead of misread.
inline constexpr uint32_t kProtocolVersion = 2;
// Absurd-length guards (a receiver drops a message above them).
inline constexpr std::size_t kMaxBatchTransitions = 4096;
inline constexpr std::size_t kMaxWeightsBytes = std::size_t{64} << 20;
inline constexpr std::size_t kMaxStatusValues = 64;
inline constexpr std::size_t kMaxText = 4096;

// FNV-1a, 64 bit: the checksum of weight blobs.
uint64_t fnv1a64(std::string_view bytes);

// A batch of transitions from one actor. (actor_id, incarnation, sequence)
// makes loss and duplication detectable: sequence counts from 0 within an
// incarnation (a random number drawn at process start, so a restarted
// actor's new sequence is not mistaken for duplicates).
struct TransitionBatch {
  uint32_t actor_id = 0;
  uint64_t incarnation = 0;
  uint64_t sequence = 0;
  bool demo = false;             // for the demo buffer B_d (expert demonstrations)
  std::vector<Transition> transitions;
};

// The outcome of one finished episode.
struct EpisodeResult {
  uint32_t actor_id = 0;
  uint64_t incarnation = 0;
  uint64_t episode_id = 0;       // per actor incarnation, from 0
  int objects = 0;
  int targets = 0;
  bool success = false;
  int actions = 0;               // env steps taken
  bool fell = false;
  bool from_demo_state = false;  // started from a state on a demonstration trajectory
  std::string end;               // episode_end_name(): success, fell, step_limit, unstable
  uint64_t weights_version = 0;  // the weights the actor acted with (0: none yet, random)
  uint64_t curriculum_version = 0;
  double episode_return = 0;     // sum of rewards, undiscounted
  bool greedy = false;           // acted without exploration: measures the curriculum's zeta
};

// The policy and Q weights the actors need (weights_codec.h packs them).
struct WeightsPacket {
  uint64_t version = 0;          // 1, 2, ... per publish of one learner run
  int64_t learner_updates = 0;   // the learner's update count when packed
  std::string architecture;      // must equal the receiver's (weights_codec.h)
  std::string blob;              // the packed networks
  uint64_t checksum = 0;         // fnv1a64(blob)
};

// The curriculum controller's state, for the actors' episode plans.
struct CurriculumBroadcast {
  uint64_t version = 0;          // 1, 2, ... per publish
  CurriculumState state;         // window_* and rng left empty: the learner's own
};

struct SampleRequest {
  uint32_t learner_id = 0;
  uint64_t request_id = 0;       // increasing per learner
  uint32_t batch_size = 0;       // 1 .. kMaxBatchTransitions
};

enum class SampleStatus : uint8_t {
  kOk = 0,        // transitions holds batch_size transitions
  kRetry = 1,     // the rate limiter says not yet (too few inserts since the last samples)
  kNotReady = 2,  // fewer than min_size_to_sample transitions stored
};

// Replay figures, in every reply and in the replay's status.
struct ReplayFigures {
  uint64_t train_size = 0, demo_size = 0;     // transitions stored
  uint64_t train_bytes = 0, demo_bytes = 0;   // approx_bytes()
  int64_t inserts = 0, samples = 0;           // train buffer counters
  uint64_t pending = 0;                       // received, waiting for the rate limiter
  uint64_t lost_batches = 0, duplicate_batches = 0, rejected_transitions = 0;
};

struct SampleReply {
  uint32_t learner_id = 0;
  uint64_t request_id = 0;
  SampleStatus status = SampleStatus::kRetry;
  uint32_t demo_count = 0;        // the first demo_count transitions came from B_d
  std::vector<Transition> transitions;
  ReplayFigures figures;
};

struct Command {
  enum class Kind : uint8_t { kCheckpoint = 0, kStop = 1 };
  Kind kind = Kind::kCheckpoint;
  uint64_t id = 0;               // increasing per sender
  std::string directory;         // kCheckpoint: where the replay writes its snapshot
};

// A heartbeat: who, how long up, and named figures for the progress line.
struct StatusReport {
  std::string process;           // "actor", "replay", "learner", "evaluator"
  uint32_t id = 0;
  uint64_t incarnation = 0;
  double uptime_s = 0;
  std::vector<std::pair<std::string, double>> values;
  std::string note;              // a short human sentence ("running on weights v12, learner silent 30 s")
};

struct EvalReport {
  uint64_t weights_version = 0;
  int64_t learner_updates = 0;
  std::string suite;             // suite name (r3, ...)
  int episodes = 0;
  double success_rate = 0;       // fraction
  double mean_actions = 0;
  int falls = 0;
};

// Empty when the message may be used, else a sentence naming the first bad
// field: non-finite numbers, absurd lengths, invalid transitions (with the
// transition's index), a checksum that does not match, an empty
// architecture, batch sizes of 0, unknown enum values.
std::string validate(const TransitionBatch& m);
std::string validate(const EpisodeResult& m);
std::string validate(const WeightsPacket& m);
std::string validate(const CurriculumBroadcast& m);
std::string validate(const SampleRequest& m);
std::string validate(const SampleReply& m);
std::string validate(const Command& m);
std::string validate(const StatusReport& m);
std::string validate(const EvalReport& m);

}  // namespace flatslide::protocol
