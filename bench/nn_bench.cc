// Speed of flatslide_nn on the learner's per-object workload, one thread.
//
// Networks (float32): actor 64 -> 256 -> 256 -> 2 (tanh), twin critics
// (64 + 2) -> 256 -> 256 -> 1, and a target copy of each. One learner update
// on a minibatch of 256 states x 9 objects = 2304 columns:
//   target:  a' = actor_t(s'), y = r + gamma * min(Q1_t, Q2_t)(s', a')
//   critic:  MSE(Q_i(s, a), y) backward for both critics, clip, Adam
//   actor:   -mean Q1(s, actor(s)) backward through Q1 into the actor, Adam
//   polyak:  soft update of the three target networks
// Also: actor inference on 9 objects (one decision), and minor page faults
// per update (should be ~0 after warm-up: buffers are reused). Phase times
// are wall clock; the update is given as wall and process CPU time (the
// latter is less disturbed by other processes on a shared machine).
//
// Usage: nn_bench --help     (last line: one JSON object)
#include <sys/resource.h>
#include <time.h>

#include <cstdio>
#include <random>
#include <string>

#include "flatslide/cli.h"
#include "flatslide/nn/optim.h"
#include "flatslide/nn/sequential.h"

namespace flatslide::nn {
namespace {

using M = Mat<float>;

double now_s() {
  timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

double cpu_s() {
  timespec ts;
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

long minor_faults() {
  rusage u;
  getrusage(RUSAGE_SELF, &u);
  return u.ru_minflt;
}

struct Options {
  int updates = 20;
  int batch = 256 * 9;
};

struct Phases {
  double target = 0, critic = 0, actor = 0, polyak = 0;
};

struct Learner {
  Sequential<float> actor, actor_t, q1, q2, q1_t, q2_t;
  Adam<float> actor_opt, q_opt1, q_opt2;
  M s, a, r, sa, sa2, sa_pi, y, grad, dq;

  Learner(int batch, std::mt19937_64& rng)
      : actor(make_mlp<float>({.in = 64, .hidden = {256, 256}, .out = 2, .tanh_output = true})),
        actor_t(make_mlp<float>({.in = 64, .hidden = {256, 256}, .out = 2, .tanh_output = true})),
        q1(make_mlp<float>({.in = 66, .hidden = {256, 256}, .out = 1})),
        q2(make_mlp<float>({.in = 66, .hidden = {256, 256}, .out = 1})),
        q1_t(make_mlp<float>({.in = 66, .hidden = {256, 256}, .out = 1})),
        q2_t(make_mlp<float>({.in = 66, .hidden = {256, 256}, .out = 1})),
        actor_opt(actor.params(), {.lr = 3e-4}),
        q_opt1(q1.params(), {.lr = 3e-4}),
        q_opt2(q2.params(), {.lr = 3e-4}) {
    actor.init(1), q1.init(2), q2.init(3);
    soft_update(actor_t, actor, /*tau=*/1.0);
    soft_update(q1_t, q1, /*tau=*/1.0);
    soft_update(q2_t, q2, /*tau=*/1.0);
    std::normal_distribution<float> n(0.f, 1.f);
    auto fill = [&](M& m, int rows) {
      m.resize(rows, batch);
      for (Eigen::Index i = 0; i < m.size(); ++i) m.data()[i] = n(rng);
    };
    fill(s, 64), fill(a, 2), fill(r, 1), fill(sa, 66), fill(sa2, 66);
    sa.topRows(64) = s;
    sa.bottomRows(2) = a;
    sa_pi = sa;
    y.resize(1, batch);
    dq = M::Constant(1, batch, -1.0f / batch);
  }

  void update(Phases& ph) {
    double t0 = now_s();
    sa2.bottomRows(2) = actor_t.forward(sa2.topRows(64));
    y = r +
        0.99f * q1_t.forward(sa2).cwiseMin(q2_t.forward(sa2));  // q2_t overwrites nothing of q1_t
    double t1 = now_s();
    critic_step(q1, q_opt1);
    critic_step(q2, q_opt2);
    double t2 = now_s();
    sa_pi.bottomRows(2) = actor.forward(s);
    q1.forward(sa_pi);
    CMap<float> dx = q1.backward(dq);
    actor.zero_grad();
    actor.backward(dx.bottomRows(2));
    clip_grad_norm(actor.params(), 10.0);
    actor_opt.step();
    double t3 = now_s();
    soft_update(actor_t, actor, 0.005);
    soft_update(q1_t, q1, 0.005);
    soft_update(q2_t, q2, 0.005);
    double t4 = now_s();
    ph.target += t1 - t0, ph.critic += t2 - t1, ph.actor += t3 - t2, ph.polyak += t4 - t3;
  }

  void critic_step(Sequential<float>& q, Adam<float>& opt) {
    mse_loss<float>(q.forward(sa), y, grad);
    q.zero_grad();
    q.backward(grad, /*need_dx=*/false);
    clip_grad_norm(q.params(), 10.0);
    opt.step();
  }
};

double inference_us(Sequential<float>& actor, int calls) {
  M obs = M::Random(64, 9);
  float sink = 0;
  const double t0 = now_s();
  for (int i = 0; i < calls; ++i) sink += actor.forward(obs)(0, 0);
  const double dt = now_s() - t0;
  if (sink == 12345.f) std::puts("");  // keep the loop
  return 1e6 * dt / calls;
}

int run(const Options& o) {
  std::mt19937_64 rng(7);
  Learner l(o.batch, rng);
  Phases warm;
  for (int i = 0; i < 3; ++i) l.update(warm);
  Phases ph;
  const long f0 = minor_faults();
  const double t0 = now_s(), c0 = cpu_s();
  for (int i = 0; i < o.updates; ++i) l.update(ph);
  const double ms = 1e3 * (now_s() - t0) / o.updates;
  const double cpu_ms = 1e3 * (cpu_s() - c0) / o.updates;
  const double faults = double(minor_faults() - f0) / o.updates;
  const double inf_us = inference_us(l.actor, 2000);
  auto per = [&](double s) { return 1e3 * s / o.updates; };
  std::printf("batch %d columns, %d timed updates, 1 thread\n", o.batch, o.updates);
  std::printf("learner update      %8.2f ms wall, %.2f ms CPU  (%.1f updates/s)\n", ms, cpu_ms,
              1e3 / ms);
  std::printf("  target Q          %8.2f ms\n", per(ph.target));
  std::printf("  critic fwd+bwd+Adam x2 %5.2f ms\n", per(ph.critic));
  std::printf("  actor fwd+bwd+Adam %7.2f ms\n", per(ph.actor));
  std::printf("  polyak x3         %8.2f ms\n", per(ph.polyak));
  std::printf("actor inference, 9 objects: %.1f us\n", inf_us);
  std::printf("minor page faults per update: %.2f\n", faults);
  std::printf(
      "{\"bench\":\"nn\",\"batch\":%d,\"update_ms\":%.3f,\"update_cpu_ms\":%.3f,"
      "\"target_ms\":%.3f,"
      "\"critic_ms\":%.3f,\"actor_ms\":%.3f,\"polyak_ms\":%.3f,"
      "\"inference9_us\":%.2f,\"faults_per_update\":%.2f}\n",
      o.batch, ms, cpu_ms, per(ph.target), per(ph.critic), per(ph.actor), per(ph.polyak), inf_us,
      faults);
  return 0;
}

void declare(cli::Parser& p, Options& o) {
  p.option("--updates", o.updates, "N", "timed updates").min(1);
  p.option("--batch", o.batch, "B", "columns per update").min(1);
}

}  // namespace
}  // namespace flatslide::nn

int main(int argc, char** argv) {
  using namespace flatslide;
  nn::Options o;
  cli::Parser p("nn_bench",
                "Times one learner update of per-object MLPs (actor and twin critics with\n"
                "targets) on B columns, one thread; last line is JSON.");
  nn::declare(p, o);
  return cli::run_main(p, argc, argv, [&] { return nn::run(o); });
}
