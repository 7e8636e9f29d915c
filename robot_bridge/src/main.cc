// robot_bridge: drives the UR3 from camera images with a trained policy (or
// the scripted expert), or runs the same loop in the simulated lab. See
// --help and docs/robot_bridge.md.
#include <atomic>
#include <cstdio>
#include <iostream>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "flatslide/app_config.h"
#include "flatslide/bridge_episode.h"
#include "flatslide/bridge_log.h"
#include "flatslide/camera_sources.h"
#include "flatslide/cli.h"
#include "flatslide/expert.h"
#include "flatslide/live_weights.h"
#include "flatslide/process.h"
#include "flatslide/process_main.h"
#include "flatslide/sim_lab.h"
#include "flatslide/sim_suites.h"
#include "flatslide/train_settings.h"
#include "flatslide/weights_codec.h"
#include "flatslide/weights_file.h"

namespace flatslide {
namespace {

struct Args {
  ProcessArgs process;  // --config, --train-config, --cluster-config, --run-dir, --domain
  std::string robot_config, objects, checkpoint, weights, camera;
  bool expert = false, live = false, sim = false, repeat = false, dry_run = false, step = false, pictures = true;
  std::vector<std::string> suites = {"r3", "r6", "r9"};
  int episodes = 20;
  double time_scale = 8;
};

constexpr const char* kDescription =
    "One episode on the UR3 (--camera and robot.yaml's controller), or with --sim\n"
    "episodes of the suites' scenes in the simulated lab (MuJoCo world, simulated\n"
    "camera, fake UR controller on loopback TCP). The policy: a trainer checkpoint's\n"
    "agent (its run's train.yaml), a weights file (--weights, models/; settings\n"
    "from --train-config), the learner's weights topic (--live, newest\n"
    "weights between episodes) or --expert. Every step goes to\n"
    "RUN_DIR/bridge/steps.jsonl (and pictures). Last line: one JSON object.";

void declare(cli::Parser& p, Args& a) {
  add_process_flags(p, a.process);
  p.option("--checkpoint", a.checkpoint, "RUN/checkpoint", "the policy's weights (settings: the run's train.yaml)");
  p.option("--weights", a.weights, "FILE", "a weights file instead (models/; tools/export_weights)");
  p.option("--live", a.live, "0|1", "the learner's weights topic instead (cluster.yaml's transport)");
  p.option("--expert", a.expert, "0|1", "act with the scripted expert instead");
  p.option("--repeat", a.repeat, "0|1", "--sim: go through the suites again until stopped");
  p.option("--sim", a.sim, "0|1", "the simulated lab instead of the robot");
  p.option("--suites", a.suites, "r3,r6,...", "--sim: the suites (deploy/suites/<name>.yaml)");
  p.option("--episodes", a.episodes, "N", "--sim: episodes per suite (their first scenes)").min(1);
  p.option("--time-scale", a.time_scale, "X", "--sim: the fake arm moves X times faster than commanded");
  p.option("--camera", a.camera, "N|PATH", "the robot's camera: /dev/videoN, an image file or a folder of them");
  p.option("--dry-run", a.dry_run, "0|1", "perceive, decide and draw the planned path; send nothing");
  p.option("--step", a.step, "0|1", "ask at the terminal before each path is sent");
  p.option("--pictures", a.pictures, "0|1", "write each step's pictures to RUN_DIR");
  p.option("--robot-config", a.robot_config, "FILE", "the robot").shows_default("deploy/config/robot.yaml");
  p.option("--objects", a.objects, "FILE", "the object catalogue").shows_default("deploy/config/objects.yaml");
}

constexpr const char* kWho = "robot_bridge";

struct Acting {
  std::unique_ptr<Agent> agent;
  ScriptedExpert expert;
  Actor actor;
  std::unique_ptr<transport::Node> node;
  std::unique_ptr<LiveWeights> live;
  // With --live, a heartbeat thread: the monitor lists the bridge (an
  // episode blocks the loop for seconds at a time).
  std::unique_ptr<Heartbeat> heartbeat;
  std::atomic<bool> beating{false};
  std::atomic<uint64_t> episodes{0}, successes{0}, weights_version{0};
  std::thread beat;

  void start_heartbeat(double period_s) {
    heartbeat = std::make_unique<Heartbeat>(*node, "bridge", 0, new_incarnation(), period_s);
    beating = true;
    beat = std::thread([this] {
      while (beating) {
        if (heartbeat->due()) {
          heartbeat->send({{"weights_version", double(weights_version)}, {"episodes", double(episodes)},
                           {"successes", double(successes)}},
                          "");
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(100));
      }
    });
  }
  ~Acting() {
    beating = false;
    if (beat.joinable()) beat.join();
  }

  // Before each episode: the newest live weights (never mid-motion).
  void refresh() {
    if (!live) return;
    std::vector<std::string> refused;
    const uint64_t before = live->version();
    const uint64_t v = before == 0 ? live->wait_first(std::chrono::seconds(120), refused) : live->refresh(refused);
    for (const std::string& r : refused) log_line(kWho, r);
    if (v == 0) throw std::runtime_error("no weights on the weights topic within 120 s");
    if (v != before) log_line(kWho, "acting on weights v" + std::to_string(v));
    weights_version = v;
  }
};

void load_actor(const Args& a, ClusterSettings& s, Acting& out) {
  if (int(a.expert) + int(a.live) + int(!a.checkpoint.empty()) + int(!a.weights.empty()) != 1) {
    throw std::invalid_argument(
        "give one of --checkpoint RUN/checkpoint, --weights FILE, --live 1 and --expert 1");
  }
  if (a.expert) {
    out.actor = policy_actor(out.expert);
    return;
  }
  if (!a.checkpoint.empty()) {
    s.train = load_train_settings(checkpoint_train_settings_path(a.checkpoint, a.process.train_config));
  }
  out.agent = make_configured_agent(s);
  if (a.live) {
    // "bridge": the participant's security role (transport::role_of).
    out.node = std::make_unique<transport::Node>(s.cluster.transport, "bridge");
    out.live = std::make_unique<LiveWeights>(out.node->weights_reader(), *out.agent);
    out.start_heartbeat(s.cluster.status_period);
  } else if (!a.weights.empty()) {
    unpack_weights(load_weights_file(a.weights), *out.agent);
  } else {
    out.agent->load(std::filesystem::path(a.checkpoint) / "agent");
  }
  out.actor = agent_actor(*out.agent);
}

bool ask_operator(const std::string& action) {
  std::printf("%s -- send it? [y/N] ", action.c_str());
  std::fflush(stdout);
  std::string answer;
  std::getline(std::cin, answer);
  return answer == "y" || answer == "Y" || answer == "yes";
}

int run_sim(const Args& a, const BridgeSetup& setup, Acting& acting, const ObjectCatalogue& lab_tags, BridgeLog& log) {
  SimLab lab(setup.env, setup.robot, lab_tags.table_tags, a.time_scale);
  SuiteRun run;
  run.suites = a.suites;
  run.episodes = a.episodes;
  run.before_episode = [&acting] { acting.refresh(); };
  run.after_episode = [&acting](const EpisodeReport& r) {
    ++acting.episodes;
    acting.successes += r.success;
  };
  run.say = [](const std::string& line) { log_line(kWho, line); };
  std::vector<SuiteTally> tallies;
  do {
    tallies = run_sim_suites(lab, acting.actor, setup, run, log);
  } while (a.repeat && !stop_requested());
  std::string json;
  for (const SuiteTally& t : tallies) {
    std::printf("%s\n", t.line().c_str());
    json += (json.empty() ? "" : ", ") + t.json();
  }
  std::printf("{%s}\n", json.c_str());
  return 0;
}

int run_robot(const Args& a, const BridgeSetup& setup, Acting& acting, const ObjectCatalogue& catalogue,
              BridgeLog& log) {
  if (a.camera.empty()) throw std::invalid_argument("give --camera N (/dev/videoN), an image file or a folder");
  std::unique_ptr<Camera> camera;
  const bool index = a.camera.find_first_not_of("0123456789") == std::string::npos;
  if (index) camera = std::make_unique<V4l2Camera>(std::stoi(a.camera), setup.robot.perception.camera);
  else camera = std::make_unique<FileCamera>(a.camera, setup.robot.perception.camera);
  UrArm arm(setup.robot);  // connects at the first path: a dry run never does
  SlideEnv twin(setup.env);
  acting.refresh();
  const EpisodeReport r = run_bridge_episode(*camera, arm, acting.actor, twin, catalogue, setup, "episode", &log);
  log.episode("episode", r);
  std::printf("episode: %s after %d actions: %s\n", r.end.c_str(), r.actions, r.reason.c_str());
  std::printf("{\"success\": %s, \"actions\": %d, \"end\": \"%s\"}\n", r.success ? "true" : "false", r.actions,
              r.end.c_str());
  return r.success || r.end == "dry_run" ? 0 : 1;
}

int run(const Args& a) {
  install_stop_handlers();
  ClusterSettings settings = load_process_settings(a.process);
  const AppConfig& app = settings.app;
  const RobotConfig robot = load_robot_config(a.robot_config.empty() ? default_robot_config_path() : a.robot_config);
  const ObjectCatalogue catalogue =
      load_catalogue(a.objects.empty() ? repository_root() + "/deploy/config/objects.yaml" : a.objects);
  Acting acting;
  load_actor(a, settings, acting);
  BridgeSetup setup;
  setup.env = {app.sim, app.task, app.reward};
  setup.table = app.table;
  setup.robot = robot;
  setup.mode = a.dry_run ? BridgeMode::kDryRun : a.step ? BridgeMode::kStep : BridgeMode::kAutomatic;
  setup.confirm = ask_operator;
  setup.stop = stop_requested;
  setup.seed = app.seed;
  BridgeLog log(settings.cluster.run_dir + "/bridge", a.pictures);
  log_line(kWho, "logging to " + log.dir());
  return a.sim ? run_sim(a, setup, acting, catalogue, log) : run_robot(a, setup, acting, catalogue, log);
}

}  // namespace
}  // namespace flatslide

int main(int argc, char** argv) {
  using namespace flatslide;
  Args a;
  cli::Parser p("robot_bridge", kDescription);
  declare(p, a);
  return cli::run_main(p, argc, argv, [&] { return run(a); });
}
