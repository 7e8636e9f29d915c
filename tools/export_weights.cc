// export_weights: a checkpoint's acting networks into one weights file. See --help.
#include <cstdio>
#include <filesystem>
#include <string>

#include "flatslide/agent.h"
#include "flatslide/app_config.h"
#include "flatslide/cli.h"
#include "flatslide/train_settings.h"
#include "flatslide/weights_codec.h"
#include "flatslide/weights_file.h"

namespace flatslide {
namespace {

struct Args {
  std::string checkpoint, train_config, config, out;
};

constexpr const char* kDescription =
    "Writes the acting networks of a checkpoint's agent (what the weights topic\n"
    "carries: for the paper's method the policy and the first critic) to one\n"
    "weights file (flatslide/weights_file.h), which tools/evaluate --weights and\n"
    "the robot bridge --weights load with the same train.yaml settings. For\n"
    "shipping a trained policy (models/) without its optimiser states and\n"
    "targets.";

void declare(cli::Parser& p, Args& a) {
  p.option("--checkpoint", a.checkpoint, "RUN/checkpoint", "the trained agent").required();
  p.option("--train-config", a.train_config, "FILE", "its settings")
      .shows_default("RUN/train.yaml when the run wrote one, else deploy/config/train.yaml");
  p.option("--config", a.config, "FILE", "the world").shows_default("deploy/config/default.yaml");
  p.option("--out", a.out, "FILE", "the weights file").required();
}

int run(const Args& a) {
  const AppConfig app = load_app_config(a.config.empty() ? default_app_config_path() : a.config);
  const TrainSettings s =
      load_train_settings(checkpoint_train_settings_path(a.checkpoint, a.train_config));
  auto agent = make_agent(s.agent_config(), s.observation, app.sim.workspace, app.task,
                          app.sim.primitive);
  agent->load(std::filesystem::path(a.checkpoint) / "agent");
  protocol::WeightsPacket packet = pack_weights(*agent, 1);
  packet.learner_updates = agent->updates();
  save_weights_file(a.out, packet);
  std::printf("export_weights: %s (%zu bytes of networks, %lld updates) -> %s\n",
              packet.architecture.substr(0, packet.architecture.find(';')).c_str(),
              packet.blob.size(), static_cast<long long>(packet.learner_updates), a.out.c_str());
  return 0;
}

}  // namespace
}  // namespace flatslide

int main(int argc, char** argv) {
  using namespace flatslide;
  Args a;
  cli::Parser p("export_weights", kDescription);
  declare(p, a);
  return cli::run_main(p, argc, argv, [&] { return run(a); });
}
