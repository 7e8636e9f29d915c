// The YAML readers: world config, training settings, cluster config, scene
// and suite files, the robot bridge's robot config (calibration, limits) and
// object catalogue, the lab file of deploy/run_host.sh. The first byte picks the reader (kReaders, in order),
// the rest is the text.
// Bad input must end in ConfigError (naming file, line and key); any other
// exception, a crash or a sanitizer report is a bug.
#include <cstddef>
#include <cstdint>
#include <string>

#include "flatslide/app_config.h"
#include "flatslide/cluster_config.h"
#include "flatslide/lab_config.h"
#include "flatslide/object_catalogue.h"
#include "flatslide/robot_config.h"
#include "flatslide/scene_file.h"
#include "flatslide/train_settings.h"
#include "flatslide/yaml_fields.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace flatslide;
  if (size == 0) return 0;
  const std::string text(reinterpret_cast<const char*>(data) + 1, size - 1);
  try {
    switch (data[0] % 8) {
      case 0: parse_app_config(text, "fuzz.yaml"); break;
      case 1: parse_train_settings(text, "fuzz.yaml"); break;
      case 2: parse_cluster_config(text, "fuzz.yaml"); break;
      case 3: parse_scene(text, "fuzz.yaml"); break;
      case 4: parse_suite(text, "fuzz.yaml"); break;
      case 5: parse_robot_config(text, "fuzz.yaml"); break;
      case 6: parse_catalogue(text, "fuzz.yaml"); break;
      default: parse_lab_config(text, "fuzz.yaml"); break;
    }
  } catch (const ConfigError&) {
  }
  return 0;
}
