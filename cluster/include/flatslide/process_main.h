// Where the distributed processes are composed: the shared main() of the
// process programs, with every process's settings (cluster_config.h).
#pragma once

#include <functional>

#include "flatslide/cluster_config.h"
#include "flatslide/process.h"

namespace flatslide {

// Loads the three config files and applies --run-dir / --domain.
ClusterSettings load_process_settings(const ProcessArgs& args);
// The shared main() of the process programs: parses the command line
// (status 2 when bad), answers --help with `description` and the options,
// loads the settings, installs the stop handlers and calls `run`; an
// exception becomes "NAME: message" and status 1.
int process_main(const char* name, int argc, char** argv, const char* description,
                 const std::function<int(const ProcessArgs&, ClusterSettings&&)>& run);

}  // namespace flatslide
