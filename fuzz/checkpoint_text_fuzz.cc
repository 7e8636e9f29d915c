// The checkpoints' text files, each read the way a resume reads it. The
// first byte picks the reader (mod 3, so the seeds of
// fuzz/corpus/checkpoint_text/ start with the digit and stay text), the
// rest is the file:
//   0: a curriculum state: read_curriculum_state, then
//      CurriculumController::restore, as both loads below go on;
//   1: learner.txt, by LearnerCore::load of a checkpoint directory;
//   2: trainer.txt, by InProcessTrainer::run with resume (its load is
//      private to the trainer) of a checkpoint directory.
// Both directories hold a valid agent/ (and the trainer's replay
// snapshots), written once by the production save, so a text that parses
// goes on to the agent load and the curriculum restore as a resume does.
// The seeds are one file per reader in the format its save writes
// (write_curriculum_state, LearnerCore::save, the trainer's checkpoint),
// with real generator states; each of them loads.
// Bad input must end in what those loads throw: std::runtime_error naming
// the file (nn::WeightsError and SnapshotError are ones) or
// std::invalid_argument (restore); any other exception, a crash or a
// sanitizer report is a bug.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <string>

#include "flatslide/agent.h"
#include "flatslide/app_config.h"
#include "flatslide/curriculum.h"
#include "flatslide/learner.h"
#include "flatslide/observation.h"
#include "flatslide/replay_config.h"
#include "flatslide/trainer.h"

namespace {
using namespace flatslide;
namespace fs = std::filesystem;

// The small agent of weights_packet_fuzz.cc: small networks keep the
// agent's save and load (after every text that parses) cheap, and the text
// readers do not depend on the networks' size.
AgentConfig small_agent_config() {
  AgentConfig c;
  c.td3.actor = {{8}, {8}, false};
  c.td3.critic = {{8}, {8}, false};
  return c;
}

// This process's files. On tmpfs when there is one: every checkpoint write
// fsyncs each file, which on a disk would cost more than the parse fuzzed.
// TMPDIR too, for the agent backups of keep_agent_on_failure (agent.h).
const fs::path& work_dir() {
  static const fs::path dir = [] {
    if (fs::is_directory("/dev/shm")) setenv("TMPDIR", "/dev/shm", 1);
    const fs::path d = fs::temp_directory_path() / ("flatslide_checkpoint_fuzz." + std::to_string(getpid()));
    fs::remove_all(d);
    fs::create_directories(d);
    return d;
  }();
  return dir;
}

// Removes work_dir() when the fuzzer exits normally (a crash leaves it to
// look at).
struct RemoveWorkDir {
  fs::path dir = work_dir();
  ~RemoveWorkDir() { fs::remove_all(dir); }
};

void write_file(const fs::path& file, const uint8_t* bytes, size_t size) {
  std::ofstream(file, std::ios::binary | std::ios::trunc).write(reinterpret_cast<const char*>(bytes),
                                                                 static_cast<std::streamsize>(size));
}

void read_curriculum(const uint8_t* bytes, size_t size) {
  static CurriculumController controller(CurriculumConfig{}, 1);
  std::istringstream in(std::string(reinterpret_cast<const char*>(bytes), size));
  controller.restore(read_curriculum_state(in, "fuzz.txt"));
}

// A learner with the curriculum on (learner.txt then ends in its state),
// and its checkpoint <work>/learner/ as LearnerCore::save wrote it.
LearnerCore& learner() {
  static const std::unique_ptr<LearnerCore> core = [] {
    const AppConfig app;
    auto c = std::make_unique<LearnerCore>(
        app, LearnerConfig{}, LearnerModel{},
        make_agent(small_agent_config(), ObservationConfig{}, app.sim.workspace, app.task, app.sim.primitive),
        work_dir() / "learner_out");
    c->save(work_dir() / "learner");
    return c;
  }();
  return *core;
}

void read_learner_txt(const uint8_t* bytes, size_t size) {
  LearnerCore& core = learner();
  write_file(work_dir() / "learner" / "learner.txt", bytes, size);
  core.load(work_dir() / "learner");
}

// A trainer that, resumed, loads <out>/checkpoint and then does no episode
// (its wall-clock budget is spent before run() starts), no evaluation
// episode and no suite: run() is the load, the final checkpoint and an
// empty evaluation. The curriculum on, as for the learner.
InProcessTrainer& trainer() {
  static const std::unique_ptr<InProcessTrainer> t = [] {
    TrainerConfig tc;
    tc.env_steps = 0;
    tc.wall_minutes = 1e-9;
    tc.eval_every_steps = 0;
    tc.eval_episodes = 0;
    tc.demo_episodes = 0;
    tc.eval_suite = "";
    tc.checkpoint_every_steps = 0;
    tc.resume = true;
    tc.curriculum = true;
    tc.progress = false;
    tc.out_dir = (work_dir() / "trainer").string();
    auto made = std::make_unique<InProcessTrainer>(AppConfig{}, tc, small_agent_config(),
                                                   ObservationConfig{}, ReplayConfig{});
    made->save_checkpoint();
    return made;
  }();
  return *t;
}

void read_trainer_txt(const uint8_t* bytes, size_t size) {
  InProcessTrainer& t = trainer();
  const fs::path checkpoint = work_dir() / "trainer" / "checkpoint";
  // A successful run() writes a new checkpoint and keeps the one before (the
  // last input's) as checkpoint.old; left there, a bad trainer.txt would
  // fall back to it (load_with_fallback) instead of failing.
  fs::remove_all(work_dir() / "trainer" / "checkpoint.old");
  write_file(checkpoint / "trainer.txt", bytes, size);
  t.run();
}
}  // namespace

// Builds both objects before the first input (so no input is timed with
// them) and sets TMPDIR (work_dir) before anything reads it.
extern "C" int LLVMFuzzerInitialize(int*, char***) {
  static RemoveWorkDir remove_at_exit;
  learner();
  trainer();
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size == 0) return 0;
  try {
    switch (data[0] % 3) {
      case 0: read_curriculum(data + 1, size - 1); break;
      case 1: read_learner_txt(data + 1, size - 1); break;
      default: read_trainer_txt(data + 1, size - 1); break;
    }
  } catch (const std::runtime_error&) {
  } catch (const std::invalid_argument&) {
  }
  return 0;
}
