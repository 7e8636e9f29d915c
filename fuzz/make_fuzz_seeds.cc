// Writes the seeds of the fuzz corpora into DIR/<harness>/: the project's
// YAML files behind their reader's byte (config_fuzz.cc), a packed weights
// blob of the harness's agent, one network's weights message, and replay
// snapshots of 0 and 2 transitions.
//   make_fuzz_seeds DIR
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "flatslide/agent.h"
#include "flatslide/app_config.h"
#include "flatslide/nn/optim.h"
#include "flatslide/nn/sequential.h"
#include "flatslide/nn/serialize.h"
#include "flatslide/observation.h"
#include "flatslide/replay_buffer.h"
#include "flatslide/scene_file.h"
#include "flatslide/weights_codec.h"
#include "../tests/replay/replay_test_util.h"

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
                               "deploy/config/robot.yaml", "deploy/config/objects.yaml"};
  for (int i = 0; i < 7; ++i) {
    const std::string text = files[i].empty() ? text_of(scene) : text_of(root / files[i]);
    put(dir / "config" / ("reader_" + std::to_string(i)), std::string(1, char(i)) + text);
  }
  std::filesystem::remove(scene);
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
  const AppConfig app;
  AgentConfig c;  // as weights_packet_fuzz.cc's agent
  c.td3.actor = {{8}, {8}, false};
  c.td3.critic = {{8}, {8}, false};
  auto agent = make_agent(c, ObservationConfig{}, app.sim.workspace, app.task, app.sim.primitive);
  put(dir / "weights_packet" / "packed", pack_weights(*agent, 1).blob);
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
