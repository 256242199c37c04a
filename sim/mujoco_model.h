#pragma once

#include <filesystem>
#include <memory>
#include <string_view>

#include <mujoco/mujoco.h>

namespace tgrsim::sim {

// Deleters for MuJoCo's C handles.
struct ModelDeleter {
  void operator()(mjModel* model) const { mj_deleteModel(model); }
};
struct DataDeleter {
  void operator()(mjData* data) const { mj_deleteData(data); }
};

// Owning handles of a compiled model and its simulation state.
using ModelPtr = std::unique_ptr<mjModel, ModelDeleter>;
using DataPtr = std::unique_ptr<mjData, DataDeleter>;

// Compiles MJCF text; throws InputError naming `name` with MuJoCo's compiler message.
ModelPtr LoadModelFromXml(std::string_view xml, std::string_view name);

// Compiles an MJCF file; throws InputError naming the path with MuJoCo's compiler message.
ModelPtr LoadModelFromFile(const std::filesystem::path& path);

// Creates the state of a model and runs mj_forward once, so poses are valid.
DataPtr MakeData(const mjModel& model);

}  // namespace tgrsim::sim
