#include "harness/sequence_files.h"

#include <algorithm>
#include <charconv>
#include <cmath>

namespace tgrsim::harness {
namespace {

// Rounds to a multiple of 1 / per_unit (dividing the rounded integer gives the double nearest to it).
double Round(double value, double per_unit) { return std::round(value * per_unit) / per_unit; }

// Shortest text of a value rounded to a step (so that files stay readable and byte-stable).
void Append(std::string& text, double value, double per_unit) {
  char buffer[32];
  double rounded = Round(value, per_unit);
  if (rounded == 0.0) rounded = 0.0;  // no "-0"
  const auto result = std::to_chars(buffer, buffer + sizeof(buffer), rounded);
  text.append(buffer, result.ptr);
}

void AppendBox(std::string& text, const sim::PixelBox& box) {
  if (box.Empty()) {
    text += ",,,,";
    return;
  }
  text += ',';
  Append(text, box.left_px + 1.0, 100.0);
  text += ',';
  Append(text, box.top_px + 1.0, 100.0);
  text += ',';
  Append(text, box.Width(), 100.0);
  text += ',';
  Append(text, box.Height(), 100.0);
}

void AppendVector(std::string& text, const Eigen::Vector3d& v, double per_unit) {
  for (int k = 0; k < 3; ++k) {
    text += ',';
    Append(text, v[k], per_unit);
  }
}

}  // namespace

std::vector<dataset::MotRow> GroundTruthRows(const std::vector<FrameRecord>& frames, GtBox box, double min_visibility) {
  std::vector<dataset::MotRow> rows;
  for (const FrameRecord& frame : frames) {
    for (const sim::PersonTruth& person : frame.people) {
      const sim::PixelBox& b = box == GtBox::kWholeBody ? person.wb_amodal : person.hs_amodal;
      if (!person.in_view || b.Empty()) continue;
      const double visibility = box == GtBox::kWholeBody ? person.visibility : person.hs_visibility;
      dataset::MotRow row;
      row.frame_index = frame.frame;
      row.id = person.id;
      row.x = Round(b.left_px + 1.0, 100.0);
      row.y = Round(b.top_px + 1.0, 100.0);
      row.width = Round(b.Width(), 100.0);
      row.height = Round(b.Height(), 100.0);
      row.zero_marked = visibility >= min_visibility ? 1 : 0;
      row.confidence = row.zero_marked;
      row.class_id = 1;
      row.visibility = Round(visibility, 1e4);
      rows.push_back(row);
    }
  }
  return rows;
}

std::vector<tracker::TruthBox> DetectorTruth(const FrameRecord& record, double min_visibility) {
  const std::vector<FrameRecord> one = {record};
  std::vector<tracker::TruthBox> truth;
  for (const dataset::MotRow& row : GroundTruthRows(one, GtBox::kWholeBody, min_visibility)) {
    truth.push_back({row.id, {row.x - 1.0, row.y - 1.0, row.width, row.height}, {}, std::max(0.0, row.visibility), 0.0});
  }
  for (const dataset::MotRow& row : GroundTruthRows(one, GtBox::kHeadShoulder, min_visibility)) {
    for (tracker::TruthBox& t : truth) {
      if (t.id == row.id) {
        t.hs = {row.x - 1.0, row.y - 1.0, row.width, row.height};
        t.hs_visibility = std::max(0.0, row.visibility);
      }
    }
  }
  return truth;
}

std::string FormatTruthCsv(const std::vector<FrameRecord>& frames) {
  std::string text =
      "frame,id,in_view,"
      "wb_tight_left,wb_tight_top,wb_tight_width,wb_tight_height,"
      "wb_amodal_left,wb_amodal_top,wb_amodal_width,wb_amodal_height,"
      "hs_tight_left,hs_tight_top,hs_tight_width,hs_tight_height,"
      "hs_amodal_left,hs_amodal_top,hs_amodal_width,hs_amodal_height,"
      "wb_pixels,hs_pixels,visibility,hs_visibility,"
      "x_W_m,y_W_m,z_W_m,x_C_m,y_C_m,z_C_m,head_x_W_m,head_y_W_m,head_z_W_m\n";
  for (const FrameRecord& frame : frames) {
    for (const sim::PersonTruth& p : frame.people) {
      text += std::to_string(frame.frame) + ',' + std::to_string(p.id) + ',' + (p.in_view ? '1' : '0');
      AppendBox(text, p.wb_tight);
      AppendBox(text, p.wb_amodal);
      AppendBox(text, p.hs_tight);
      AppendBox(text, p.hs_amodal);
      text += ',' + std::to_string(p.wb_pixels) + ',' + std::to_string(p.hs_pixels) + ',';
      Append(text, p.visibility, 1e4);
      text += ',';
      Append(text, p.hs_visibility, 1e4);
      AppendVector(text, p.p_W, 1e4);
      AppendVector(text, p.p_C, 1e4);
      AppendVector(text, p.head_W, 1e4);
      text += '\n';
    }
  }
  return text;
}

std::string FormatFramesCsv(const std::vector<FrameRecord>& frames) {
  std::string text =
      "frame,time_s,phase,camera_x_W_m,camera_y_W_m,camera_z_W_m,camera_qw,camera_qx,camera_qy,camera_qz,"
      "base_x_W_m,base_y_W_m,base_heading_rad,pan_rad,tilt_rad\n";
  for (const FrameRecord& f : frames) {
    text += std::to_string(f.frame) + ',';
    Append(text, f.time_s, 1e6);
    text += ',' + f.phase;
    AppendVector(text, f.X_WC.translation(), 1e6);
    const Eigen::Quaterniond q(f.X_WC.linear());
    for (const double value : {q.w(), q.x(), q.y(), q.z()}) {
      text += ',';
      Append(text, value, 1e9);
    }
    text += ',';
    Append(text, f.base_p_W.x(), 1e6);
    text += ',';
    Append(text, f.base_p_W.y(), 1e6);
    for (const double value : {f.base_heading_rad, f.pan_rad, f.tilt_rad}) {
      text += ',';
      Append(text, value, 1e9);
    }
    text += '\n';
  }
  return text;
}

}  // namespace tgrsim::harness
