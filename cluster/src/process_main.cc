#include "flatslide/process_main.h"

#include <cstdio>
#include <exception>

namespace flatslide {

ClusterSettings load_process_settings(const ProcessArgs& a) {
  ClusterSettings s = load_cluster_settings(a.config, a.train_config, a.cluster_config);
  if (!a.run_dir.empty()) s.cluster.run_dir = a.run_dir;
  if (a.domain >= 0) s.cluster.transport.domain_id = a.domain;
  return s;
}

int process_main(const char* name, int argc, char** argv, const char* description,
                 const std::function<int(const ProcessArgs&, ClusterSettings&&)>& run) {
  ProcessArgs a;
  if (!parse_process_args(name, argc, argv, a)) return 2;
  if (a.help) {
    std::printf("usage: %s [options]\n\n%s\n\n%s\n", name, description,
                process_args_help().c_str());
    return 0;
  }
  try {
    install_stop_handlers();
    return run(a, load_process_settings(a));
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s: %s\n", name, e.what());
    return 1;
  }
}

}  // namespace flatslide
