// Owning handles for MuJoCo models and data, and loading XML from memory
// (MuJoCo 2.2 has no mj_loadXMLString: the XML goes through a VFS).
#pragma once

#include <mujoco/mujoco.h>

#include <memory>
#include <string>

namespace flatslide::sim_internal {

struct ModelDeleter {
  void operator()(mjModel* m) const { mj_deleteModel(m); }
};
struct DataDeleter {
  void operator()(mjData* d) const { mj_deleteData(d); }
};
using ModelPtr = std::unique_ptr<mjModel, ModelDeleter>;
using DataPtr = std::unique_ptr<mjData, DataDeleter>;

// Compiles `xml`. Throws std::runtime_error with MuJoCo's message on failure.
ModelPtr load_model_from_string(const std::string& xml);

}  // namespace flatslide::sim_internal
