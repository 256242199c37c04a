#include "dataset_builder/reid_crop_names.h"

#include <cstdio>

#include "common/input_error.h"

namespace tgrsim::dataset_builder {

int ReidIdentity(int group, int person_id) { return group * 10 + person_id; }

std::string ReidCropName(int identity, int round, int chunk, int frame, int box_index) {
  char name[64];
  std::snprintf(name, sizeof(name), "%04d_c%ds%d_%06d_%02d.jpg", identity, round + 1, chunk, frame, box_index);
  return name;
}

ReidCropKey ParseReidCropName(const std::string& file_name) {
  ReidCropKey key;
  char extension[8] = {0};
  int consumed = 0;
  // PPPP_cCsS_FFFFFF_KK.jpg: fields of fixed width for P, F and K
  const bool parsed = std::sscanf(file_name.c_str(), "%4d_c%ds%d_%6d_%2d.%3s%n", &key.identity, &key.camera, &key.sequence,
                                  &key.frame, &key.box_index, extension, &consumed) == 6;
  if (!parsed || consumed != static_cast<int>(file_name.size()) || std::string(extension) != "jpg" || file_name.size() < 20 ||
      file_name[4] != '_' || key.identity < 0 || key.camera < 1 || key.sequence < 1 || key.frame < 0 || key.box_index < 0) {
    throw InputError(file_name +
                     ": not a Market-1501 crop name (expected PPPP_cCsS_FFFFFF_KK.jpg, e.g. 0123_c2s1_000451_03.jpg)");
  }
  return key;
}

}  // namespace tgrsim::dataset_builder
