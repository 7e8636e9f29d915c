// check_config: reads a run's three config files as every process does and
// prints the settings they resolve to. See --help.
#include <cstdio>
#include <string>

#include "flatslide/cli.h"
#include "flatslide/cluster_config.h"

namespace flatslide {
namespace {

struct Args {
  std::string config, train_config, cluster_config;
};

constexpr const char* kDescription =
    "Reads the world, train and cluster config files as the processes of a run\n"
    "read them (every key checked: type, range, unknown keys, with file, line and\n"
    "key in the error) and prints the settings they resolve to, every key, as\n"
    "YAML. Exit 0 when all three are valid; the first error and exit 1 otherwise.\n"
    "For a config edited before a long run, and for generated ones\n"
    "(deploy/reproduce.sh).";

void declare(cli::Parser& p, Args& a) {
  p.option("--config", a.config, "FILE", "the world").shows_default("deploy/config/default.yaml");
  p.option("--train-config", a.train_config, "FILE", "networks, replay, observation, curriculum")
      .shows_default("deploy/config/train.yaml");
  p.option("--cluster-config", a.cluster_config, "FILE", "processes and transport")
      .shows_default("deploy/config/cluster.yaml");
}

int run(const Args& a) {
  const ClusterSettings s = load_cluster_settings(a.config, a.train_config, a.cluster_config);
  std::printf("# world\n%s\n# train\n%s\n# cluster\n%s", dump_app_config(s.app).c_str(),
              dump_train_settings(s.train).c_str(), dump_cluster_config(s.cluster).c_str());
  return 0;
}

}  // namespace
}  // namespace flatslide

int main(int argc, char** argv) {
  using namespace flatslide;
  Args a;
  cli::Parser p("check_config", kDescription);
  declare(p, a);
  return cli::run_main(p, argc, argv, [&] { return run(a); });
}
