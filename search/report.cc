#include "search/report.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <set>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "common/input_error.h"
#include "search/search.h"

namespace tgrsim::search {
namespace {

namespace fs = std::filesystem;

std::string CsvField(const std::string& text) {
  if (text.find_first_of(",\"\n") == std::string::npos) return text;
  std::string quoted = "\"";
  for (char c : text) quoted += c == '"' ? std::string("\"\"") : std::string(1, c);
  return quoted + "\"";
}

// Six decimals: enough for margins and slacks, and no binary noise in the file.
std::string Num(double value) { return std::isfinite(value) ? ShortestText(std::round(value * 1e6) / 1e6) : ""; }

std::string Fixed(double value, int digits) {
  if (!std::isfinite(value)) return "n/a";
  char text[40];
  std::snprintf(text, sizeof(text), "%.*f", digits, value);
  return text;
}

// A plot's frame: data coordinates -> pixels, with axes, ticks and labels.
struct PlotFrame {
  cv::Mat image;
  cv::Rect area;
  double x0, x1, y0, y1;
  PlotFrame(int width, int height, double x_low, double x_high, double y_low, double y_high)
      : image(height, width, CV_8UC3, cv::Scalar(255, 255, 255)),
        area(70, 30, width - 100, height - 90),
        x0(x_low),
        x1(x_high > x_low ? x_high : x_low + 1),
        y0(y_low),
        y1(y_high > y_low ? y_high : y_low + 1) {
    cv::rectangle(image, area, cv::Scalar(0, 0, 0), 1);
  }
  cv::Point At(double x, double y) const {
    return {area.x + static_cast<int>(std::lround((x - x0) / (x1 - x0) * area.width)),
            area.y + area.height - static_cast<int>(std::lround((y - y0) / (y1 - y0) * area.height))};
  }
  void Text(const std::string& text, cv::Point at, double scale = 0.45, cv::Scalar colour = {0, 0, 0}) {
    cv::putText(image, text, at, cv::FONT_HERSHEY_SIMPLEX, scale, colour, 1, cv::LINE_AA);
  }
  void Axes(const std::string& x_label, const std::string& y_label, const std::string& title) {
    for (int k = 0; k <= 4; ++k) {
      const double x = x0 + (x1 - x0) * k / 4;
      const double y = y0 + (y1 - y0) * k / 4;
      Text(ShortestText(std::round(x * 100) / 100), At(x, y0) + cv::Point(-10, 18), 0.4);
      Text(ShortestText(std::round(y * 100) / 100), At(x0, y) + cv::Point(-60, 4), 0.4);
    }
    Text(x_label, {area.x + area.width / 2 - 60, image.rows - 20});
    Text(title, {area.x, 14}, 0.45);
    Text(y_label, {5, area.y - 4}, 0.4);
  }
};

// The parameter's value at u, as a number on its axis (a choice: its index).
double AxisValue(const Parameter& p, double u) {
  if (p.kind == Parameter::Kind::kChoice) return std::floor(u * p.choices.size());
  if (p.kind == Parameter::Kind::kInteger) return p.low + std::floor(u * (p.high - p.low + 1));
  return p.low + u * (p.high - p.low);
}

void WriteCurve(const SearchSpace& space, const std::vector<RunRecord>& records, const fs::path& file) {
  std::vector<int> failures{0};
  std::vector<int> distinct{0};
  std::vector<RunRecord> so_far;
  for (const RunRecord& r : records) {
    so_far.push_back(r);
    failures.push_back(failures.back() + (r.verdict == RunVerdict::kFail ? 1 : 0));
    distinct.push_back(CountDistinctFailures(space, so_far));
  }
  std::string csv = "run,failures,distinct_failures\n";
  for (size_t k = 1; k < failures.size(); ++k) {
    csv += std::to_string(k) + "," + std::to_string(failures[k]) + "," + std::to_string(distinct[k]) + "\n";
  }
  WriteFileAtomically(file.parent_path() / "failures_per_run.csv", csv);
  PlotFrame plot(720, 420, 0, static_cast<double>(records.size()), 0, std::max(1, failures.back()));
  for (size_t k = 1; k < failures.size(); ++k) {
    cv::line(plot.image, plot.At(k - 1.0, failures[k - 1]), plot.At(static_cast<double>(k), failures[k]), {40, 40, 220}, 2,
             cv::LINE_AA);
    cv::line(plot.image, plot.At(k - 1.0, distinct[k - 1]), plot.At(static_cast<double>(k), distinct[k]), {60, 60, 60}, 2,
             cv::LINE_AA);
  }
  plot.Axes("runs", "failures", "failures found per run");
  plot.Text("failures", {plot.area.x + 10, plot.area.y + 20}, 0.45, {40, 40, 220});
  plot.Text("distinct failures", {plot.area.x + 10, plot.area.y + 40}, 0.45, {60, 60, 60});
  if (!cv::imwrite(file.string(), plot.image)) throw InputError(file.string() + ": cannot write the plot");
}

void WriteScatter(const SearchSpace& space, const std::vector<RunRecord>& records, const std::vector<size_t>& order,
                  const fs::path& file) {
  const size_t a = order[0];
  const bool two = order.size() > 1;
  const size_t b = two ? order[1] : 0;
  const Parameter& pa = space.parameters[a];
  double lo_a = AxisValue(pa, 0.0), hi_a = AxisValue(pa, std::nextafter(1.0, 0.0));
  double lo_b = -1.0, hi_b = 1.0;
  if (two) {
    lo_b = AxisValue(space.parameters[b], 0.0);
    hi_b = AxisValue(space.parameters[b], std::nextafter(1.0, 0.0));
  } else {
    for (const RunRecord& r : records) {
      if (std::isfinite(r.robustness)) lo_b = std::min(lo_b, r.robustness), hi_b = std::max(hi_b, r.robustness);
    }
  }
  PlotFrame plot(720, 520, lo_a, hi_a, lo_b, hi_b);
  double scale = 0.0;
  for (const RunRecord& r : records) {
    if (std::isfinite(r.robustness)) scale = std::max(scale, std::abs(r.robustness));
  }
  scale = std::max(scale, 1e-9);
  for (const RunRecord& r : records) {
    const double y = two ? AxisValue(space.parameters[b], r.u[b]) : r.robustness;
    const cv::Point at = plot.At(AxisValue(pa, r.u[a]), std::isfinite(y) ? y : lo_b);
    if (r.verdict == RunVerdict::kPremise) {
      cv::drawMarker(plot.image, at, {160, 160, 160}, cv::MARKER_CROSS, 10, 1);
      continue;
    }
    // red: failed (margin < 0), blue: passed; the further from 0, the stronger
    const double t = std::clamp(r.robustness / scale, -1.0, 1.0);
    const cv::Scalar colour =
        t < 0 ? cv::Scalar(200 * (1 + t), 200 * (1 + t), 230) : cv::Scalar(230, 200 * (1 - t), 200 * (1 - t));
    cv::circle(plot.image, at, 6, colour, cv::FILLED, cv::LINE_AA);
    cv::circle(plot.image, at, 6, {80, 80, 80}, 1, cv::LINE_AA);
  }
  plot.Axes(pa.key, two ? space.parameters[b].key : "robustness",
            "runs by margin: red failed, blue passed, grey x: premise failed");
  if (!cv::imwrite(file.string(), plot.image)) throw InputError(file.string() + ": cannot write the plot");
}

}  // namespace

std::string FormatResultsCsv(const SearchSpace& space, const std::vector<RunRecord>& records) {
  std::string out = "run,round,verdict,robustness,premise_slack";
  for (const Parameter& p : space.parameters) out += "," + CsvField(p.key);
  for (const ObjectiveTerm& t : space.objective) {
    out += "," + CsvField("value: " + t.criterion.Text()) + "," + CsvField("margin: " + t.criterion.Text());
  }
  out += ",failure,frames,ground_truth_hash,tracks_hash\n";
  for (const RunRecord& r : records) {
    out += std::to_string(r.index) + "," + std::to_string(r.round) + "," + NamesOf(r.verdict).Name(r.verdict) + "," +
           Num(r.robustness) + "," + Num(r.premise_slack);
    for (const std::string& v : r.values) out += "," + CsvField(v);
    for (const TermResult& t : r.terms) out += "," + Num(t.value) + "," + Num(t.margin);
    out += "," + CsvField(r.verdict == RunVerdict::kFail ? r.failure.Text() : "") + "," + std::to_string(r.frames) + "," +
           r.ground_truth_hash + "," + r.tracks_hash + "\n";
  }
  return out;
}

std::string FormatTimingsCsv(const std::vector<RunRecord>& records) {
  std::string out = "run,frames,seconds\n";
  for (const RunRecord& r : records)
    out += std::to_string(r.index) + "," + std::to_string(r.frames) + "," + Fixed(r.seconds, 2) + "\n";
  return out;
}

std::string FormatFailuresCsv(const std::vector<FailureFile>& failures) {
  std::string out =
      "run,file,failure,robustness,replayed,shrunk_file,shrink_runs,shrink_steps,frames,shrunk_frames,actors,shrunk_actors,"
      "shrunk_replayed\n";
  for (const FailureFile& f : failures) {
    std::string steps;
    for (const std::string& s : f.shrink_steps) steps += (steps.empty() ? "" : "; ") + s;
    out += std::to_string(f.index) + "," + CsvField(f.file) + "," + CsvField(f.signature.Text()) + "," + Num(f.robustness) + "," +
           (f.replayed ? "yes" : "no") + "," + CsvField(f.shrunk_file) + "," + std::to_string(f.shrink_runs) + "," +
           CsvField(steps) + "," + std::to_string(f.frames) + "," + std::to_string(f.shrunk_frames) + "," +
           std::to_string(f.actors) + "," + std::to_string(f.shrunk_actors) + "," + (f.shrunk_replayed ? "yes" : "no") + "\n";
  }
  return out;
}

std::vector<double> ParameterInfluence(const SearchSpace& space, const std::vector<RunRecord>& records) {
  std::vector<double> influence;
  for (size_t k = 0; k < space.parameters.size(); ++k) {
    const Parameter& p = space.parameters[k];
    const int bins = p.Bins(5);
    std::vector<double> sum(static_cast<size_t>(bins), 0.0);
    std::vector<int> count(static_cast<size_t>(bins), 0);
    double total = 0.0;
    int n = 0;
    for (const RunRecord& r : records) {
      if (!std::isfinite(r.robustness)) continue;
      const size_t bin = static_cast<size_t>(p.BinOf(r.u[k], 5));
      sum[bin] += r.robustness;
      ++count[bin];
      total += r.robustness;
      ++n;
    }
    if (n < 4) {
      influence.push_back(std::nan(""));
      continue;
    }
    const double mean = total / n;
    double between = 0.0;
    double all = 0.0;
    for (size_t b = 0; b < sum.size(); ++b) {
      if (count[b] > 0) between += count[b] * std::pow(sum[b] / count[b] - mean, 2);
    }
    for (const RunRecord& r : records) {
      if (std::isfinite(r.robustness)) all += std::pow(r.robustness - mean, 2);
    }
    influence.push_back(all > 0 ? between / all : 0.0);
  }
  return influence;
}

Interval WilsonInterval(int successes, int trials) {
  if (trials <= 0) return {0.0, 1.0};
  const double z = 1.959963984540054;
  const double n = trials;
  const double p = successes / n;
  const double centre = (p + z * z / (2 * n)) / (1 + z * z / n);
  const double half = z / (1 + z * z / n) * std::sqrt(p * (1 - p) / n + z * z / (4 * n * n));
  // exact at the ends: no successes reach 0, all of them 1
  return {successes == 0 ? 0.0 : std::max(0.0, centre - half), successes == trials ? 1.0 : std::min(1.0, centre + half)};
}

void WriteSearchReport(const SearchSpace& space, const SearchReportInput& input, const std::vector<RunRecord>& records,
                       const std::vector<FailureFile>& failures, const fs::path& dir) {
  fs::create_directories(dir / "plots");
  int held = 0;
  int failed = 0;
  for (const RunRecord& r : records) {
    held += r.premise_held ? 1 : 0;
    failed += r.verdict == RunVerdict::kFail ? 1 : 0;
  }
  const std::vector<double> influence = ParameterInfluence(space, records);
  std::vector<size_t> order(space.parameters.size());
  for (size_t k = 0; k < order.size(); ++k) order[k] = k;
  std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) {
    const double ia = std::isnan(influence[a]) ? -1 : influence[a];
    const double ib = std::isnan(influence[b]) ? -1 : influence[b];
    return ia > ib;
  });
  WriteCurve(space, records, dir / "plots" / "failures_per_run.png");
  WriteScatter(space, records, order, dir / "plots" / "scatter.png");

  std::string md = "# Search " + space.name + "\n\n";
  md += "Space `" + space.file.filename().string() + "` on base scenario `" + space.base_file.filename().string() +
        "`; sampler " + input.sampler + ", seed " + std::to_string(input.seed) + ", budget " + std::to_string(input.budget) +
        " runs" + (input.adjust_text.empty() ? std::string() : ", tracking flags `" + input.adjust_text + "`") + ".\n\n";
  md += "Objective:";
  for (const ObjectiveTerm& t : space.objective) md += " `" + t.criterion.Text() + "` (scale " + ShortestText(t.scale) + ")";
  md +=
      "\n\n| runs | premise held | failures | distinct failures | failure rate where the premise held (95% CI) "
      "|\n|---|---|---|---|---|\n";
  const Interval all = WilsonInterval(failed, held);
  md += "| " + std::to_string(records.size()) + " | " + std::to_string(held) + " | " + std::to_string(failed) + " | " +
        std::to_string(CountDistinctFailures(space, records)) + " | " + Fixed(held > 0 ? double(failed) / held : NAN, 2) + " [" +
        Fixed(all.low, 2) + ", " + Fixed(all.high, 2) + "] |\n\n";
  md += "Distinct failures: the same criterion, event and people in the same cell (each numeric range cut in " +
        std::to_string(kCellBins) + ", each choice its own).\n\n![failures per run](plots/failures_per_run.png)\n\n";
  md +=
      "## Parameters by influence\n\nInfluence: the share of the robustness's variance (runs whose premise held) "
      "explained by the parameter's bins (correlation ratio, 5 bins).\n\n| parameter | kind | range | influence "
      "|\n|---|---|---|---|\n";
  for (size_t k : order) {
    const Parameter& p = space.parameters[k];
    std::string range;
    if (p.kind == Parameter::Kind::kChoice) {
      for (const std::string& c : p.choice_texts) range += (range.empty() ? "" : ", ") + c;
    } else {
      range = "[" + ShortestText(p.low) + ", " + ShortestText(p.high) + "]";
    }
    md += "| `" + p.key + "` | " + NamesOf(p.kind).Name(p.kind) + " | " + range + " | " + Fixed(influence[k], 3) + " |\n";
  }
  md += "\n![scatter of the two most influential parameters](plots/scatter.png)\n\n";
  md +=
      "## Failure rate by region\n\nEach parameter's range in thirds (a choice: by value); the rate counts runs whose premise "
      "held.\n\n"
      "| parameter | region | runs | premise held | failures | failure rate (95% CI) |\n|---|---|---|---|---|---|\n";
  for (size_t k : order) {
    const Parameter& p = space.parameters[k];
    const int bins = p.kind == Parameter::Kind::kChoice ? static_cast<int>(p.choices.size()) : std::min(3, p.Bins(3));
    for (int b = 0; b < bins; ++b) {
      int runs = 0, ok = 0, bad = 0;
      for (const RunRecord& r : records) {
        if (p.BinOf(r.u[k], 3) != b) continue;
        ++runs;
        ok += r.premise_held ? 1 : 0;
        bad += r.verdict == RunVerdict::kFail ? 1 : 0;
      }
      std::string region;
      if (p.kind == Parameter::Kind::kChoice) {
        region = p.choice_texts[static_cast<size_t>(b)];
      } else {
        region = "[" + ShortestText(p.Rounded(AxisValue(p, double(b) / bins))) + ", " +
                 ShortestText(p.Rounded(AxisValue(p, std::nextafter((b + 1.0) / bins, 0.0)))) + "]";
      }
      const Interval ci = WilsonInterval(bad, ok);
      md += "| `" + p.key + "` | " + region + " | " + std::to_string(runs) + " | " + std::to_string(ok) + " (" +
            Fixed(runs > 0 ? double(ok) / runs : NAN, 2) + ") | " + std::to_string(bad) + " | " +
            Fixed(ok > 0 ? double(bad) / ok : NAN, 2) + " [" + Fixed(ci.low, 2) + ", " + Fixed(ci.high, 2) + "] |\n";
    }
  }
  md += "\n## What failed\n\n| criterion | event kind | failures | distinct | least margin | runs |\n|---|---|---|---|---|---|\n";
  std::map<std::pair<std::string, std::string>, std::vector<const RunRecord*>> groups;
  for (const RunRecord& r : records) {
    if (r.verdict == RunVerdict::kFail) groups[{r.failure.criterion, r.failure.event_kind}].push_back(&r);
  }
  for (const auto& [key, runs] : groups) {
    std::vector<RunRecord> subset;
    double least = INFINITY;
    std::string list;
    for (const RunRecord* r : runs) {
      subset.push_back(*r);
      least = std::min(least, r->robustness);
      list += (list.empty() ? "" : ", ") + std::to_string(r->index);
    }
    md += "| `" + key.first + "` | " + (key.second.empty() ? "(figure)" : key.second) + " | " + std::to_string(runs.size()) +
          " | " + std::to_string(CountDistinctFailures(space, subset)) + " | " + Fixed(least, 3) + " | " + list + " |\n";
  }
  md +=
      "\n## Failure files\n\nEach runs alone with `tgrsim run FILE` (exit 1; 5 if its ground truth or tracks differ from "
      "its `replay` fingerprints). Replayed: run once more after writing, same fingerprints and the same failure.\n\n"
      "| run | failure | file | replayed | shrunk file | shrinking | frames | actors | replayed "
      "|\n|---|---|---|---|---|---|---|---|---|\n";
  for (const FailureFile& f : failures) {
    std::string steps;
    for (const std::string& s : f.shrink_steps) steps += (steps.empty() ? "" : "; ") + s;
    md += "| " + std::to_string(f.index) + " | `" + f.signature.Text() + "` | `" + f.file + "` | " +
          (f.replayed ? "yes" : "**no**") + " | `" + f.shrunk_file + "` | " +
          (steps.empty() ? "no move kept the failure" : steps) + " (" + std::to_string(f.shrink_runs) + " runs) | " +
          std::to_string(f.frames) + " -> " + std::to_string(f.shrunk_frames) + " | " + std::to_string(f.actors) + " -> " +
          std::to_string(f.shrunk_actors) + " | " + (f.shrunk_replayed ? "yes" : "**no**") + " |\n";
  }
  WriteFileAtomically(dir / "report.md", md);
}

}  // namespace tgrsim::search
