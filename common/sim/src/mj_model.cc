#include "mj_model.h"

#include <cstring>
#include <stdexcept>

namespace flatslide::sim_internal {

ModelPtr load_model_from_string(const std::string& xml) {
  // mjVFS is about 2 MB: keep it off the stack.
  auto vfs = std::make_unique<mjVFS>();
  mj_defaultVFS(vfs.get());
  const char* name = "scene.xml";
  if (mj_makeEmptyFileVFS(vfs.get(), name, static_cast<int>(xml.size())) != 0) {
    throw std::runtime_error("MuJoCo VFS: cannot make a file of " +
                             std::to_string(xml.size()) + " bytes");
  }
  const int index = mj_findFileVFS(vfs.get(), name);
  std::memcpy(vfs->filedata[index], xml.data(), xml.size());
  char error[1000] = "";
  mjModel* model = mj_loadXML(name, vfs.get(), error, sizeof(error));
  mj_deleteVFS(vfs.get());
  if (model == nullptr) {
    throw std::runtime_error(std::string("MuJoCo could not compile the scene: ") + error);
  }
  return ModelPtr(model);
}

}  // namespace flatslide::sim_internal
