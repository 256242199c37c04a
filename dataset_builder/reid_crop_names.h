#pragma once

// The Market-1501 names of re-identification crops (written by reid_data.h, read by `tgrsim reid-eval`).

#include <string>

namespace tgrsim::dataset_builder {

// The identity of a person in the crop file names: group * 10 + id (group 12, person 3 -> 123).
int ReidIdentity(int group, int person_id);

// The Market-1501 file name of a crop: PPPP_cCsS_FFFFFF_KK.jpg with identity P (4 digits), camera
// C = round + 1, sequence S = 1 + tour time / chunk_s, the frame F (6 digits) and the box's index K
// among the frame's detections (2 digits).
std::string ReidCropName(int identity, int round, int chunk, int frame, int box_index);

// The parts of a crop file name; throws InputError naming the file when it is not in the form above.
struct ReidCropKey {
  int identity{0};
  int camera{0};
  int sequence{0};
  int frame{0};
  int box_index{0};
};
ReidCropKey ParseReidCropName(const std::string& file_name);

}  // namespace tgrsim::dataset_builder
