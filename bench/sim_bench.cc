// Speed and accuracy of the sliding primitive.
//
// Speed: CPU seconds per primitive (single thread) with the default
// settings on random scenes of 3, 6 and 9 objects, random primitives.
// Accuracy: every primitive is replayed from the same start state with a
// 1 ms timestep, 100 solver iterations and no sleeping (the reference); the
// object position error after the primitive and the disagreements on which
// objects fell are reported: the largest deviation of any object, the
// largest of the pressed object alone (the one the policy moves), and the
// 95th percentile over all objects (the largest is one chaotic chain
// collision's: objects shoved by shoved objects).
//
// Usage: sim_bench --help
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <algorithm>
#include <vector>
#include <optional>
#include <random>
#include <string>

#include "cpu_time.h"
#include "flatslide/app_config.h"
#include "flatslide/cli.h"
#include "flatslide/scenegen.h"
#include "flatslide/simulator.h"

namespace flatslide {
namespace {

// Flags over the config's physics and pusher; unset: the config's value.
struct Overrides {
  std::optional<double> timestep, wake, tolerance, drag_speed, drag_accel;
  std::optional<bool> sleep, vertex;
  std::optional<int> iterations;
};

struct Options {
  int scenes = 6;
  int primitives = 5;
  uint64_t seed = 7;
  int only_objects = 0;   // 3, 6 or 9: measure that count only (0 = all three)
  bool reference = true;  // replay every primitive on the 1 ms reference
  std::string config;     // "" = the default config
  Overrides set;
  AppConfig app;  // the settings under test: the config file, then the overrides
};

struct Figures {
  double cpu_s = 0;
  int primitives = 0;
  int steps = 0;
  double max_dev_mm = 0;
  double pressed_max_dev_mm = 0;  // of the object the primitive pressed
  std::vector<double> devs_mm;    // every object's, for the percentile
  double sum_dev_mm = 0;
  int dev_count = 0;
  int fall_mismatches = 0;
  double solver_iterations = 0;
  int max_contacts = 0;
  double contacts = 0;
};

// The q-quantile of values (nearest rank; 0 when empty).
double percentile(std::vector<double> values, double q) {
  if (values.empty()) return 0;
  std::sort(values.begin(), values.end());
  const size_t rank = static_cast<size_t>(std::ceil(q * values.size()));
  return values[std::clamp<size_t>(rank, 1, values.size()) - 1];
}

// The same primitive settings, integrated accurately.
SimConfig reference_config(SimConfig c) {
  c.physics.timestep = 0.001;
  c.physics.solver_iterations = 100;
  c.physics.sleep_far_objects = false;
  c.physics.vertex_table_contacts = false;
  return c;
}

// Compares the default run with the reference from the same start state.
void compare(const std::vector<ObjectState>& fast, const std::vector<ObjectState>& ref,
             int pressed, Figures& f) {
  for (size_t i = 0; i < fast.size(); ++i) {
    if (fast[i].fell != ref[i].fell) ++f.fall_mismatches;
    if (fast[i].fell || ref[i].fell) continue;
    const double dev = 1000 * std::hypot(fast[i].pose.x - ref[i].pose.x,
                                         fast[i].pose.y - ref[i].pose.y);
    if (std::getenv("SIM_BENCH_VERBOSE") && dev > 3) {
      std::fprintf(stderr, "  object %zu deviates %.2f mm (fast %.4f %.4f %.3f z %.4f, ref %.4f %.4f %.3f z %.4f)\n",
                   i, dev, fast[i].pose.x, fast[i].pose.y, fast[i].pose.yaw, fast[i].z,
                   ref[i].pose.x, ref[i].pose.y, ref[i].pose.yaw, ref[i].z);
    }
    f.max_dev_mm = std::max(f.max_dev_mm, dev);
    if (static_cast<int>(i) == pressed) f.pressed_max_dev_mm = std::max(f.pressed_max_dev_mm, dev);
    f.devs_mm.push_back(dev);
    f.sum_dev_mm += dev;
    ++f.dev_count;
  }
}

Figures run(int n_objects, const Options& o) {
  Figures f;
  std::mt19937_64 rng(o.seed + n_objects);
  std::uniform_real_distribution<double> dist(0.02, 0.15), angle(-M_PI, M_PI);
  const SimConfig& config = o.app.sim;
  for (int s = 0; s < o.scenes; ++s) {
    const Scene scene = random_scene(o.app.table, config.workspace, o.app.scenes,
                                     n_objects, std::max(1, n_objects / 3),
                                     o.seed * 1000 + n_objects * 100 + s);
    Simulator sim(config, scene);
    Simulator ref(reference_config(config), scene);
    for (int p = 0; p < o.primitives; ++p) {
      std::vector<int> candidates;
      for (int i = 0; i < n_objects; ++i) {
        if (!sim.object_states()[i].fell) candidates.push_back(i);
      }
      if (candidates.empty()) break;
      const SlideAction a{candidates[rng() % candidates.size()], dist(rng), angle(rng)};
      const SimState start = sim.save();
      const double t0 = cpu_seconds();
      const PrimitiveReport r = sim.slide(a);
      f.cpu_s += cpu_seconds() - t0;
      if (!r.executed) continue;
      ++f.primitives;
      f.steps += r.mj_steps;
      f.solver_iterations += r.mean_solver_iterations * r.mj_steps;
      f.max_contacts = std::max(f.max_contacts, r.max_contacts);
      f.contacts += r.mean_contacts * r.mj_steps;
      if (std::getenv("SIM_BENCH_VERBOSE")) {
        std::fprintf(stderr,
                     "n=%d scene %d primitive %d: object %d d %.3f theta %.2f cpu %.2f ms "
                     "steps %d iters %.1f contacts %.1f\n",
                     n_objects, s, p, a.object, a.distance, a.angle,
                     1000 * (cpu_seconds() - t0), r.mj_steps, r.mean_solver_iterations,
                     r.mean_contacts);
      }
      if (!o.reference) continue;
      ref.restore(start);
      ref.slide(a);
      compare(sim.object_states(), ref.object_states(), a.object, f);
    }
  }
  return f;
}

constexpr const char* kDescription =
    "Primitives per CPU second at 3/6/9 objects and the deviation of the\n"
    "default physics from a 1 ms reference; last line is JSON.";

void declare(cli::Parser& p, Options& o) {
  Overrides& v = o.set;
  p.option("--config", o.config, "FILE", "the settings under test")
      .shows_default("deploy/config/default.yaml");
  p.option("--scenes", o.scenes, "N", "random scenes per object count");
  p.option("--primitives", o.primitives, "M", "random primitives per scene");
  p.option("--seed", o.seed, "S", "scenes and primitives");
  p.option("--only", o.only_objects, "3|6|9", "one object count (the others print null)")
      .one_of({"3", "6", "9"}).shows_default("all three");
  p.option("--reference", o.reference, "0|1",
           "0: no accuracy replay (for profiling the fast settings alone; accuracy "
           "prints null)");
  p.option("--timestep", v.timestep, "S", "overrides physics.timestep");
  p.option("--sleep", v.sleep, "0|1", "overrides physics.sleep_far_objects");
  p.option("--vertex", v.vertex, "0|1", "overrides physics.vertex_table_contacts");
  p.option("--wake", v.wake, "M", "overrides physics.wake_distance");
  p.option("--tolerance", v.tolerance, "T", "overrides physics.solver_tolerance");
  p.option("--iterations", v.iterations, "N", "overrides physics.solver_iterations");
  p.option("--drag-speed", v.drag_speed, "M_S", "overrides pusher.drag_speed");
  p.option("--drag-accel", v.drag_accel, "M_S2", "overrides pusher.drag_accel");
}

template <class T, class U>
void apply(const std::optional<T>& flag, U& field) {
  if (flag) field = *flag;
}

// The config file's settings with the flags' overrides.
AppConfig settings(const Options& o) {
  AppConfig app = load_app_config(o.config.empty() ? default_app_config_path() : o.config);
  PhysicsConfig& ph = app.sim.physics;
  apply(o.set.timestep, ph.timestep), apply(o.set.sleep, ph.sleep_far_objects);
  apply(o.set.vertex, ph.vertex_table_contacts), apply(o.set.wake, ph.wake_distance);
  apply(o.set.tolerance, ph.solver_tolerance), apply(o.set.iterations, ph.solver_iterations);
  apply(o.set.drag_speed, app.sim.pusher.drag_speed);
  apply(o.set.drag_accel, app.sim.pusher.drag_accel);
  return app;
}

}  // namespace
}  // namespace flatslide

namespace flatslide {
namespace {
int run_bench(Options& o) {
  o.app = settings(o);
  double rate[3] = {};
  Figures total;
  const int counts[3] = {3, 6, 9};
  for (int c = 0; c < 3; ++c) {
    if (o.only_objects != 0 && o.only_objects != counts[c]) continue;
    const Figures f = run(counts[c], o);
    rate[c] = f.primitives / f.cpu_s;
    std::printf("n=%d: %d primitives, %.1f ms CPU each, %.0f steps each (%.1f solver "
                "iterations, %.1f contacts, at most %d), %.1f/s",
                counts[c], f.primitives, 1000 * f.cpu_s / f.primitives,
                double(f.steps) / f.primitives, f.solver_iterations / f.steps, f.contacts / f.steps, f.max_contacts,
                rate[c]);
    if (o.reference) {
      std::printf("; max dev %.2f mm (pressed object %.2f mm, 95th percentile %.2f mm), mean "
                  "%.3f mm, fall mismatches %d",
                  f.max_dev_mm, f.pressed_max_dev_mm, percentile(f.devs_mm, 0.95),
                  f.sum_dev_mm / std::max(1, f.dev_count), f.fall_mismatches);
    }
    std::printf("\n");
    total.max_dev_mm = std::max(total.max_dev_mm, f.max_dev_mm);
    total.pressed_max_dev_mm = std::max(total.pressed_max_dev_mm, f.pressed_max_dev_mm);
    total.devs_mm.insert(total.devs_mm.end(), f.devs_mm.begin(), f.devs_mm.end());
    total.sum_dev_mm += f.sum_dev_mm;
    total.dev_count += f.dev_count;
    total.fall_mismatches += f.fall_mismatches;
  }
  // Counts not measured (--only) and accuracy not measured (--reference 0)
  // print null.
  auto figure = [](bool measured, double v, const char* format) {
    char text[32] = "null";
    if (measured) std::snprintf(text, sizeof(text), format, v);
    return std::string(text);
  };
  std::string rates[3];
  for (int c = 0; c < 3; ++c) {
    rates[c] = figure(o.only_objects == 0 || o.only_objects == counts[c], rate[c], "%.1f");
  }
  std::printf("{\"primitives_per_cpu_s_n3\": %s, \"primitives_per_cpu_s_n6\": %s, "
              "\"primitives_per_cpu_s_n9\": %s, \"max_dev_mm\": %s, \"mean_dev_mm\": %s, "
              "\"fall_mismatches\": %s, \"pressed_max_dev_mm\": %s, \"p95_dev_mm\": %s}\n",
              rates[0].c_str(), rates[1].c_str(), rates[2].c_str(),
              figure(o.reference, total.max_dev_mm, "%.3f").c_str(),
              figure(o.reference, total.sum_dev_mm / std::max(1, total.dev_count), "%.4f").c_str(),
              figure(o.reference, total.fall_mismatches, "%.0f").c_str(),
              figure(o.reference, total.pressed_max_dev_mm, "%.3f").c_str(),
              figure(o.reference, percentile(total.devs_mm, 0.95), "%.3f").c_str());
  return 0;
}
}  // namespace
}  // namespace flatslide

int main(int argc, char** argv) {
  using namespace flatslide;
  Options o;
  cli::Parser p("sim_bench", kDescription);
  declare(p, o);
  return cli::run_main(p, argc, argv, [&] { return run_bench(o); });
}
