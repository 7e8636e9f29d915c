// The four baselines behind the Agent interface (agent.h): determinism,
// checkpoint round trips, padding and masking of the flat baselines.
#include <gtest/gtest.h>

#include <limits>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "flatslide/agent.h"
#include "flatslide/app_config.h"
#include "flatslide/flat_state.h"
#include "flatslide/observation.h"
#include "flatslide/pdqn_agent.h"
#include "flatslide/random.h"
#include "flatslide/random_policy.h"
#include "flatslide/recorder.h"
#include "flatslide/scenegen.h"

namespace flatslide {
namespace {

const Algorithm kBaselines[] = {Algorithm::kPdqn, Algorithm::kMpdqn, Algorithm::kQtd3,
                                Algorithm::kArbitraryTd3};

AgentConfig small_config(Algorithm a, int max_objects = 4) {
  AgentConfig c;
  c.algorithm = a;
  c.td3.actor = {{32, 32}, {32}, false};
  c.td3.critic = {{32, 32}, {32}, false};
  c.baseline = {max_objects, {32, 32}, {32, 32}};
  return c;
}

std::unique_ptr<Agent> make(const AgentConfig& c) {
  const AppConfig app;
  return make_agent(c, ObservationConfig{}, app.sim.workspace, app.task, app.sim.primitive);
}

Scene scene(int objects, uint64_t seed) {
  const AppConfig app;
  return random_scene(app.table, app.sim.workspace, app.scenes, objects, 1, seed);
}

// The scene's objects resting at their poses.
std::vector<ObjectState> object_states_of(const Scene& s) {
  std::vector<ObjectState> out;
  for (const ObjectSpec& o : s.objects) out.push_back({o.pose, o.shape.thickness / 2, 0, false});
  return out;
}

// Slide and press transitions of random 2- and 3-object episodes (once).
const std::vector<Transition>& transitions() {
  static const std::vector<Transition> all = [] {
    const AppConfig app;
    SlideEnv env({app.sim, app.task, app.reward});
    RandomPolicy random(3);
    EpisodeRecorder recorder(1, 0.95);
    std::mt19937_64 rng(4);
    std::vector<Transition> out;
    for (int e = 0; out.size() < 24; ++e) {
      env.reset(scene(2 + e % 2, 100 + e));
      recorder.begin(env, {uint64_t(e), 0, false});
      for (int step = 0; step < 4 && !env.done(); ++step) {
        if (step % 2 == 0) {
          const SlideAction a = random.act(env);
          recorder.observe(a, env.step(a));
        } else {
          const PressAction p{{0.2 * uniform01(rng) - 0.1, 0.2 * uniform01(rng) - 0.1}, 0.05, 1.0};
          recorder.observe(p, env.step(p));
        }
      }
      recorder.finish();
      for (const Transition& t : recorder.transitions()) out.push_back(t);
      recorder.clear_output();
    }
    return out;
  }();
  return all;
}

// Slide transitions only (what every agent but ArbitraryTD3 may be fed;
// a press that hit no object has no executed object).
std::vector<Transition> batch_for(Algorithm a) {
  std::vector<Transition> out;
  for (const Transition& t : transitions()) {
    if (a == Algorithm::kArbitraryTd3 || !t.action.is_press || t.action.chosen.object >= 0) {
      Transition u = t;
      if (a != Algorithm::kArbitraryTd3) u.action.is_press = false;  // read as a slide
      out.push_back(u);
    }
  }
  return out;
}

// Every file of a checkpoint directory, concatenated in name order.
std::string checkpoint_bytes(Agent& agent, const std::string& dir) {
  std::filesystem::remove_all(dir);
  agent.save(dir);
  std::vector<std::filesystem::path> files;
  for (const auto& e : std::filesystem::directory_iterator(dir)) files.push_back(e.path());
  std::sort(files.begin(), files.end());
  std::string all;
  for (const auto& f : files) {
    std::ifstream in(f, std::ios::binary);
    std::stringstream ss;
    ss << in.rdbuf();
    all += f.filename().string() + ":" + ss.str();
  }
  return all;
}

std::string tmp(const std::string& name) { return ::testing::TempDir() + "/flatslide_bl_" + name; }

class BaselineTest : public ::testing::TestWithParam<Algorithm> {};

TEST_P(BaselineTest, SameSeedGivesIdenticalWeightsAfterUpdates) {
  const std::vector<Transition> batch = batch_for(GetParam());
  auto run = [&](const std::string& dir) {
    auto agent = make(small_config(GetParam()));
    std::mt19937_64 rng(9);
    for (int i = 0; i < 4; ++i) {
      const UpdateStats s = agent->update(batch, rng);
      EXPECT_TRUE(std::isfinite(s.critic_loss) && std::isfinite(s.actor_loss));
    }
    EXPECT_EQ(agent->updates(), 4);
    return checkpoint_bytes(*agent, dir);
  };
  const std::string name(algorithm_name(GetParam()));
  EXPECT_EQ(run(tmp(name + "_a")), run(tmp(name + "_b")));
}

TEST_P(BaselineTest, SaveLoadRoundTripContinuesIdentically) {
  const std::vector<Transition> batch = batch_for(GetParam());
  const std::string dir = tmp(std::string(algorithm_name(GetParam())) + "_ckpt");
  auto a = make(small_config(GetParam()));
  std::mt19937_64 rng(2);
  for (int i = 0; i < 3; ++i) a->update(batch, rng);
  std::filesystem::remove_all(dir);
  a->save(dir);
  auto b = make(small_config(GetParam()));
  b->load(dir);
  EXPECT_EQ(b->updates(), 3);
  std::mt19937_64 ra(5), rb(5);
  a->update(batch, ra);
  b->update(batch, rb);
  EXPECT_EQ(checkpoint_bytes(*a, dir + "_a"), checkpoint_bytes(*b, dir + "_b"));
  const AppConfig app;
  SlideEnv env({app.sim, app.task, app.reward});
  env.reset(scene(3, 7));
  std::mt19937_64 r1(1), r2(1);
  const AgentAction x = a->act(env, {}, r1), y = b->act(env, {}, r2);
  EXPECT_EQ(x.slide.object, y.slide.object);
  EXPECT_EQ(x.slide.distance, y.slide.distance);
  EXPECT_EQ(x.press.has_value(), GetParam() == Algorithm::kArbitraryTd3);
  if (x.press) {
    EXPECT_EQ(x.press->point.x, y.press->point.x);
  }
}

TEST_P(BaselineTest, LoadingAnotherAlgorithmsCheckpointFails) {
  const Algorithm other =
      GetParam() == Algorithm::kPdqn ? Algorithm::kArbitraryTd3 : Algorithm::kPdqn;
  const std::string dir = tmp(std::string(algorithm_name(GetParam())) + "_other");
  std::filesystem::remove_all(dir);
  make(small_config(other))->save(dir);
  EXPECT_ANY_THROW(make(small_config(GetParam()))->load(dir));
}

class SkippedStepTest : public ::testing::TestWithParam<Algorithm> {};

// A non-finite target (a NaN return) makes a non-finite gradient: the step
// is skipped and counted, never silent; a clean batch skips none.
TEST_P(SkippedStepTest, ANonFiniteGradientIsCountedAsASkippedStep) {
  std::vector<Transition> batch = batch_for(GetParam());
  auto agent = make(small_config(GetParam()));
  std::mt19937_64 rng(9);
  EXPECT_EQ(agent->update(batch, rng).skipped_steps, 0);
  batch[0].n_step_return = std::numeric_limits<double>::quiet_NaN();
  EXPECT_GE(agent->update(batch, rng).skipped_steps, 1);
}

const Algorithm kAll[] = {Algorithm::kPerObjectTd3, Algorithm::kPdqn, Algorithm::kMpdqn,
                          Algorithm::kQtd3, Algorithm::kArbitraryTd3};
INSTANTIATE_TEST_SUITE_P(All, SkippedStepTest, ::testing::ValuesIn(kAll),
                         [](const auto& info) { return std::string(algorithm_name(info.param)); });

INSTANTIATE_TEST_SUITE_P(All, BaselineTest, ::testing::ValuesIn(kBaselines),
                         [](const auto& info) { return std::string(algorithm_name(info.param)); });

TEST(AlgorithmNameTest, EveryNameParsesBack) {
  for (Algorithm a : {Algorithm::kPerObjectTd3, Algorithm::kPdqn, Algorithm::kMpdqn, Algorithm::kQtd3,
                      Algorithm::kArbitraryTd3}) {
    EXPECT_EQ(parse_algorithm(algorithm_name(a)), a);
  }
  EXPECT_FALSE(parse_algorithm("dqn").has_value());
}

// observation.ego_coverage reaches the network input: the same masks hold
// area fractions instead of 0 / 1, and the object features do not change.
TEST(ObservationTest, CoverageMasksReachTheColumns) {
  const AppConfig app;
  ObservationConfig binary;
  binary.ego_coverage = false;  // centre inside: 0 / 1 (the default is coverage)
  ObservationConfig coverage;
  coverage.ego_coverage = true;
  ObservationBuilder a(binary, app.sim.workspace, app.task);
  ObservationBuilder b(coverage, app.sim.workspace, app.task);
  ASSERT_EQ(a.object_dim(), b.object_dim());
  const Scene s = scene(4, 12);
  std::vector<float> xa(4 * a.object_dim()), xb(4 * b.object_dim());
  a.build(s, object_states_of(s), xa.data());
  b.build(s, object_states_of(s), xb.data());
  int fractional = 0;
  for (int j = 0; j < 4; ++j) {
    for (int i = 0; i < a.object_dim(); ++i) {
      const float va = xa[j * a.object_dim() + i], vb = xb[j * b.object_dim() + i];
      if (i < kObjectFeatureSize) {
        ASSERT_EQ(va, vb) << "feature " << i << " of object " << j;
        continue;
      }
      ASSERT_TRUE(va == 0.0f || va == 1.0f);
      ASSERT_GE(vb, 0.0f);
      ASSERT_LE(vb, 1.0f);
      fractional += vb > 0.0f && vb < 1.0f ? 1 : 0;
    }
  }
  EXPECT_GT(fractional, 10);
}

TEST(FlatStateTest, PaddedSlotsAreZeroAndNeverSlidable) {
  const AppConfig app;
  ObservationBuilder obs(ObservationConfig{}, app.sim.workspace, app.task);
  FlatStateBuilder flat(obs, 5);
  const Scene s = scene(2, 11);
  std::vector<float> x(flat.dim(), 7.0f), slidable(5, 7.0f);
  EXPECT_EQ(flat.build(s, object_states_of(s), x.data(), slidable.data()), 2);
  for (int j = 0; j < 5; ++j) {
    const float* slot = x.data() + j * flat.slot_dim();
    EXPECT_EQ(slot[flat.slot_dim() - 1], j < 2 ? 1.0f : 0.0f) << "presence of slot " << j;
    if (j >= 2) {
      EXPECT_EQ(slidable[j], 0.0f);
      for (int i = 0; i < flat.slot_dim(); ++i) ASSERT_EQ(slot[i], 0.0f) << j << "," << i;
    }
  }
  EXPECT_THROW(flat.build(scene(6, 1), object_states_of(scene(6, 1)), x.data(), slidable.data()),
               std::invalid_argument);
}

class PaddingTest : public ::testing::TestWithParam<Algorithm> {};

// A padded slot is never chosen, greedy or exploring.
TEST_P(PaddingTest, PaddedSlotIsNeverChosen) {
  auto agent = make(small_config(GetParam(), /*max_objects=*/6));
  const AppConfig app;
  SlideEnv env({app.sim, app.task, app.reward});
  env.reset(scene(2, 21));
  std::mt19937_64 rng(3);
  for (int i = 0; i < 50; ++i) {
    const Exploration e{i % 2 == 0 ? 0.0 : 1.0, 0.3};
    const int k = agent->act(env, e, rng).slide.object;
    EXPECT_GE(k, 0);
    EXPECT_LT(k, 2);
  }
}

INSTANTIATE_TEST_SUITE_P(Flat, PaddingTest,
                         ::testing::Values(Algorithm::kPdqn, Algorithm::kMpdqn),
                         [](const auto& info) { return std::string(algorithm_name(info.param)); });

// Padded slots' actor outputs never reach a real object's Q: the Q input
// zeroes them (P-DQN), and MP-DQN runs no pass for them (their Q is NaN).
TEST(PaddingTest, PaddingDoesNotMoveTheRealObjectsQ) {
  const AppConfig app;
  for (bool multipass : {false, true}) {
    PdqnAgent agent(small_config(Algorithm::kPdqn, 4), ObservationConfig{}, app.sim.workspace,
                    app.task, app.sim.primitive, multipass);
    ObservationBuilder obs(ObservationConfig{}, app.sim.workspace, app.task);
    FlatStateBuilder flat(obs, 4);
    const Scene s = scene(2, 31);
    std::vector<float> x(flat.dim()), slidable(4);
    flat.build(s, object_states_of(s), x.data(), slidable.data());
    const nn::Mat<float> q = agent.q_values(x.data());
    ASSERT_EQ(q.rows(), 4);
    for (int j = 0; j < 2; ++j) EXPECT_TRUE(std::isfinite(q(j, 0)));
    if (multipass) {
      EXPECT_TRUE(std::isnan(q(2, 0)) && std::isnan(q(3, 0)));
    }
  }
}

TEST(PaddingTest, MoreObjectsThanSlotsIsAnError) {
  auto agent = make(small_config(Algorithm::kArbitraryTd3, 2));
  const AppConfig app;
  SlideEnv env({app.sim, app.task, app.reward});
  env.reset(scene(3, 5));
  std::mt19937_64 rng(1);
  EXPECT_THROW(agent->act(env, {}, rng), std::invalid_argument);
}

}  // namespace
}  // namespace flatslide
