#include "tracker/mot_boxes.h"

namespace tgrsim::tracker {

dataset::MotRow ToMotRow(int frame, const Tlwh& box, double confidence) {
  dataset::MotRow row;
  row.frame_index = frame;
  row.id = -1;
  row.x = box.left + 1.0;
  row.y = box.top + 1.0;
  row.width = box.width;
  row.height = box.height;
  row.confidence = confidence;
  return row;
}

Tlwh FromMotRow(const dataset::MotRow& row) { return {row.x - 1.0, row.y - 1.0, row.width, row.height}; }

}  // namespace tgrsim::tracker
