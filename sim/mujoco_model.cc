#include "sim/mujoco_model.h"

#include <cstring>
#include <string>

#include "common/input_error.h"
#include "sim/mujoco_guard.h"

namespace tgrsim::sim {
namespace {
constexpr int kErrorLength = 1000;
}  // namespace

ModelPtr LoadModelFromXml(std::string_view xml, std::string_view name) {
  // MuJoCo 2.2 reads XML text only through a virtual file system
  auto vfs = std::make_unique<mjVFS>();
  mj_defaultVFS(vfs.get());
  const std::string file_name = std::string(name).empty() ? "model.xml" : std::string(name);
  if (mj_makeEmptyFileVFS(vfs.get(), file_name.c_str(), static_cast<int>(xml.size())) != 0) {
    mj_deleteVFS(vfs.get());
    throw InputError(file_name + ": cannot be placed in MuJoCo's virtual file system");
  }
  const int index = mj_findFileVFS(vfs.get(), file_name.c_str());
  std::memcpy(vfs->filedata[index], xml.data(), xml.size());
  char error[kErrorLength] = "";
  mjModel* model = nullptr;
  mjVFS* raw_vfs = vfs.get();
  GuardMujoco("mj_loadXML", [&] { model = mj_loadXML(file_name.c_str(), raw_vfs, error, kErrorLength); });
  mj_deleteVFS(vfs.get());
  if (model == nullptr) throw InputError(file_name + ": MuJoCo cannot compile the model: " + error);
  return ModelPtr(model);
}

ModelPtr LoadModelFromFile(const std::filesystem::path& path) {
  return LoadModelFromXml(ReadTextFile(path), path.string());
}

DataPtr MakeData(const mjModel& model) {
  mjData* data = nullptr;
  GuardMujoco("mj_makeData", [&] { data = mj_makeData(&model); });
  DataPtr owned(data);
  GuardMujoco("mj_forward", [&] { mj_forward(&model, data); });
  return owned;
}

}  // namespace tgrsim::sim
