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
  const std::string file_name = std::string(name).empty() ? "model.xml" : std::string(name);
  if (xml.find_first_not_of(" \t\r\n") == std::string_view::npos) {
    throw InputError(file_name + ": the MJCF model is empty");
  }
  // MuJoCo 2.2 reads XML text only through a virtual file system
  struct VfsDeleter {
    void operator()(mjVFS* vfs) const {
      mj_deleteVFS(vfs);
      delete vfs;
    }
  };
  std::unique_ptr<mjVFS, VfsDeleter> vfs(new mjVFS);
  mj_defaultVFS(vfs.get());
  int status = 0;
  GuardMujoco("mj_makeEmptyFileVFS",
              [&] { status = mj_makeEmptyFileVFS(vfs.get(), file_name.c_str(), static_cast<int>(xml.size())); });
  const int index = status == 0 ? mj_findFileVFS(vfs.get(), file_name.c_str()) : -1;
  if (index < 0) throw InputError(file_name + ": cannot be placed in MuJoCo's virtual file system");
  std::memcpy(vfs->filedata[index], xml.data(), xml.size());
  char error[kErrorLength] = "";
  mjModel* model = nullptr;
  mjVFS* raw_vfs = vfs.get();
  try {
    GuardMujoco("mj_loadXML", [&] { model = mj_loadXML(file_name.c_str(), raw_vfs, error, kErrorLength); });
  } catch (const MujocoError& mujoco_error) {
    if (model != nullptr) mj_deleteModel(model);  // a warning after the model was made
    throw InputError(file_name + ": " + mujoco_error.what());
  }
  if (model == nullptr) throw InputError(file_name + ": MuJoCo cannot compile the model: " + error);
  return ModelPtr(model);
}

ModelPtr LoadModelFromFile(const std::filesystem::path& path) { return LoadModelFromXml(ReadTextFile(path), path.string()); }

DataPtr MakeData(const mjModel& model) {
  mjData* data = nullptr;
  GuardMujoco("mj_makeData", [&] { data = mj_makeData(&model); });
  DataPtr owned(data);
  GuardMujoco("mj_forward", [&] { mj_forward(&model, data); });
  return owned;
}

}  // namespace tgrsim::sim
