// Seeded messages and equality for the transport tests.
#include "test_util.h"

#include <tuple>

namespace flatslide::transport::test {
namespace {

double uniform(std::mt19937_64& rng, double lo, double hi) {
  return std::uniform_real_distribution<double>(lo, hi)(rng);
}

ObjectRecord random_object(std::mt19937_64& rng, bool target) {
  ObjectRecord o;
  o.shape.kind = kAllShapeKinds[rng() % kAllShapeKinds.size()];
  o.shape.size_a = uniform(rng, 0.03, 0.12);   // m
  o.shape.size_b = uniform(rng, 0.03, 0.12);   // m
  o.shape.thickness = uniform(rng, 0.01, 0.02);  // m
  o.pose = {uniform(rng, -0.2, 0.2), uniform(rng, -0.16, 0.16), uniform(rng, -3.14, 3.14)};
  o.z = uniform(rng, 0.005, 0.01);
  o.tilt = uniform(rng, 0, 0.05);
  o.target = target;
  return o;
}

}  // namespace

Transition random_transition(std::mt19937_64& rng, int objects) {
  Transition t;
  for (int i = 0; i < objects; ++i) t.state.objects.push_back(random_object(rng, i == 0));
  t.next = t.state;
  for (ObjectRecord& o : t.next.objects) o.pose.x += uniform(rng, -0.01, 0.01);
  t.next.objects.back().fell = true;
  t.state.table.graspable = {true, false, true, true};
  t.next.table = t.state.table;
  t.action.chosen = {static_cast<int>(rng() % objects), uniform(rng, 0.02, 0.15), uniform(rng, -3, 3)};
  t.action.executed_distance = t.action.chosen.distance * 0.9;
  t.action.executed = true;
  t.reward = {-1.0, -1.0, -0.5, uniform(rng, -1, 1), 0.1 / 3, 1};
  t.n_steps = 3;
  t.n_step_return = uniform(rng, -3, 0);
  t.discount = 0.99 * 0.99 * 0.99;
  t.truncated = true;
  t.episode_id = rng();
  t.step = 4;
  t.actor_id = 2;
  t.from_demo_state = true;
  return t;
}

protocol::TransitionBatch random_batch(std::mt19937_64& rng, int transitions, int objects) {
  protocol::TransitionBatch b;
  b.actor_id = 3;
  b.incarnation = rng();
  b.sequence = 17;
  b.demo = true;
  for (int i = 0; i < transitions; ++i) b.transitions.push_back(random_transition(rng, objects));
  return b;
}

protocol::WeightsPacket random_weights(std::mt19937_64& rng, std::size_t bytes, uint64_t version) {
  protocol::WeightsPacket w;
  w.version = version;
  w.learner_updates = 1000 * static_cast<int64_t>(version);
  w.architecture = "setnet-128-v1";
  w.blob.resize(bytes);
  for (char& c : w.blob) c = static_cast<char>(rng());
  w.checksum = protocol::fnv1a64(w.blob);
  return w;
}

protocol::SampleReply random_reply(std::mt19937_64& rng, uint32_t learner, int transitions, int objects) {
  protocol::SampleReply r;
  r.learner_id = learner;
  r.request_id = rng() % 1000;
  r.status = protocol::SampleStatus::kOk;
  r.demo_count = 1;
  for (int i = 0; i < transitions; ++i) r.transitions.push_back(random_transition(rng, objects));
  r.figures = {1, 2, 3, 4, 5, 6, 7, 8, 9, 10};
  return r;
}

bool same(const protocol::TransitionBatch& a, const protocol::TransitionBatch& b) {
  return std::tie(a.actor_id, a.incarnation, a.sequence, a.demo) ==
             std::tie(b.actor_id, b.incarnation, b.sequence, b.demo) &&
         a.transitions == b.transitions;
}

bool same(const protocol::EpisodeResult& a, const protocol::EpisodeResult& b) {
  return std::tie(a.actor_id, a.incarnation, a.episode_id, a.objects, a.targets, a.success, a.actions, a.fell,
                  a.from_demo_state, a.end, a.weights_version, a.curriculum_version, a.episode_return,
                  a.greedy) ==
         std::tie(b.actor_id, b.incarnation, b.episode_id, b.objects, b.targets, b.success, b.actions, b.fell,
                  b.from_demo_state, b.end, b.weights_version, b.curriculum_version, b.episode_return,
                  b.greedy);
}

bool same(const protocol::WeightsPacket& a, const protocol::WeightsPacket& b) {
  return std::tie(a.version, a.learner_updates, a.architecture, a.blob, a.checksum) ==
         std::tie(b.version, b.learner_updates, b.architecture, b.blob, b.checksum);
}

bool same(const protocol::CurriculumBroadcast& a, const protocol::CurriculumBroadcast& b) {
  const CurriculumState &x = a.state, &y = b.state;
  return a.version == b.version &&
         std::tie(x.mu, x.paper_targets, x.zeta, x.epsilon, x.delta, x.episodes, x.window_objects,
                  x.window_successes, x.rng) == std::tie(y.mu, y.paper_targets, y.zeta, y.epsilon, y.delta,
                                                         y.episodes, y.window_objects, y.window_successes, y.rng);
}

bool same(const protocol::SampleRequest& a, const protocol::SampleRequest& b) {
  return std::tie(a.learner_id, a.request_id, a.batch_size) == std::tie(b.learner_id, b.request_id, b.batch_size);
}

bool same(const protocol::SampleReply& a, const protocol::SampleReply& b) {
  const protocol::ReplayFigures &f = a.figures, &g = b.figures;
  return std::tie(a.learner_id, a.request_id, a.status, a.demo_count, a.transitions) ==
             std::tie(b.learner_id, b.request_id, b.status, b.demo_count, b.transitions) &&
         std::tie(f.train_size, f.demo_size, f.train_bytes, f.demo_bytes, f.inserts, f.samples, f.pending,
                  f.lost_batches, f.duplicate_batches, f.rejected_transitions) ==
             std::tie(g.train_size, g.demo_size, g.train_bytes, g.demo_bytes, g.inserts, g.samples, g.pending,
                      g.lost_batches, g.duplicate_batches, g.rejected_transitions);
}

bool same(const protocol::Command& a, const protocol::Command& b) {
  return std::tie(a.kind, a.id, a.directory) == std::tie(b.kind, b.id, b.directory);
}

bool same(const protocol::StatusReport& a, const protocol::StatusReport& b) {
  return std::tie(a.process, a.id, a.incarnation, a.uptime_s, a.values, a.note) ==
         std::tie(b.process, b.id, b.incarnation, b.uptime_s, b.values, b.note);
}

bool same(const protocol::EvalReport& a, const protocol::EvalReport& b) {
  return std::tie(a.weights_version, a.learner_updates, a.suite, a.episodes, a.success_rate, a.mean_actions,
                  a.falls) == std::tie(b.weights_version, b.learner_updates, b.suite, b.episodes, b.success_rate,
                                       b.mean_actions, b.falls);
}

}  // namespace flatslide::transport::test
