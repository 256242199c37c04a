#include "harness/scripted_events.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <numbers>
#include <set>

#include "common/input_error.h"

namespace tgrsim::harness {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// The 1-based frame at tour time t (the first frame at or after it), 0 for NaN; past the last
// frame: the last one.
int FrameAt(const std::vector<FrameRecord>& frames, double t) {
  if (std::isnan(t) || frames.empty()) return 0;
  for (size_t k = 0; k < frames.size(); ++k) {
    if (frames[k].time_s >= t - 1e-6) return static_cast<int>(k) + 1;
  }
  return static_cast<int>(frames.size());
}

const sim::PersonTruth* Find(const FrameRecord& frame, int id) {
  for (const sim::PersonTruth& p : frame.people) {
    if (p.id == id) return &p;
  }
  return nullptr;
}

std::string Percent(double share) {
  char text[32];
  std::snprintf(text, sizeof(text), "%.0f%%", 100.0 * share);
  return text;
}

std::string Fixed(double value, int digits = 2) {
  char text[48];
  std::snprintf(text, sizeof(text), "%.*f", digits, value);
  return text;
}

double BoxOverlapOfSecond(const sim::PixelBox& a, const sim::PixelBox& b) {
  const double w = std::min(a.right_px, b.right_px) - std::max(a.left_px, b.left_px);
  const double h = std::min(a.bottom_px, b.bottom_px) - std::max(a.top_px, b.top_px);
  if (w <= 0.0 || h <= 0.0 || b.Empty()) return 0.0;
  return w * h / (b.Width() * b.Height());
}

// Share of frames first..last (1-based, inclusive) for which `test` holds for the person.
template <class Test>
double ShareOf(const std::vector<FrameRecord>& frames, int first, int last, int id, Test test) {
  int count = 0;
  int total = 0;
  for (int f = std::max(first, 1); f <= last && f <= static_cast<int>(frames.size()); ++f) {
    const sim::PersonTruth* p = Find(frames[static_cast<size_t>(f - 1)], id);
    ++total;
    if (p != nullptr && test(*p)) ++count;
  }
  return total == 0 ? 0.0 : static_cast<double>(count) / total;
}

// The row of a ground-truth id in the timeline, -1 when it never was in the ground truth.
int RowOf(const metrics::IdTimeline& timeline, int id) {
  for (size_t r = 0; r < timeline.gt_ids.size(); ++r) {
    if (timeline.gt_ids[r] == id) return static_cast<int>(r);
  }
  return -1;
}

// The id matched in the latest frame of [first, last] (1-based), -1 when none.
int LastIdIn(const metrics::IdTimeline& timeline, int row, int first, int last) {
  if (row < 0) return -1;
  const std::vector<int>& ids = timeline.assigned[static_cast<size_t>(row)];
  for (int f = std::min(last, static_cast<int>(ids.size())); f >= std::max(first, 1); --f) {
    if (ids[static_cast<size_t>(f - 1)] >= 0) return ids[static_cast<size_t>(f - 1)];
  }
  return -1;
}

std::string IdText(int id) { return id < 0 ? std::string("-") : std::to_string(id); }

}  // namespace

std::vector<EventOutcome> CheckEvents(const sim::ScriptConfig& script, const std::vector<sim::ActionRecord>& records,
                                      const std::vector<FrameRecord>& frames, int group_size, double min_visibility,
                                      const RealisationRules& rules) {
  std::vector<EventOutcome> out;
  const double fps =
      frames.size() > 1 ? (frames.size() - 1) / std::max(frames.back().time_s - frames.front().time_s, 1e-9) : 25.0;
  for (size_t a = 0; a < script.actions.size(); ++a) {
    const sim::ScriptedAction& action = script.actions[a];
    if (action.event.empty()) continue;
    const sim::ActionRecord record = a < records.size() ? records[a] : sim::ActionRecord{};
    EventOutcome e;
    e.name = action.event;
    e.kind = action.kind;
    e.line = action.line;
    e.people = action.Actors();
    e.places_W = record.target_W;
    e.start_frame = FrameAt(frames, record.started_s);
    e.end_frame = std::isnan(record.ended_s) ? 0 : FrameAt(frames, record.ended_s);
    e.hold_first = FrameAt(frames, record.hold_start_s);
    e.hold_last = std::isnan(record.hold_end_s) ? 0 : FrameAt(frames, record.hold_end_s);
    auto hidden = [&](const sim::PersonTruth& p) { return !p.in_view || p.visibility < rules.hidden_visibility; };
    if (e.start_frame == 0) {
      e.finding = "never started: its trigger did not fire before the sequence ended";
      out.push_back(e);
      continue;
    }
    if (sim::IsRobotAction(action.kind)) {
      for (const sim::PersonTruth& p : frames[static_cast<size_t>(e.start_frame - 1)].people) {
        if (p.id <= group_size && p.in_view && p.visibility >= min_visibility) e.people.push_back(p.id);
      }
    }
    if (e.end_frame == 0 || e.hold_first == 0 || (e.hold_last == 0 && action.kind != sim::ActionKind::kWalkTo)) {
      e.finding = "did not end before the sequence did (started at frame " + std::to_string(e.start_frame) + ")";
      out.push_back(e);
      continue;
    }
    if (e.hold_last == 0) e.hold_last = e.hold_first;
    const int first = e.hold_first;
    const int last = std::max(e.hold_last, e.hold_first);
    const int id = action.person;
    auto need = [&](double share, double needed, const std::string& what) {
      e.premise_slack = share - needed;
      e.realised = share >= needed;
      e.finding = what + " for " + Percent(share) + " of it (needed " + Percent(needed) + ")";
    };
    switch (action.kind) {
      case sim::ActionKind::kHideBehind: {
        const double share = ShareOf(frames, first, last, id, hidden);
        need(share, rules.hide_share,
             "person " + std::to_string(id) + " was hidden (visibility < " + Fixed(rules.hidden_visibility, 2) +
                 ") during the hide");
        if (!e.realised) {
          e.finding = "person " + std::to_string(id) + " was visible for " + Percent(1.0 - share) + " of the hide (allowed " +
                      Percent(1.0 - rules.hide_share) + ")";
        }
        break;
      }
      case sim::ActionKind::kSwap: {
        const int other = action.with;
        // each ends where the other started
        double error_m = 0.0;
        const FrameRecord& end = frames[static_cast<size_t>(e.end_frame - 1)];
        for (int j = 0; j < 2; ++j) {
          const sim::PersonTruth* p = Find(end, j == 0 ? id : other);
          const Eigen::Vector2d& goal =
              record.start_W.size() == 2 ? record.start_W[static_cast<size_t>(1 - j)] : Eigen::Vector2d::Zero();
          error_m = std::max(error_m, p == nullptr ? 1e9 : (p->p_W.head<2>() - goal).norm());
        }
        const double place_slack = (rules.place_error_m - error_m) / rules.place_error_m;
        if (action.place.empty()) {
          e.premise_slack = place_slack;
          e.realised = error_m <= rules.place_error_m;
          e.finding =
              "each ended " + Fixed(error_m) + " m from where the other started (allowed " + Fixed(rules.place_error_m) + " m)";
          break;
        }
        int both = 0;
        for (int f = e.start_frame; f <= e.end_frame; ++f) {
          const sim::PersonTruth* p = Find(frames[static_cast<size_t>(f - 1)], id);
          const sim::PersonTruth* q = Find(frames[static_cast<size_t>(f - 1)], other);
          if (p != nullptr && q != nullptr && hidden(*p) && hidden(*q)) ++both;
        }
        const double both_s = both / fps;
        e.premise_slack = std::min(place_slack, both_s / rules.swap_hidden_s - 1.0);
        e.realised = error_m <= rules.place_error_m && both_s >= rules.swap_hidden_s;
        e.finding = "both hidden at once for " + Fixed(both_s, 1) + " s (needed " + Fixed(rules.swap_hidden_s, 1) +
                    " s); each ended " + Fixed(error_m) + " m from where the other started (allowed " +
                    Fixed(rules.place_error_m) + " m)";
        break;
      }
      case sim::ActionKind::kCross: {
        const int walk_first = first;
        const int walk_last = std::max(e.end_frame, first);
        if (action.with == 0) {
          const double share = ShareOf(frames, walk_first, walk_last, id, [](const sim::PersonTruth& p) { return p.in_view; });
          need(share, rules.cross_in_view_share, "person " + std::to_string(id) + " was in view during the walk across");
          break;
        }
        e.people.push_back(action.with);
        // the covered person must be there to be covered: in the considered ground truth as the walk across begins
        const sim::PersonTruth* covered = Find(frames[static_cast<size_t>(walk_first - 1)], action.with);
        if (covered == nullptr || !covered->in_view || covered->visibility < min_visibility) {
          e.premise_slack = -1.0;
          e.finding = "person " + std::to_string(action.with) + " was not in the considered ground truth (visibility " +
                      (covered == nullptr ? std::string("-") : Fixed(covered->visibility)) + " < " + Fixed(min_visibility) +
                      ") when the walk across began";
          break;
        }
        int overlapping = 0;
        for (int f = walk_first; f <= walk_last; ++f) {
          const sim::PersonTruth* p = Find(frames[static_cast<size_t>(f - 1)], id);
          const sim::PersonTruth* q = Find(frames[static_cast<size_t>(f - 1)], action.with);
          if (p == nullptr || q == nullptr || !p->in_view || !q->in_view) continue;
          if (BoxOverlapOfSecond(p->wb_amodal, q->wb_amodal) >= rules.cross_overlap && p->p_C.norm() < q->p_C.norm())
            ++overlapping;
        }
        const double s = overlapping / fps;
        e.premise_slack = s / rules.cross_overlap_s - 1.0;
        e.realised = s >= rules.cross_overlap_s;
        e.finding = "person " + std::to_string(id) + " covered " + Percent(rules.cross_overlap) + "+ of person " +
                    std::to_string(action.with) + "'s box, nearer the camera, for " + Fixed(s, 2) + " s (needed " +
                    Fixed(rules.cross_overlap_s, 2) + " s)";
        break;
      }
      case sim::ActionKind::kLeaveView: {
        const double share = ShareOf(frames, first, last, id, [](const sim::PersonTruth& p) { return !p.in_view; });
        need(share, rules.away_share, "person " + std::to_string(id) + " was out of the field of view during the absence");
        const sim::PersonTruth* back = Find(frames[static_cast<size_t>(e.end_frame - 1)], id);
        if (e.realised && (back == nullptr || !back->in_view)) {
          e.realised = false;
          e.finding += ", but was not back in view when the action ended";
        }
        break;
      }
      case sim::ActionKind::kLeaveGroup: {
        const double share = ShareOf(frames, first, last, id,
                                     [&](const sim::PersonTruth& p) { return !p.in_view || p.visibility < min_visibility; });
        need(share, rules.away_share, "person " + std::to_string(id) + " was out of the considered ground truth while away");
        break;
      }
      case sim::ActionKind::kAtViewBorder: {
        const double share = ShareOf(frames, first, last, id, [&](const sim::PersonTruth& p) {
          return p.in_view && p.visibility >= rules.border_visibility_min && p.visibility <= rules.border_visibility_max;
        });
        need(share, rules.border_share,
             "person " + std::to_string(id) + " was cut by the border (visibility " + Fixed(rules.border_visibility_min, 1) +
                 "-" + Fixed(rules.border_visibility_max, 1) + ")");
        break;
      }
      case sim::ActionKind::kHold: {
        int slow = 0;
        int total = 0;
        for (int f = std::max(first, 2); f <= last; ++f) {
          const sim::PersonTruth* p = Find(frames[static_cast<size_t>(f - 1)], id);
          const sim::PersonTruth* q = Find(frames[static_cast<size_t>(f - 2)], id);
          if (p == nullptr || q == nullptr) continue;
          ++total;
          if ((p->p_W - q->p_W).head<2>().norm() * fps < rules.standing_speed_mps) ++slow;
        }
        need(total == 0 ? 0.0 : static_cast<double>(slow) / total, rules.standing_share,
             "person " + std::to_string(id) + " stood (slower than " + Fixed(rules.standing_speed_mps, 1) + " m/s)");
        break;
      }
      case sim::ActionKind::kWalkTo: {
        // arrival: the hold's start, or (no hold) the walk's end
        const int arrival = action.for_s > 0.0 ? first : last;
        const sim::PersonTruth* p = Find(frames[static_cast<size_t>(arrival - 1)], id);
        const double error_m = p == nullptr || record.target_W.empty() ? 1e9 : (p->p_W.head<2>() - record.target_W[0]).norm();
        e.premise_slack = (rules.place_error_m - error_m) / rules.place_error_m;
        e.realised = error_m <= rules.place_error_m;
        e.finding = "person " + std::to_string(id) + " arrived " + Fixed(error_m) + " m from the target (allowed " +
                    Fixed(rules.place_error_m) + " m)";
        break;
      }
      case sim::ActionKind::kHeadSweep:
      case sim::ActionKind::kBaseTurn: {
        const bool head = action.kind == sim::ActionKind::kHeadSweep;
        double high = -1e9;
        double low = 1e9;
        for (int f = e.start_frame; f <= e.end_frame; ++f) {
          const FrameRecord& r = frames[static_cast<size_t>(f - 1)];
          const double angle =
              head ? r.pan_rad : std::remainder(r.base_heading_rad - record.robot_start_heading_rad, 2.0 * std::numbers::pi);
          high = std::max(high, angle);
          low = std::min(low, angle);
        }
        const double amplitude = action.amplitude_deg * std::numbers::pi / 180.0;
        const double reached = head ? std::min(high, -low) / amplitude : high / amplitude;
        e.premise_slack = reached - rules.robot_share;
        e.realised = reached >= rules.robot_share;
        e.finding = std::string(head ? "the head swept to +-" : "the base turned by ") +
                    Fixed(reached * action.amplitude_deg, 0) + " deg (needed " +
                    Fixed(rules.robot_share * action.amplitude_deg, 0) + " deg)";
        if (e.realised && e.people.empty()) {
          e.realised = false;
          e.finding += ", but no group member was in view when it started";
        }
        break;
      }
    }
    out.push_back(e);
  }
  return out;
}

std::string IdsAround(const EventOutcome& event, const metrics::IdTimeline& timeline, int window_frames) {
  std::string out;
  for (int id : event.people) {
    const int row = RowOf(timeline, id);
    const int before = LastIdIn(timeline, row, event.start_frame - window_frames, event.start_frame);
    const int after = event.end_frame == 0 ? -1 : LastIdIn(timeline, row, event.end_frame, event.end_frame + window_frames);
    out += (out.empty() ? "" : ", ") + std::string("P") + std::to_string(id) + " " + IdText(before) + " -> " + IdText(after);
  }
  return out;
}

std::vector<Verdict> JudgeEvents(const std::vector<Criterion>& criteria, const std::vector<EventOutcome>& events,
                                 const metrics::IdTimeline& timeline, double frame_rate_hz, double window_s, int group_size) {
  std::vector<Verdict> out;
  const int window = std::max(1, static_cast<int>(std::lround(window_s * frame_rate_hz)));
  const int frames = timeline.assigned.empty() ? 0 : static_cast<int>(timeline.assigned.front().size());
  for (const Criterion& c : criteria) {
    if (!c.OnEvent()) continue;
    Verdict v;
    v.criterion = c;
    v.value = kNaN;
    v.margin_s = kNaN;
    const auto found = std::find_if(events.begin(), events.end(), [&](const EventOutcome& e) { return e.name == c.event; });
    if (found == events.end()) throw std::logic_error("JudgeEvents: no event " + c.event);
    const EventOutcome& e = *found;
    if (!e.realised) {
      v.status = Verdict::Status::kNotJudged;
      v.detail = "its event was not realised";
      out.push_back(v);
      continue;
    }
    auto finish = [&](bool judged, bool passed) {
      v.status = !judged ? Verdict::Status::kInconclusive : passed ? Verdict::Status::kPass : Verdict::Status::kFail;
      v.passed = v.status == Verdict::Status::kPass;
      v.value = judged ? (passed ? 1.0 : 0.0) : kNaN;
    };
    switch (c.check) {
      case Criterion::EventCheck::kIdsKept: {
        v.first_frame = std::max(1, e.start_frame - window);
        v.last_frame = e.end_frame;
        bool judged = !e.people.empty();
        bool passed = true;
        double margin = std::numeric_limits<double>::infinity();
        for (int id : e.people) {
          const int row = RowOf(timeline, id);
          const int before = LastIdIn(timeline, row, v.first_frame, e.start_frame);
          int matched = 0;
          int last_id = -1;
          int run_start = 0;  // first frame of the final run of one id
          // after: from the person's return to the considered ground truth (a hide, an absence) on
          int back = 0;
          for (int f = e.end_frame; row >= 0 && f <= frames && back == 0; ++f) {
            if (timeline.assigned[static_cast<size_t>(row)][static_cast<size_t>(f - 1)] != -2) back = f;
          }
          const int after_last = back == 0 ? 0 : std::min(frames, back + window);
          v.last_frame = std::max(v.last_frame, after_last);
          for (int f = back; back > 0 && f <= after_last; ++f) {
            const int assigned = timeline.assigned[static_cast<size_t>(row)][static_cast<size_t>(f - 1)];
            if (assigned < 0) continue;
            ++matched;
            if (assigned != last_id) run_start = f;
            last_id = assigned;
          }
          v.frames_judged += matched;
          if (before < 0 || matched == 0) {
            judged = false;
            continue;
          }
          const double run_s = (after_last - run_start + 1) / frame_rate_hz;
          if (last_id != before) {
            passed = false;
            margin = std::min(margin, -run_s);
          } else {
            margin = std::min(margin, run_s);
          }
        }
        // one person who lost its id fails the event even if another gave no evidence
        finish(judged || !passed, passed);
        v.margin_s = (judged || !passed) && std::isfinite(margin) ? margin : kNaN;
        v.detail = "ids " + IdsAround(e, timeline, window);
        break;
      }
      case Criterion::EventCheck::kSameIdWithin: {
        const int id = e.people.empty() ? 0 : e.people.front();
        const int row = RowOf(timeline, id);
        const int before = LastIdIn(timeline, row, std::max(1, e.start_frame - window), e.hold_first);
        // the return: the first frame in the considered ground truth after the absence
        int back = 0;
        for (int f = e.hold_last; row >= 0 && f <= frames; ++f) {
          if (timeline.assigned[static_cast<size_t>(row)][static_cast<size_t>(f - 1)] != -2) {
            back = f;
            break;
          }
        }
        const int span = std::max(1, static_cast<int>(std::lround(c.threshold * frame_rate_hz)));
        v.first_frame = back;
        v.last_frame = back == 0 ? 0 : std::min(frames, back + span - 1);
        int settled = 0;  // first frame from which every matched frame to the window's end holds `before`
        for (int f = back; back > 0 && f <= v.last_frame; ++f) {
          const int assigned = timeline.assigned[static_cast<size_t>(row)][static_cast<size_t>(f - 1)];
          if (assigned < 0) continue;
          ++v.frames_judged;
          if (assigned == before) {
            if (settled == 0) settled = f;
          } else {
            settled = 0;
          }
        }
        const bool judged = before >= 0 && back > 0 && v.frames_judged > 0 && v.last_frame - back + 1 == span;
        finish(judged, settled > 0);
        if (judged && settled > 0) v.margin_s = (v.last_frame - settled + 1) / frame_rate_hz;
        if (judged && settled == 0) {
          // how late the id came back, if it did
          for (int f = v.last_frame + 1; f <= frames; ++f) {
            if (timeline.assigned[static_cast<size_t>(row)][static_cast<size_t>(f - 1)] == before) {
              v.margin_s = -(f - v.last_frame) / frame_rate_hz;
              break;
            }
          }
        }
        v.detail = "P" + std::to_string(id) + " held " + IdText(before) + " before, back at frame " + std::to_string(back) +
                   (settled > 0 ? ", id " + IdText(before) + " held from frame " + std::to_string(settled)
                                : ", id then " + IdText(LastIdIn(timeline, row, back, v.last_frame)));
        break;
      }
      case Criterion::EventCheck::kNoGroupId: {
        const int id = e.people.empty() ? 0 : e.people.front();
        const int row = RowOf(timeline, id);
        std::set<int> group_ids;
        for (size_t r = 0; r < timeline.gt_ids.size(); ++r) {
          if (timeline.gt_ids[r] > group_size) continue;
          for (int assigned : timeline.assigned[r]) {
            if (assigned >= 0) group_ids.insert(assigned);
          }
        }
        std::set<int> taken;
        std::set<int> own;
        v.first_frame = 1;
        v.last_frame = frames;
        for (int f = 1; row >= 0 && f <= frames; ++f) {
          const int assigned = timeline.assigned[static_cast<size_t>(row)][static_cast<size_t>(f - 1)];
          if (assigned < 0) continue;
          ++v.frames_judged;
          (group_ids.count(assigned) ? taken : own).insert(assigned);
        }
        finish(v.frames_judged > 0, taken.empty());
        std::string list;
        for (int t : taken) list += (list.empty() ? "" : " ") + std::to_string(t);
        std::string own_list;
        for (int t : own) own_list += (own_list.empty() ? "" : " ") + std::to_string(t);
        v.detail = "P" + std::to_string(id) + " got ids {" + own_list + "} of its own" +
                   (taken.empty() ? std::string() : " and {" + list + "} that group members held");
        break;
      }
    }
    out.push_back(v);
  }
  return out;
}

}  // namespace tgrsim::harness
