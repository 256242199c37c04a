#include "harness/report_images.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <utility>
#include <vector>

#include <opencv2/imgproc.hpp>

namespace tgrsim::harness {
namespace {

cv::Rect ToRect(const sim::PixelBox& box) {
  return cv::Rect(cv::Point(static_cast<int>(std::floor(box.left_px)), static_cast<int>(std::floor(box.top_px))),
                  cv::Point(static_cast<int>(std::ceil(box.right_px)) - 1, static_cast<int>(std::ceil(box.bottom_px)) - 1));
}

}  // namespace

cv::Scalar IdColour(int id) {
  // hues a golden angle apart: consecutive ids differ strongly, and 20 ids stay apart
  const double hue = std::fmod(std::abs(static_cast<double>(id)) * 137.50776, 360.0) / 60.0;
  const double f = hue - std::floor(hue);
  const double v = 255.0;
  const double p = v * 0.25;
  const double q = v * (1.0 - 0.75 * f);
  const double t = v * (1.0 - 0.75 * (1.0 - f));
  switch (static_cast<int>(hue) % 6) {
    case 0: return {p, t, v};  // BGR
    case 1: return {p, v, q};
    case 2: return {t, v, p};
    case 3: return {v, q, p};
    case 4: return {v, p, t};
    default: return {q, p, v};
  }
}

void DrawGroundTruth(cv::Mat& bgr, const FrameRecord& frame, double min_visibility) {
  const double scale = bgr.cols / 1024.0;
  const int thickness = std::max(1, static_cast<int>(std::lround(2.0 * scale)));
  for (const sim::PersonTruth& person : frame.people) {
    if (!person.in_view) continue;
    const bool considered = person.visibility >= min_visibility;
    const cv::Scalar colour = considered ? IdColour(person.id) : cv::Scalar(150, 150, 150);
    cv::rectangle(bgr, ToRect(person.wb_amodal), colour, thickness);
    if (!person.hs_amodal.Empty()) cv::rectangle(bgr, ToRect(person.hs_amodal), cv::Scalar(0, 230, 255), thickness);
    char label[48];
    std::snprintf(label, sizeof(label), "%d  %.0f%%", person.id, 100.0 * person.visibility);
    const cv::Point anchor(static_cast<int>(person.wb_amodal.left_px) + 2,
                           std::max(14, static_cast<int>(person.wb_amodal.top_px) - 5));
    cv::putText(bgr, label, anchor, cv::FONT_HERSHEY_SIMPLEX, 0.6 * scale, cv::Scalar(0, 0, 0), thickness + 2);
    cv::putText(bgr, label, anchor, cv::FONT_HERSHEY_SIMPLEX, 0.6 * scale, colour, thickness);
  }
  char text[96];
  std::snprintf(text, sizeof(text), "frame %d  t %.1f s  %s", frame.frame, frame.time_s, frame.phase.c_str());
  const cv::Point corner(static_cast<int>(10 * scale), static_cast<int>(30 * scale));
  cv::putText(bgr, text, corner, cv::FONT_HERSHEY_SIMPLEX, 0.7 * scale, cv::Scalar(0, 0, 0), thickness + 2);
  cv::putText(bgr, text, corner, cv::FONT_HERSHEY_SIMPLEX, 0.7 * scale, cv::Scalar(255, 255, 255), thickness);
}

namespace {

void Text(cv::Mat& image, const std::string& text, cv::Point at, double scale, const cv::Scalar& colour, int thickness = 1) {
  cv::putText(image, text, at, cv::FONT_HERSHEY_SIMPLEX, scale, colour, thickness, cv::LINE_AA);
}

void OutlinedText(cv::Mat& image, const std::string& text, cv::Point at, double scale, const cv::Scalar& colour, int thickness) {
  cv::putText(image, text, at, cv::FONT_HERSHEY_SIMPLEX, scale, cv::Scalar(0, 0, 0), thickness + 2, cv::LINE_AA);
  cv::putText(image, text, at, cv::FONT_HERSHEY_SIMPLEX, scale, colour, thickness, cv::LINE_AA);
}

cv::Rect PixelRect(const sim::PixelBox& box, double scale = 1.0) {
  return cv::Rect(
      cv::Point(static_cast<int>(std::floor(box.left_px * scale)), static_cast<int>(std::floor(box.top_px * scale))),
      cv::Point(static_cast<int>(std::ceil(box.right_px * scale)) - 1, static_cast<int>(std::ceil(box.bottom_px * scale)) - 1));
}

// Phase kinds and their colours in the timeline header (BGR).
cv::Scalar PhaseColour(const std::string& phase) {
  if (phase.rfind("dwell", 0) == 0) return {170, 225, 170};
  if (phase.rfind("transit", 0) == 0) return {120, 190, 245};
  if (phase == "greeting") return {235, 200, 150};
  return {210, 210, 210};
}

std::string PhaseShort(const std::string& phase) {
  if (phase.rfind("dwell_", 0) == 0) return phase.substr(6);
  if (phase.rfind("transit_", 0) == 0) return "to " + phase.substr(8);
  if (phase == "greeting") return "greeting";
  return phase;
}

// Id switches close to an entry or exit (BGR orange): transients at the border of the view.
const cv::Scalar kBorderSwitchColour(0, 140, 255);
const cv::Scalar kHeadOnVipColour(60, 160, 40);    // BGR: green
const cv::Scalar kHeadOnOtherColour(40, 40, 210);  // red

// A re-appearance's marker: green when the first id and the id held 1 s later are the old one,
// yellow when only the later one is (a transient), orange when only the first one is, red otherwise.
cv::Scalar ReappearanceColour(const metrics::IdEvent& e) {
  if (e.recovered && e.settled_recovered) return {40, 160, 40};
  if (e.settled_recovered) return {0, 200, 230};
  if (e.recovered) return {0, 120, 250};
  return {30, 30, 220};
}

metrics::IdEvent Reappearance(bool recovered, bool settled_recovered) {
  metrics::IdEvent e;
  e.kind = metrics::IdEventKind::kReappearance;
  e.recovered = recovered;
  e.settled_recovered = settled_recovered;
  return e;
}

}  // namespace

void DrawRunOverlay(cv::Mat& bgr, const FrameRecord& frame, const std::vector<dataset::MotRow>& tracks, double min_visibility,
                    double box_scale) {
  const double scale = bgr.cols / 1024.0;
  const double font = std::max(0.75, scale);  // labels stay legible on a smaller overlay
  const int thin = std::max(1, static_cast<int>(std::lround(1.0 * scale)));
  const int thick = std::max(2, static_cast<int>(std::lround(3.0 * scale)));
  for (const sim::PersonTruth& person : frame.people) {
    if (!person.in_view) continue;
    const bool considered = person.visibility >= min_visibility;
    const cv::Scalar colour = considered ? cv::Scalar(255, 255, 255) : cv::Scalar(150, 150, 150);
    const cv::Rect box = PixelRect(person.wb_amodal, box_scale);
    cv::rectangle(bgr, box, colour, thin);
    char label[48];
    std::snprintf(label, sizeof(label), "P%d %.0f%%", person.id, 100.0 * person.visibility);
    OutlinedText(bgr, label, cv::Point(box.x + 2, std::max(static_cast<int>(14 * scale), box.y - static_cast<int>(5 * scale))),
                 0.5 * font, colour, thin);
  }
  for (const dataset::MotRow& t : tracks) {
    const cv::Scalar colour = IdColour(t.id);
    const cv::Rect r(
        cv::Point(static_cast<int>(std::lround((t.x - 1.0) * box_scale)), static_cast<int>(std::lround((t.y - 1.0) * box_scale))),
        cv::Size(static_cast<int>(std::lround(t.width * box_scale)), static_cast<int>(std::lround(t.height * box_scale))));
    cv::rectangle(bgr, r, colour, thick);
    OutlinedText(bgr, "T" + std::to_string(t.id), cv::Point(r.x + thick + 1, r.y + r.height - thick - 2), 0.6 * font, colour,
                 thin + 1);
  }
  char text[96];
  std::snprintf(text, sizeof(text), "frame %d  t %.1f s  %s", frame.frame, frame.time_s, frame.phase.c_str());
  OutlinedText(bgr, text, cv::Point(static_cast<int>(10 * scale), static_cast<int>(30 * font)), 0.7 * font,
               cv::Scalar(255, 255, 255), thin + 1);
  OutlinedText(bgr, "white: ground truth P<id>   colour: tracker T<id>",
               cv::Point(static_cast<int>(10 * scale), bgr.rows - static_cast<int>(14 * scale)), 0.55 * font,
               cv::Scalar(255, 255, 255), thin);
}

cv::Mat DrawIdTimeline(const metrics::IdTimeline& timeline, const std::vector<std::string>& phases, double frame_rate_hz,
                       const std::string& title, const std::vector<TimelineMark>& marks, const HeadRow& head) {
  const int frames =
      timeline.assigned.empty() ? static_cast<int>(phases.size()) : static_cast<int>(timeline.assigned.front().size());
  const int people = static_cast<int>(timeline.gt_ids.size());
  const int left = 80;
  const int right = 20;
  const int plot_w = std::clamp(frames, 960, 1600);  // wide enough for the legend
  const int title_h = 34;
  const int phase_h = 24;
  const int row_h = 26;
  const int gap = 6;
  const int axis_h = 34;
  const int legend_h = 64;
  const int top = title_h + phase_h + gap;
  const int rows = people + (head.person.empty() ? 0 : 1);
  const int height = top + rows * row_h + axis_h + legend_h;
  cv::Mat image(height, left + plot_w + right, CV_8UC3, cv::Scalar(255, 255, 255));
  auto x_of = [&](double frame_index) {  // 0-based frame -> column
    return left + static_cast<int>(std::floor(frame_index * plot_w / std::max(1, frames)));
  };
  Text(image, title, cv::Point(left, 24), 0.6, cv::Scalar(0, 0, 0), 1);
  // phases: one band per run of equal labels
  for (int f = 0; f < frames && f < static_cast<int>(phases.size());) {
    int end = f;
    while (end < static_cast<int>(phases.size()) && end < frames &&
           phases[static_cast<size_t>(end)] == phases[static_cast<size_t>(f)])
      ++end;
    const cv::Rect band(cv::Point(x_of(f), title_h), cv::Point(std::max(x_of(f) + 1, x_of(end)), title_h + phase_h));
    cv::rectangle(image, band, PhaseColour(phases[static_cast<size_t>(f)]), cv::FILLED);
    cv::line(image, band.tl(), cv::Point(band.x, top + people * row_h), cv::Scalar(200, 200, 200), 1);
    const std::string label = PhaseShort(phases[static_cast<size_t>(f)]);
    int baseline = 0;
    const cv::Size size = cv::getTextSize(label, cv::FONT_HERSHEY_SIMPLEX, 0.4, 1, &baseline);
    if (size.width + 4 < band.width)
      Text(image, label, cv::Point(band.x + (band.width - size.width) / 2, title_h + 16), 0.4, cv::Scalar(40, 40, 40));
    f = end;
  }
  Text(image, "phase", cv::Point(8, title_h + 16), 0.45, cv::Scalar(0, 0, 0));
  // one row per person: the state at each column's first frame
  for (int p = 0; p < people; ++p) {
    const int y0 = top + p * row_h;
    Text(image, "person " + std::to_string(timeline.gt_ids[static_cast<size_t>(p)]), cv::Point(8, y0 + 17), 0.45,
         cv::Scalar(0, 0, 0));
    const std::vector<int>& row = timeline.assigned[static_cast<size_t>(p)];
    for (int x = 0; x < plot_w; ++x) {
      const auto f0 = static_cast<int>(static_cast<long long>(x) * frames / plot_w);
      const int f1 = std::max(f0 + 1, static_cast<int>(static_cast<long long>(x + 1) * frames / plot_w));
      // a column shows a track if any of its frames has one (the first), else grey if in view
      int state = -2;
      for (int f = f0; f < f1 && f < frames; ++f) {
        const int s = row[static_cast<size_t>(f)];
        if (s >= 0) {
          state = s;
          break;
        }
        state = std::max(state, s);
      }
      const cv::Scalar colour = state >= 0    ? IdColour(state)
                                : state == -1 ? cv::Scalar(170, 170, 170)
                                              : cv::Scalar(250, 250, 250);
      cv::line(image, cv::Point(left + x, y0 + 3), cv::Point(left + x, y0 + row_h - 4), colour, 1);
    }
    cv::rectangle(image, cv::Rect(left, y0 + 2, plot_w, row_h - 5), cv::Scalar(210, 210, 210), 1);
  }
  // whom the head followed: a run of columns per person, labelled where there is room
  if (!head.person.empty()) {
    const int y0 = top + people * row_h;
    Text(image, "head on", cv::Point(8, y0 + 17), 0.45, cv::Scalar(0, 0, 0));
    std::vector<int> column(static_cast<size_t>(plot_w), 0);
    for (int x = 0; x < plot_w; ++x) {
      const auto f0 = static_cast<int>(static_cast<long long>(x) * frames / plot_w);
      const int f1 = std::max(f0 + 1, static_cast<int>(static_cast<long long>(x + 1) * frames / plot_w));
      for (int f = f0; f < f1 && f < static_cast<int>(head.person.size()); ++f) {
        const int p = head.person[static_cast<size_t>(f)];
        if (p > 0) {
          column[static_cast<size_t>(x)] = p;
          if (p != head.vip) break;  // someone else shows, however short
        }
      }
    }
    for (int x = 0; x < plot_w;) {
      int end = x;
      while (end < plot_w && column[static_cast<size_t>(end)] == column[static_cast<size_t>(x)]) ++end;
      const int p = column[static_cast<size_t>(x)];
      const cv::Scalar colour = p == 0 ? cv::Scalar(250, 250, 250) : p == head.vip ? kHeadOnVipColour : kHeadOnOtherColour;
      cv::rectangle(image, cv::Rect(cv::Point(left + x, y0 + 3), cv::Point(left + end - 1, y0 + row_h - 4)), colour, cv::FILLED);
      if (p > 0 && end - x > 28)
        Text(image, "P" + std::to_string(p), cv::Point(left + x + 3, y0 + 17), 0.4, cv::Scalar(255, 255, 255));
      x = end;
    }
    cv::rectangle(image, cv::Rect(left, y0 + 2, plot_w, row_h - 5), cv::Scalar(210, 210, 210), 1);
  }
  // events
  for (const metrics::IdEvent& e : timeline.events) {
    const auto it = std::find(timeline.gt_ids.begin(), timeline.gt_ids.end(), e.gt_id);
    if (it == timeline.gt_ids.end()) continue;
    const int y0 = top + static_cast<int>(it - timeline.gt_ids.begin()) * row_h;
    const int x = x_of(e.frame - 1);
    if (e.kind == metrics::IdEventKind::kIdSwitch) {
      cv::line(image, cv::Point(x, y0 + 1), cv::Point(x, y0 + row_h - 2),
               e.near_entry_exit ? kBorderSwitchColour : cv::Scalar(0, 0, 0), 2);
    } else if (e.kind == metrics::IdEventKind::kReappearance) {
      const cv::Scalar colour = ReappearanceColour(e);
      const std::vector<cv::Point> triangle = {{x - 6, y0 + 1}, {x + 6, y0 + 1}, {x, y0 + 11}};
      cv::fillConvexPoly(image, triangle, colour, cv::LINE_AA);
      cv::polylines(image, std::vector<std::vector<cv::Point>>{triangle}, true, cv::Scalar(255, 255, 255), 1, cv::LINE_AA);
    }
  }
  // scripted events: a frame over each of their people's rows, named
  for (const TimelineMark& mark : marks) {
    const cv::Scalar colour = mark.realised ? cv::Scalar(200, 80, 0) : cv::Scalar(200, 0, 200);
    for (int id : mark.people) {
      const auto it = std::find(timeline.gt_ids.begin(), timeline.gt_ids.end(), id);
      const bool on_head = id == 0 && !head.person.empty();
      if ((it == timeline.gt_ids.end() && !on_head) || mark.first_frame <= 0) continue;
      const int y0 = top + (on_head ? people : static_cast<int>(it - timeline.gt_ids.begin())) * row_h;
      const int x0 = x_of(mark.first_frame - 1);
      const int x1 = std::max(x0 + 2, x_of(std::max(mark.last_frame, mark.first_frame)));
      cv::rectangle(image, cv::Rect(cv::Point(x0, y0 + 1), cv::Point(x1, y0 + row_h - 2)), colour, 2);
      OutlinedText(image, mark.name + (mark.realised ? "" : " (not realised)"), cv::Point(x0 + 3, y0 + row_h - 7), 0.38, colour,
                   1);
    }
  }
  // time axis
  const int axis_y = top + rows * row_h + 4;
  const double seconds = frames / frame_rate_hz;
  const double step_s = seconds > 600 ? 60 : seconds > 240 ? 30 : seconds > 60 ? 10 : seconds > 20 ? 5 : 1;
  for (double s = 0.0; s <= seconds + 1e-9; s += step_s) {
    const int x = x_of(s * frame_rate_hz);
    cv::line(image, cv::Point(x, axis_y), cv::Point(x, axis_y + 5), cv::Scalar(0, 0, 0), 1);
    char label[32];
    std::snprintf(label, sizeof(label), "%.0f", s);
    Text(image, label, cv::Point(x - 8, axis_y + 20), 0.4, cv::Scalar(0, 0, 0));
  }
  Text(image, "time (s)", cv::Point(8, axis_y + 20), 0.45, cv::Scalar(0, 0, 0));
  // legend
  int lx = left;
  const int ly = axis_y + axis_h + 4;
  auto swatch = [&](const cv::Scalar& colour, const std::string& label) {
    cv::rectangle(image, cv::Rect(lx, ly - 10, 14, 12), colour, cv::FILLED);
    cv::rectangle(image, cv::Rect(lx, ly - 10, 14, 12), cv::Scalar(120, 120, 120), 1);
    Text(image, label, cv::Point(lx + 18, ly), 0.42, cv::Scalar(0, 0, 0));
    lx += 26 + cv::getTextSize(label, cv::FONT_HERSHEY_SIMPLEX, 0.42, 1, nullptr).width;
  };
  swatch(cv::Scalar(250, 250, 250), "not in view");
  swatch(cv::Scalar(170, 170, 170), "in view, no track");
  swatch(IdColour(1), "colour: tracker id");
  for (const bool border : {false, true}) {
    cv::line(image, cv::Point(lx + 5, ly - 11), cv::Point(lx + 5, ly + 2), border ? kBorderSwitchColour : cv::Scalar(0, 0, 0), 2);
    const std::string label = border ? "id switch within 1 s of entry / exit" : "id switch";
    Text(image, label, cv::Point(lx + 14, ly), 0.42, cv::Scalar(0, 0, 0));
    lx += 24 + cv::getTextSize(label, cv::FONT_HERSHEY_SIMPLEX, 0.42, 1, nullptr).width;
  }
  lx = left;
  const int ly2 = ly + 20;
  const std::pair<metrics::IdEvent, std::string> kinds[] = {{Reappearance(true, true), "back with its old id"},
                                                            {Reappearance(false, true), "old id only after a transient"},
                                                            {Reappearance(true, false), "old id lost again"},
                                                            {Reappearance(false, false), "another id"}};
  for (const auto& [event, label] : kinds) {
    const std::vector<cv::Point> triangle = {{lx, ly2 - 10}, {lx + 12, ly2 - 10}, {lx + 6, ly2}};
    cv::fillConvexPoly(image, triangle, ReappearanceColour(event), cv::LINE_AA);
    Text(image, label, cv::Point(lx + 16, ly2), 0.42, cv::Scalar(0, 0, 0));
    lx += 28 + cv::getTextSize(label, cv::FONT_HERSHEY_SIMPLEX, 0.42, 1, nullptr).width;
  }
  if (!head.person.empty()) {
    for (const auto& [colour, label] :
         {std::pair{kHeadOnVipColour, "head on the VIP"}, std::pair{kHeadOnOtherColour, "head on someone else"}}) {
      cv::rectangle(image, cv::Rect(lx, ly2 - 10, 14, 12), colour, cv::FILLED);
      Text(image, label, cv::Point(lx + 18, ly2), 0.42, cv::Scalar(0, 0, 0));
      lx += 26 + cv::getTextSize(label, cv::FONT_HERSHEY_SIMPLEX, 0.42, 1, nullptr).width;
    }
  }
  return image;
}

cv::Mat DrawHallPaths(const sim::HallConfig& hall, const std::vector<FrameRecord>& frames, const std::vector<HallPlace>& places,
                      const std::string& title) {
  constexpr double kPxPerM = 40.0;
  const int margin = 30;
  const int title_h = 30;
  const int width = static_cast<int>(std::ceil(hall.length_m * kPxPerM)) + 2 * margin;
  const int height = static_cast<int>(std::ceil(hall.width_m * kPxPerM)) + 2 * margin + title_h;
  cv::Mat image(height, width, CV_8UC3, cv::Scalar(255, 255, 255));
  auto at = [&](const Eigen::Vector2d& p_W) {
    return cv::Point(margin + static_cast<int>(std::lround(p_W.x() * kPxPerM)),
                     title_h + margin + static_cast<int>(std::lround((hall.width_m - p_W.y()) * kPxPerM)));
  };
  auto metres = [&](double m) { return std::max(1, static_cast<int>(std::lround(m * kPxPerM))); };
  Text(image, title, cv::Point(margin, 22), 0.55, cv::Scalar(0, 0, 0), 1);
  cv::rectangle(image, at({0.0, hall.width_m}), at({hall.length_m, 0.0}), cv::Scalar(60, 60, 60), 2);
  const cv::Scalar obstacle(150, 150, 150);
  for (const sim::Exhibit& e : hall.exhibits) {
    const Eigen::Vector2d half(0.5 * e.stand_size_m.x(), 0.5 * e.stand_size_m.y());
    cv::rectangle(image, at(e.p_W + Eigen::Vector2d(-half.x(), half.y())), at(e.p_W + Eigen::Vector2d(half.x(), -half.y())),
                  cv::Scalar(40, 90, 140), cv::FILLED);
    Text(image, e.name, at(e.p_W) + cv::Point(14, 4), 0.45, cv::Scalar(40, 90, 140), 1);
  }
  for (size_t k = 0; k < hall.pillars.size(); ++k) {
    cv::circle(image, at(hall.pillars[k].p_W), metres(hall.pillars[k].radius_m), obstacle, cv::FILLED, cv::LINE_AA);
    Text(image, "pillar " + std::to_string(k + 1), at(hall.pillars[k].p_W) + cv::Point(metres(hall.pillars[k].radius_m) + 2, -4),
         0.35, cv::Scalar(90, 90, 90));
  }
  for (size_t k = 0; k < hall.cases.size(); ++k) {
    const sim::DisplayCase& c = hall.cases[k];
    const Eigen::Vector2d half(0.5 * c.size_m.x(), 0.5 * c.size_m.y());
    cv::rectangle(image, at(c.p_W + Eigen::Vector2d(-half.x(), half.y())), at(c.p_W + Eigen::Vector2d(half.x(), -half.y())),
                  obstacle, cv::FILLED);
    Text(image, "case " + std::to_string(k + 1), at(c.p_W + half) + cv::Point(2, -2), 0.35, cv::Scalar(90, 90, 90));
  }
  if (frames.empty()) return image;
  // the robot
  for (size_t f = 1; f < frames.size(); ++f)
    cv::line(image, at(frames[f - 1].base_p_W), at(frames[f].base_p_W), cv::Scalar(0, 0, 0), 2);
  const FrameRecord& first = frames.front();
  const Eigen::Vector2d axis = first.X_WC.linear().col(2).head<2>();
  if (axis.norm() > 1e-6) {
    cv::arrowedLine(image, at(first.base_p_W), at(first.base_p_W + 0.8 * axis.normalized()), cv::Scalar(0, 0, 0), 2, cv::LINE_AA,
                    0, 0.3);
  }
  cv::circle(image, at(first.base_p_W), metres(0.3), cv::Scalar(0, 0, 0), 2, cv::LINE_AA);
  // the people: thick in view, thin out of it
  std::vector<int> ids;
  for (const FrameRecord& r : frames) {
    for (const sim::PersonTruth& p : r.people) {
      if (std::find(ids.begin(), ids.end(), p.id) == ids.end()) ids.push_back(p.id);
    }
  }
  std::sort(ids.begin(), ids.end());
  for (int id : ids) {
    const cv::Scalar colour = IdColour(id);
    const sim::PersonTruth* last = nullptr;
    for (const FrameRecord& r : frames) {
      const sim::PersonTruth* now = nullptr;
      for (const sim::PersonTruth& p : r.people) {
        if (p.id == id) now = &p;
      }
      if (now == nullptr) continue;
      if (last != nullptr) {
        cv::line(image, at(last->p_W.head<2>()), at(now->p_W.head<2>()), colour, now->in_view ? 3 : 1, cv::LINE_AA);
      }
      last = now;
    }
    if (last != nullptr) {
      cv::circle(image, at(last->p_W.head<2>()), 4, colour, cv::FILLED, cv::LINE_AA);
      OutlinedText(image, "P" + std::to_string(id), at(last->p_W.head<2>()) + cv::Point(5, -5), 0.45, colour, 1);
    }
  }
  std::vector<std::string> labelled;  // an event with several places is named once
  for (const HallPlace& place : places) {
    const cv::Scalar colour = place.realised ? cv::Scalar(200, 80, 0) : cv::Scalar(200, 0, 200);
    cv::drawMarker(image, at(place.p_W), colour, cv::MARKER_TILTED_CROSS, 14, 2, cv::LINE_AA);
    if (std::find(labelled.begin(), labelled.end(), place.label) != labelled.end()) continue;
    labelled.push_back(place.label);
    OutlinedText(image, place.label, at(place.p_W) + cv::Point(8, 14), 0.4, colour, 1);
  }
  return image;
}

cv::Mat DrawDistanceHistogram(const std::vector<DistancePanel>& panels, double tau, const std::string& title) {
  constexpr int kPanelW = 520;
  constexpr int kPanelH = 340;
  constexpr int kMarginL = 50;
  constexpr int kMarginR = 20;
  constexpr int kMarginT = 110;
  constexpr int kMarginB = 60;
  constexpr int kBins = 60;
  const int panel_count = std::max<int>(1, static_cast<int>(panels.size()));
  cv::Mat image(kMarginT + kPanelH + kMarginB, panel_count * (kMarginL + kPanelW + kMarginR), CV_8UC3, cv::Scalar(255, 255, 255));
  Text(image, title, {10, 24}, 0.6, {0, 0, 0}, 1);
  // one distance range for all panels: [0, the largest distance rounded up to 0.1], at least [0, 1]
  double top = std::max(1.0, tau);
  for (const DistancePanel& p : panels) {
    for (const std::vector<double>* v : {&p.same, &p.different}) {
      for (double d : *v) {
        if (std::isfinite(d)) top = std::max(top, std::min(2.0, d));
      }
    }
  }
  top = std::ceil(top * 10.0 - 1e-9) / 10.0;
  const double bin_w = top / kBins;
  auto histogram = [&](const std::vector<double>& v) {
    std::vector<double> h(kBins, 0.0);
    for (double d : v) {
      if (!std::isfinite(d)) continue;
      const int b = static_cast<int>(std::clamp(std::floor(d / bin_w), 0.0, kBins - 1.0));
      h[static_cast<size_t>(b)] += 1.0;
    }
    for (double& x : h) x /= std::max<size_t>(1, v.size());
    return h;
  };
  const cv::Scalar kSame(60, 160, 40);
  const cv::Scalar kDifferent(40, 40, 220);
  for (int p = 0; p < static_cast<int>(panels.size()); ++p) {
    const DistancePanel& panel = panels[static_cast<size_t>(p)];
    const int x0 = p * (kMarginL + kPanelW + kMarginR) + kMarginL;
    const int y0 = kMarginT + kPanelH;  // the x axis
    const std::vector<double> same = histogram(panel.same);
    const std::vector<double> different = histogram(panel.different);
    double peak = 1e-9;
    for (size_t b = 0; b < same.size(); ++b) peak = std::max({peak, same[b], different[b]});
    auto x_of = [&](double d) { return x0 + static_cast<int>(std::lround(d / top * kPanelW)); };
    auto y_of = [&](double share) { return y0 - static_cast<int>(std::lround(share / peak * (kPanelH - 10))); };
    for (const auto& [h, colour] : {std::pair{&different, kDifferent}, std::pair{&same, kSame}}) {
      cv::Mat layer = image.clone();
      for (int b = 0; b < kBins; ++b) {
        const double share = (*h)[static_cast<size_t>(b)];
        if (share <= 0.0) continue;
        cv::rectangle(layer, cv::Point(x_of(b * bin_w), y_of(share)), cv::Point(x_of((b + 1) * bin_w) - 1, y0), colour,
                      cv::FILLED);
      }
      cv::addWeighted(layer, 0.45, image, 0.55, 0.0, image);
    }
    cv::line(image, {x0, y0}, {x0 + kPanelW, y0}, {0, 0, 0}, 1);
    cv::line(image, {x0, y0}, {x0, kMarginT}, {0, 0, 0}, 1);
    for (int t = 0; t <= static_cast<int>(std::lround(top * 10.0)); t += 2) {
      const int x = x_of(t / 10.0);
      cv::line(image, {x, y0}, {x, y0 + 4}, {0, 0, 0}, 1);
      char label[16];
      std::snprintf(label, sizeof(label), "%.1f", t / 10.0);
      Text(image, label, {x - 10, y0 + 18}, 0.4, {0, 0, 0});
    }
    Text(image, "cosine distance (mean over the gallery)", {x0 + 120, y0 + 40}, 0.45, {0, 0, 0});
    Text(image, "share", {x0 - 45, kMarginT + 10}, 0.4, {0, 0, 0});
    const int xt = x_of(tau);
    for (int y = kMarginT; y < y0; y += 8) cv::line(image, {xt, y}, {xt, std::min(y0, y + 4)}, {0, 0, 0}, 1);
    char tau_label[32];
    std::snprintf(tau_label, sizeof(tau_label), "tau %.2f", tau);
    Text(image, tau_label, {xt + 4, kMarginT + 12}, 0.45, {0, 0, 0});
    const auto above = std::count_if(panel.same.begin(), panel.same.end(), [&](double d) { return d > tau; });
    const auto below = std::count_if(panel.different.begin(), panel.different.end(), [&](double d) { return d <= tau; });
    char line1[160];
    char line2[160];
    std::snprintf(line1, sizeof(line1), "same person: %zu pairs, %.3f above tau", panel.same.size(),
                  panel.same.empty() ? 0.0 : static_cast<double>(above) / panel.same.size());
    std::snprintf(line2, sizeof(line2), "other person: %zu pairs, %.3f at or below tau", panel.different.size(),
                  panel.different.empty() ? 0.0 : static_cast<double>(below) / panel.different.size());
    Text(image, panel.title, {x0, kMarginT - 48}, 0.55, {0, 0, 0}, 1);
    Text(image, line1, {x0, kMarginT - 28}, 0.45, kSame, 1);
    Text(image, line2, {x0, kMarginT - 10}, 0.45, kDifferent, 1);
  }
  return image;
}

}  // namespace tgrsim::harness
