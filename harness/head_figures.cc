#include "harness/head_figures.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "assignment/linear_assignment.h"
#include "camera_model/camera_model.h"

namespace tgrsim::harness {
namespace {

bool AtExhibit(const FrameRecord& f) { return f.phase.rfind("dwell", 0) == 0; }

double Iou(const sim::PixelBox& a, const dataset::MotRow& row) {
  // MOTChallenge rows are 1-based: the 0-based left edge is x - 1
  const double left = row.x - 1.0;
  const double top = row.y - 1.0;
  const double ix = std::min(a.right_px, left + row.width) - std::max(a.left_px, left);
  const double iy = std::min(a.bottom_px, top + row.height) - std::max(a.top_px, top);
  if (ix <= 0.0 || iy <= 0.0) return 0.0;
  const double inter = ix * iy;
  return inter / (a.Width() * a.Height() + row.width * row.height - inter);
}

const sim::PersonTruth* Find(const FrameRecord& f, int id) {
  for (const sim::PersonTruth& p : f.people) {
    if (p.id == id) return &p;
  }
  return nullptr;
}

bool InView(const FrameRecord& f, int id) {
  const sim::PersonTruth* p = Find(f, id);
  return p != nullptr && p->in_view && p->visibility >= kHeadInViewVisibility;
}

bool InField(const FrameRecord& f, int id) {
  const sim::PersonTruth* p = Find(f, id);
  return p != nullptr && p->in_view && p->in_field >= kHeadInViewVisibility;
}

// The same rows by address (one frame's share of a sequence's).
std::map<int, int> MatchFrame(const FrameRecord& frame, const std::vector<const dataset::MotRow*>& rows) {
  std::vector<const sim::PersonTruth*> people;
  for (const sim::PersonTruth& p : frame.people) {
    if (p.in_view && !p.wb_amodal.Empty()) people.push_back(&p);
  }
  std::map<int, int> out;
  if (people.empty() || rows.empty()) return out;
  std::vector<double> cost(people.size() * rows.size(), 0.0);
  for (size_t i = 0; i < people.size(); ++i) {
    for (size_t j = 0; j < rows.size(); ++j) {
      const double iou = Iou(people[i]->wb_amodal, *rows[j]);
      cost[i * rows.size() + j] = iou >= kHeadMatchIou ? -iou : 0.0;
    }
  }
  const assignment::Assignment a =
      assignment::SolveLinearSumAssignment(cost, static_cast<int>(people.size()), static_cast<int>(rows.size()));
  for (size_t k = 0; k < a.row_indices.size(); ++k) {
    const size_t i = static_cast<size_t>(a.row_indices[k]);
    const size_t j = static_cast<size_t>(a.col_indices[k]);
    if (cost[i * rows.size() + j] < 0.0) out[rows[j]->id] = people[i]->id;
  }
  return out;
}

}  // namespace

bool AtStop(const FrameRecord& f) { return f.phase == "greeting" || f.phase.rfind("dwell", 0) == 0; }

std::map<int, int> MatchFrame(const FrameRecord& frame, const std::vector<dataset::MotRow>& rows) {
  std::vector<const dataset::MotRow*> pointers;
  for (const dataset::MotRow& row : rows) pointers.push_back(&row);
  return MatchFrame(frame, pointers);
}

std::vector<std::map<int, int>> MatchTracksToPeople(const std::vector<FrameRecord>& frames,
                                                    const std::vector<dataset::MotRow>& tracks) {
  std::vector<std::vector<const dataset::MotRow*>> by_frame(frames.size());
  for (const dataset::MotRow& row : tracks) {
    if (row.frame_index >= 1 && row.frame_index <= static_cast<int>(frames.size())) {
      by_frame[static_cast<size_t>(row.frame_index - 1)].push_back(&row);
    }
  }
  std::vector<std::map<int, int>> out(frames.size());
  for (size_t f = 0; f < frames.size(); ++f) out[f] = MatchFrame(frames[f], by_frame[f]);
  return out;
}

HeadReport ComputeHeadReport(const std::vector<FrameRecord>& frames, const std::vector<dataset::MotRow>& tracks,
                             const std::vector<HeadLogEntry>& log, int group_size, int vip, double frame_rate_hz) {
  HeadReport report;
  report.vip = vip;
  const std::vector<std::map<int, int>> matches = MatchTracksToPeople(frames, tracks);
  report.followed_person.assign(frames.size(), 0);
  report.followed_track.assign(frames.size(), -2);
  for (const HeadLogEntry& e : log) {
    if (e.frame < 1 || e.frame > static_cast<int>(frames.size()) || e.followed_id <= 0) continue;
    const size_t f = static_cast<size_t>(e.frame - 1);
    report.followed_track[f] = e.followed_id;
    if (report.vip_track_id == 0) {
      report.vip_track_id = e.followed_id;
      report.vip_track_frame = e.frame;
    }
    const auto it = matches[f].find(e.followed_id);
    if (it != matches[f].end()) report.followed_person[f] = it->second;
  }
  // the moment the head started to follow someone else: the first frame of the first spell, not
  // interrupted by a frame on the VIP, with at least kWrongPersonMinS of frames on another person
  // (a flicker of the tracker's ids for a frame or two is not the head turning away)
  const int min_frames = std::max(1, static_cast<int>(std::lround(kWrongPersonMinS * frame_rate_hz)));
  int spell_start = 0;
  int spell_other = 0;
  for (size_t f = 0; f < frames.size() && vip > 0 && report.wrong_frame == 0; ++f) {
    const int person = report.followed_person[f];
    if (person == vip) {
      spell_start = 0;
      spell_other = 0;
    } else if (person > 0) {
      if (spell_other == 0) spell_start = static_cast<int>(f) + 1;
      if (++spell_other >= min_frames) {
        report.wrong_frame = spell_start;
        report.wrong_person = report.followed_person[static_cast<size_t>(spell_start - 1)];
      }
    }
  }
  int stop_frames = 0;
  int all_in_view = 0;
  int all_in_field = 0;
  double members = 0.0;
  int vip_in_view = 0;
  int vip_centred = 0;
  int vip_frames = 0;  // stop frames after the head was given the VIP
  int vip_kept = 0;
  int vip_other = 0;
  std::vector<double> reacquire_s;
  for (size_t f = 0; f < frames.size();) {
    if (!AtStop(frames[f])) {
      ++f;
      continue;
    }
    // one stop: a run of frames of one dwell phase
    const size_t begin = f;
    while (f < frames.size() && frames[f].phase == frames[begin].phase) ++f;
    double reacquired = (f - begin) / frame_rate_hz;  // never: the whole stop
    bool all_tracked = false;
    for (size_t k = begin; k < f; ++k) {
      const FrameRecord& frame = frames[k];
      ++stop_frames;
      int seen = 0;
      for (int id = 1; id <= group_size; ++id) seen += InView(frame, id) ? 1 : 0;
      members += seen;
      all_in_view += seen == group_size ? 1 : 0;
      int framed = 0;
      for (int id = 1; id <= group_size; ++id) framed += InField(frame, id) ? 1 : 0;
      all_in_field += framed == group_size ? 1 : 0;
      int tracked = 0;
      for (int id = 1; id <= group_size; ++id) {
        bool covered = false;
        for (const auto& [track, person] : matches[k]) covered = covered || person == id;
        tracked += covered ? 1 : 0;
      }
      if (tracked == group_size && !all_tracked) {
        all_tracked = true;
        reacquired = (k - begin) / frame_rate_hz;
      }
      if (vip <= 0) continue;
      if (InView(frame, vip)) {
        ++vip_in_view;
        const sim::PersonTruth* p = Find(frame, vip);
        const Eigen::Vector3d middle_C = frame.X_WC.inverse() * (0.5 * (p->p_W + p->head_W));
        if (camera_model::AngleFromAxis(middle_C) <= kVipCentredDeg * std::numbers::pi / 180.0) ++vip_centred;
      }
      if (report.vip_track_frame > 0 && frame.frame >= report.vip_track_frame) {
        ++vip_frames;
        vip_kept += report.followed_person[k] == vip ? 1 : 0;
        vip_other += report.followed_person[k] > 0 && report.followed_person[k] != vip ? 1 : 0;
      }
    }
    if (AtExhibit(frames[begin])) reacquire_s.push_back(reacquired);
  }
  const double nan = std::numeric_limits<double>::quiet_NaN();
  auto share = [&](int n, int of) { return of > 0 ? static_cast<double>(n) / of : nan; };
  report.figures["GROUP_IN_VIEW"] = share(all_in_view, stop_frames);
  report.figures["GROUP_IN_FIELD"] = share(all_in_field, stop_frames);
  report.figures["GROUP_MEMBERS_IN_VIEW"] = stop_frames > 0 ? members / stop_frames : nan;
  double sum = 0.0;
  for (double s : reacquire_s) sum += s;
  report.figures["REACQUIRE_S"] = reacquire_s.empty() ? nan : sum / static_cast<double>(reacquire_s.size());
  if (vip > 0) {
    report.figures["VIP_IN_VIEW"] = share(vip_in_view, stop_frames);
    report.figures["VIP_CENTRED"] = share(vip_centred, stop_frames);
    // never given the VIP: the head followed no one, none of the stop frames counts as kept
    report.figures["VIP_ID_KEPT"] = report.vip_track_frame > 0 ? share(vip_kept, vip_frames) : (stop_frames > 0 ? 0.0 : nan);
    report.figures["VIP_FOLLOWED_OTHER"] = report.vip_track_frame > 0 ? share(vip_other, vip_frames) : 0.0;
  }
  return report;
}

}  // namespace tgrsim::harness
