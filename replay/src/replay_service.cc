#include "flatslide/replay_service.h"

#include <fstream>
#include <stdexcept>

#include "flatslide/atomic_dir.h"

namespace flatslide {

namespace {
constexpr int kServiceFileVersion = 1;

ReplayConfig checked(const ReplayConfig& c) {
  if (const std::string why = validate(c); !why.empty()) throw std::invalid_argument(why);
  return c;
}

void write_buffer(const ReplayBuffer& b, const std::filesystem::path& path) {
  std::ofstream out(path, std::ios::binary);
  b.save(out);
  if (!out.flush()) throw std::runtime_error("cannot write " + path.string());
}

void read_buffer(ReplayBuffer& b, const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read " + path.string());
  try {
    b.load(in);
  } catch (const SnapshotError& e) {
    throw SnapshotError(path.string() + ": " + e.what());
  }
}
}  // namespace

ReplayService::ReplayService(const ReplayConfig& replay, const ReplayServiceConfig& service)
    : replay_config_(checked(replay)), config_(service),
      train_(train_buffer_options(replay)), demo_(demo_buffer_options(replay)),
      sampler_(train_, demo_, replay.demo_fraction) {
  if (service.pending_limit < 1) {
    throw std::invalid_argument("replay_service.pending_limit must be >= 1");
  }
}

void ReplayService::add_demonstrations(std::vector<Transition> transitions) {
  for (Transition& t : transitions) {
    if (!validate(t).empty()) {
      ++rejected_;
      continue;
    }
    demo_.insert(std::move(t));
  }
}

std::string ReplayService::receive(const protocol::TransitionBatch& batch) {
  Sequence& seq = sequences_[batch.actor_id];
  if (seq.incarnation != batch.incarnation) {
    seq = {batch.incarnation, 0};  // a (re)started actor
  }
  const std::string who = "actor " + std::to_string(batch.actor_id) + " (incarnation " +
                          std::to_string(batch.incarnation) + ")";
  if (batch.sequence < seq.next) {
    ++duplicates_;
    return who + ": batch " + std::to_string(batch.sequence) + " received again, dropped";
  }
  std::string note;
  if (batch.sequence > seq.next) {
    lost_ += batch.sequence - seq.next;
    note = who + ": " + std::to_string(batch.sequence - seq.next) + " batches lost (expected " +
           std::to_string(seq.next) + ", received " + std::to_string(batch.sequence) + ")";
  }
  seq.next = batch.sequence + 1;
  ActorTally& tally = tallies_[batch.actor_id];
  tally.actor_id = batch.actor_id;
  ++tally.batches;
  tally.transitions += batch.transitions.size();
  if (batch.demo) {
    add_demonstrations(batch.transitions);
    return note;
  }
  for (const Transition& t : batch.transitions) {
    if (!validate(t).empty()) {
      ++rejected_;
      continue;
    }
    pending_.push_back(t);
  }
  while (pending_.size() > 2 * config_.pending_limit) {
    pending_.pop_front();
    ++rejected_;  // counted with the rejected: received but never stored
  }
  return note;
}

std::size_t ReplayService::drain() {
  std::size_t moved = 0;
  while (!pending_.empty() && train_.can_insert(1)) {
    train_.insert(std::move(pending_.front()));
    pending_.pop_front();
    ++moved;
  }
  return moved;
}

protocol::SampleReply ReplayService::sample(const protocol::SampleRequest& request) {
  protocol::SampleReply reply;
  reply.learner_id = request.learner_id;
  reply.request_id = request.request_id;
  const std::size_t n = request.batch_size;
  if (int64_t(train_.size()) < train_.limiter().config().min_size_to_sample) {
    reply.status = protocol::SampleStatus::kNotReady;
  } else if (!sampler_.can_sample(n)) {
    reply.status = protocol::SampleStatus::kRetry;
  } else {
    const BatchSplit split = sampler_.sample(n, reply.transitions);
    reply.demo_count = static_cast<uint32_t>(split.demo);
    reply.status = protocol::SampleStatus::kOk;
  }
  reply.figures = figures();
  return reply;
}

std::vector<ReplayService::ActorTally> ReplayService::tallies() const {
  std::vector<ActorTally> out;
  for (const auto& [id, t] : tallies_) out.push_back(t);
  return out;
}

protocol::ReplayFigures ReplayService::figures() const {
  protocol::ReplayFigures f;
  f.train_size = train_.size();
  f.demo_size = demo_.size();
  f.train_bytes = train_.bytes();
  f.demo_bytes = demo_.bytes();
  f.inserts = train_.limiter().counters().inserts;
  f.samples = train_.limiter().counters().samples;
  f.pending = pending_.size();
  f.lost_batches = lost_;
  f.duplicate_batches = duplicates_;
  f.rejected_transitions = rejected_;
  return f;
}

void ReplayService::save(const std::filesystem::path& dir) const {
  write_directory_atomically(dir, [&](const std::filesystem::path& tmp) {
    write_buffer(train_, tmp / "train.replay");
    write_buffer(demo_, tmp / "demo.replay");
    ReplayBuffer queue(plain_buffer_options(pending_.size()));
    for (const Transition& t : pending_) queue.insert(t);
    write_buffer(queue, tmp / "pending.replay");
    std::ofstream out(tmp / "service.txt");
    out.precision(17);
    out << "version " << kServiceFileVersion << "\ncarry " << sampler_.carry() << "\nlost "
        << lost_ << "\nduplicates " << duplicates_ << "\nrejected " << rejected_
        << "\nsequences " << sequences_.size() << "\n";
    for (const auto& [id, s] : sequences_) {
      out << id << ' ' << s.incarnation << ' ' << s.next << "\n";
    }
    if (!out.flush()) throw std::runtime_error("cannot write " + (tmp / "service.txt").string());
  });
}

void ReplayService::load(const std::filesystem::path& dir_in) {
  // Everything is read into locals first and committed at the end, so a
  // snapshot that fails anywhere leaves the service as it was.
  const std::filesystem::path dir = readable_directory(dir_in);  // dir.old after a crash
  const std::filesystem::path text = dir / "service.txt";
  std::ifstream in(text);
  const auto fail = [&](const std::string& what) {
    throw std::runtime_error(text.string() + ": " + what);
  };
  if (!in) fail("cannot read (no replay snapshot?)");
  std::string key;
  int version = 0;
  double carry = 0;
  std::size_t n = 0;
  uint64_t lost = 0, duplicates = 0, rejected = 0;
  if (!(in >> key >> version) || key != "version" || version != kServiceFileVersion) {
    fail("expected 'version 1'");
  }
  if (!(in >> key >> carry) || key != "carry") fail("expected 'carry'");
  if (!(in >> key >> lost) || key != "lost") fail("expected 'lost'");
  if (!(in >> key >> duplicates) || key != "duplicates") fail("expected 'duplicates'");
  if (!(in >> key >> rejected) || key != "rejected") fail("expected 'rejected'");
  if (!(in >> key >> n) || key != "sequences" || n > 100000) fail("expected 'sequences'");
  std::map<uint32_t, Sequence> sequences;
  for (std::size_t i = 0; i < n; ++i) {
    uint32_t id = 0;
    Sequence s;
    if (!(in >> id >> s.incarnation >> s.next)) fail("truncated sequences");
    sequences[id] = s;
  }
  ReplayBuffer train(train_.options()), demo(demo_.options());
  read_buffer(train, dir / "train.replay");
  read_buffer(demo, dir / "demo.replay");
  ReplayBuffer queue(plain_buffer_options(2 * config_.pending_limit));
  read_buffer(queue, dir / "pending.replay");
  // Commit (nothing below throws but allocation).
  lost_ = lost;
  duplicates_ = duplicates;
  rejected_ = rejected;
  sequences_ = std::move(sequences);
  train_ = std::move(train);
  demo_ = std::move(demo);
  pending_.clear();
  for (std::size_t i = 0; i < queue.size(); ++i) pending_.push_back(queue.at(i));
  sampler_.set_carry(carry);
}

}  // namespace flatslide
