#include "flatslide/process_main.h"

#include <malloc.h>

#include <cstdio>
#include <exception>

namespace flatslide {

namespace {
// Every slide builds and frees large MuJoCo models and data, of sizes
// that change with the object count. glibc's default raises its mmap
// threshold after the first such free, so these blocks move to the heap and
// fragment it: resident memory creeps up for minutes (85 to 130 MB over an
// evaluation of mixed-size episodes). A fixed threshold (which also fixes
// the trim threshold at its default) kept the same evaluation at 49-70 MB in
// the same time; 8 MiB, because at 1 MiB the page faults of fresh mappings
// cost 20% more time.
void bound_heap_fragmentation() {
  constexpr int kMmapThreshold = 8 << 20;  // bytes
  mallopt(M_MMAP_THRESHOLD, kMmapThreshold);
}
}  // namespace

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
    bound_heap_fragmentation();
    install_stop_handlers();
    return run(a, load_process_settings(a));
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s: %s\n", name, e.what());
    return 1;
  }
}

}  // namespace flatslide
