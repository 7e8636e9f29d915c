// Writes the seeds of the fuzz corpora into DIR/<harness>/: the project's
// YAML files behind their reader's byte (config_fuzz.cc), a packed weights
// blob of the harness's agent, one network's weights message, replay
// snapshots of 0 and 2 transitions, and one valid sample of each DDS
// message serialized as its writer sends it, behind its type's byte
// (idl_messages_fuzz.cc). The text seeds of checkpoint_text_fuzz.cc are
// files of fuzz/corpus/ instead (deploy/fuzz.sh reads both).
//   make_fuzz_seeds DIR
#include <fastdds/rtps/common/SerializedPayload.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "flatslide/agent.h"
#include "flatslide/app_config.h"
#include "flatslide/nn/optim.h"
#include "flatslide/nn/sequential.h"
#include "flatslide/nn/serialize.h"
#include "flatslide/observation.h"
#include "flatslide/protocol.h"
#include "flatslide/replay_buffer.h"
#include "flatslide/scene_file.h"
#include "flatslide/weights_codec.h"
#include "flatslide/weights_file.h"
#include "../tests/replay/replay_test_util.h"
#include "convert.h"
#include "topics.h"

namespace {
void put(const std::filesystem::path& file, const std::string& bytes) {
  std::filesystem::create_directories(file.parent_path());
  std::ofstream(file, std::ios::binary) << bytes;
}

std::string text_of(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// config_fuzz.cc's readers, by their byte: the files each is seeded with.
void yaml_seeds(const std::filesystem::path& dir) {
  const std::filesystem::path root = FLATSLIDE_SOURCE_DIR;
  std::filesystem::create_directories(dir);
  const std::filesystem::path scene = dir / "scene.yaml";
  flatslide::save_scene_file(scene.string(),
                             flatslide::load_suite_file((root / "deploy/suites/r3.yaml").string()).scenes.at(0));
  const std::string files[] = {"deploy/config/default.yaml", "deploy/config/train.yaml",
                               "deploy/config/cluster.yaml", "", "deploy/suites/r3.yaml",
                               "deploy/config/robot.yaml", "deploy/config/objects.yaml",
                               "deploy/config/lab.example.yaml"};
  for (int i = 0; i < 8; ++i) {
    const std::string text = files[i].empty() ? text_of(scene) : text_of(root / files[i]);
    put(dir / "config" / ("reader_" + std::to_string(i)), std::string(1, char(i)) + text);
  }
  std::filesystem::remove(scene);
}

// The payload of `message` as a Writer<T> publishes it (to_idl, then the
// topic's type support), behind `byte`: idl_messages_fuzz.cc's input.
template <class T>
void idl_seed(const std::filesystem::path& dir, int byte, const std::string& name, const T& message) {
  using namespace flatslide;
  if (const std::string e = protocol::validate(message); !e.empty()) {
    throw std::logic_error("make_fuzz_seeds: the " + name + " seed is invalid: " + e);
  }
  using Idl = transport::detail::Idl<T>;
  typename Idl::support support;
  typename Idl::type sample;
  transport::to_idl(message, sample);
  eprosima::fastrtps::rtps::SerializedPayload_t payload(support.getSerializedSizeProvider(&sample)());
  if (!support.serialize(&sample, &payload)) throw std::logic_error("make_fuzz_seeds: cannot serialize " + name);
  const char* bytes = reinterpret_cast<const char*>(payload.data);
  put(dir / "idl_messages" / name, std::string(1, char(byte)) + std::string(bytes, payload.length));
}

// idl_messages_fuzz.cc's types, by their byte (topics.h's order): small
// valid messages, each field set to something a process sends.
void idl_seeds(const std::filesystem::path& dir) {
  using namespace flatslide;
  const std::vector<Transition> two = {testing::make_transition(0, 2), testing::make_transition(1, 2)};
  idl_seed(dir, 0, "transition_batch", protocol::TransitionBatch{1, 77, 3, false, two});
  idl_seed(dir, 1, "episode_result",
           protocol::EpisodeResult{1, 77, 4, 3, 1, true, 6, false, true, "success", 2, 1, -5.5, true});
  const std::string blob = "packed networks";
  idl_seed(dir, 2, "weights_packet",
           protocol::WeightsPacket{2, 100, "per_object_td3/v1;object_dim=16", blob, protocol::fnv1a64(blob)});
  protocol::CurriculumBroadcast curriculum;
  curriculum.version = 1;
  curriculum.state.mu = 4;
  curriculum.state.zeta = 0.5;
  curriculum.state.episodes = 120;
  curriculum.state.window_objects = {4, 3};
  curriculum.state.window_successes = {true, false};
  idl_seed(dir, 3, "curriculum_broadcast", curriculum);
  idl_seed(dir, 4, "sample_request", protocol::SampleRequest{0, 9, 128});
  protocol::SampleReply reply{0, 9, protocol::SampleStatus::kOk, 1, two, {}};
  reply.figures = {500, 100, 1 << 20, 1 << 18, 600, 1280, 2, 1, 0, 0};
  idl_seed(dir, 5, "sample_reply", reply);
  idl_seed(dir, 6, "command", protocol::Command{protocol::Command::Kind::kCheckpoint, 3, "runs/x/checkpoint"});
  idl_seed(dir, 7, "status_report",
           protocol::StatusReport{"actor", 1, 77, 12.5, {{"episodes", 40}, {"steps_per_s", 9.5}}, "running"});
  idl_seed(dir, 8, "eval_report", protocol::EvalReport{2, 100, "r3", 20, 0.85, 4.5, 1});
}
}  // namespace

int main(int argc, char** argv) {
  using namespace flatslide;
  if (argc != 2) {
    std::fprintf(stderr, "usage: make_fuzz_seeds DIR\n");
    return 2;
  }
  const std::filesystem::path dir = argv[1];
  yaml_seeds(dir);
  idl_seeds(dir);
  const AppConfig app;
  AgentConfig c;  // as weights_packet_fuzz.cc's agent
  c.td3.actor = {{8}, {8}, false};
  c.td3.critic = {{8}, {8}, false};
  auto agent = make_agent(c, ObservationConfig{}, app.sim.workspace, app.task, app.sim.primitive);
  put(dir / "weights_packet" / "packed", pack_weights(*agent, 1).blob);
  std::filesystem::create_directories(dir / "weights_file");
  save_weights_file((dir / "weights_file" / "small.weights").string(), pack_weights(*agent, 1));
  nn::MlpSpec s;  // as network_weights_fuzz.cc's network
  s.in = 4;
  s.hidden = {8};
  s.out = 2;
  s.layer_norm = true;
  nn::Sequential<float> net = nn::make_mlp<float>(s);
  nn::Adam<float> opt(net.params(), nn::AdamConfig{1e-3});
  put(dir / "network_weights" / "mlp_adam", nn::serialize_weights(net, &opt));
  put(dir / "network_weights" / "mlp", nn::serialize_weights(net));
  for (int n : {0, 2}) {
    ReplayBuffer b(plain_buffer_options(64));
    for (int i = 0; i < n; ++i) b.insert(testing::make_transition(i, 2));
    std::ostringstream out;
    b.save(out);
    put(dir / "replay_snapshot" / ("transitions_" + std::to_string(n)), out.str());
  }
  return 0;
}
