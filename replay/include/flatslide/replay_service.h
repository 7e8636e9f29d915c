// The replay service's core: the train buffer B_t and the demo buffer B_d
// behind the learner-replay protocol. Plain C++: replay/src/main.cc moves
// its messages over DDS; tests call it directly. Not thread-safe (the
// process is single-threaded).
//
// Inserts. A received batch is checked for its place in its actor's
// sequence ((actor_id, incarnation, sequence): a gap is counted as lost
// batches, a repeat is dropped as a duplicate) and queued; drain() moves
// queued transitions into B_t while the rate limiter allows (Reverb's
// samples-per-insert contract, rate_limiter.h). accepting() turns false
// when the queue reaches pending_limit: actors pause until it clears (the
// replay's status says so). A batch arriving at a full queue is still taken
// (nothing is dropped silently); the queue's hard cap is 2 x pending_limit,
// beyond which the oldest queued transitions are dropped and counted.
//
// Samples. A request gets a reply with exactly batch_size transitions
// (MixedSampler: a demo_fraction share from B_d) or a status saying why
// not (kNotReady below min_size_to_sample, kRetry when the limiter holds
// sampling back).
#pragma once

#include <cstdint>
#include <deque>
#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "flatslide/mixed_sampler.h"
#include "flatslide/protocol.h"
#include "flatslide/replay_buffer.h"

namespace flatslide {

struct ReplayServiceConfig {
  std::size_t pending_limit = 4096;   // transitions queued before actors are asked to pause
};

class ReplayService {
 public:
  // Throws std::invalid_argument naming a bad field of either config.
  ReplayService(const ReplayConfig& replay, const ReplayServiceConfig& service);

  // Demonstrations for B_d (Algorithm 1 line 4). Invalid ones are counted
  // as rejected and skipped.
  void add_demonstrations(std::vector<Transition> transitions);
  // A batch from an actor (see the header comment). batch.demo puts its
  // transitions into B_d directly. Returns "" or a sentence for the log
  // about a gap (lost batches) or a repeat.
  std::string receive(const protocol::TransitionBatch& batch);
  // Moves queued transitions into B_t while the rate limiter allows;
  // returns how many.
  std::size_t drain();
  protocol::SampleReply sample(const protocol::SampleRequest& request);

  bool accepting() const { return pending_.size() < config_.pending_limit; }

  // What this process received from each actor id (since start; not part
  // of snapshots): for comparing with what the actors published.
  struct ActorTally {
    uint32_t actor_id = 0;
    uint64_t batches = 0, transitions = 0;
  };
  std::vector<ActorTally> tallies() const;
  protocol::ReplayFigures figures() const;

  // Snapshot into `dir` (train.replay, demo.replay, service.txt), written
  // to dir.tmp, fsynced and renamed over dir (write_directory_atomically):
  // a crash or power loss mid-write leaves the previous snapshot usable.
  // Queued transitions are drained into the snapshot's queue file too
  // (pending.replay), so nothing received is lost.
  void save(const std::filesystem::path& dir) const;
  // Loads a snapshot written by save() (dir.old when dir is missing after a
  // crash between the renames); throws SnapshotError or
  // std::runtime_error naming the file.
  void load(const std::filesystem::path& dir);

 private:
  struct Sequence {
    uint64_t incarnation = 0;
    uint64_t next = 0;
  };
  std::map<uint32_t, ActorTally> tallies_;
  ReplayConfig replay_config_;
  ReplayServiceConfig config_;
  ReplayBuffer train_, demo_;
  MixedSampler sampler_;
  std::deque<Transition> pending_;
  std::map<uint32_t, Sequence> sequences_;  // per actor id
  uint64_t lost_ = 0, duplicates_ = 0, rejected_ = 0;
};

}  // namespace flatslide
