#include "experiment/experiment_report.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <set>
#include <vector>

#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "common/input_error.h"

namespace tgrsim::experiment {
namespace {

namespace fs = std::filesystem;

// The columns of every table: the paper's Tables II-V report these (AssPr / AssRe: its Fig. 5).
constexpr const char* kTableMetrics[] = {"HOTA", "AssA", "MOTA", "IDF1", "TGR_HOTA", "AssPr", "AssRe", "IDSW"};
constexpr const char* kSubsets[] = {"casual", "same_cloth"};

std::string Percent(double fraction) {
  char text[16];
  std::snprintf(text, sizeof(text), "%.1f", 100.0 * fraction);
  return text;
}

// The tables in the order their variants first appear.
std::vector<std::string> TablesOf(const Experiment& e) {
  std::vector<std::string> tables;
  for (const ExperimentVariant& v : e.variants) {
    if (std::find(tables.begin(), tables.end(), v.table) == tables.end()) tables.push_back(v.table);
  }
  return tables;
}

const VariantScores* Find(const ExperimentResult& r, const std::string& subset, const std::string& embedder,
                          const std::string& variant) {
  const auto s = r.scores.find(subset);
  if (s == r.scores.end()) return nullptr;
  const auto e = s->second.find(embedder);
  if (e == s->second.end()) return nullptr;
  const auto v = e->second.find(variant);
  return v == e->second.end() ? nullptr : &v->second;
}

// --- plots ------------------------------------------------------------------------------------

struct Series {
  std::string label;
  std::vector<std::pair<double, double>> points;  // (x, y), y a fraction
};

const cv::Scalar kColours[] = {{200, 80, 30}, {40, 40, 220}, {40, 160, 40}, {160, 40, 160}, {20, 140, 200}, {90, 90, 90}};

void PutText(cv::Mat& image, const std::string& text, cv::Point at, double scale = 0.5, cv::Scalar colour = {0, 0, 0}) {
  cv::putText(image, text, at, cv::FONT_HERSHEY_SIMPLEX, scale, colour, 1, cv::LINE_AA);
}

// A line plot of y over x (x labels given for ticks), y from 0 to 1 in percent.
cv::Mat LinePlot(const std::string& title, const std::string& x_name, const std::string& y_name,
                 const std::vector<Series>& series, const std::vector<std::pair<double, std::string>>& x_ticks) {
  const int width = 720;
  const int height = 440;
  const int left = 70;
  const int right = 170;
  const int top = 40;
  const int bottom = 60;
  cv::Mat image(height, width, CV_8UC3, cv::Scalar(255, 255, 255));
  double x_min = std::numeric_limits<double>::max();
  double x_max = std::numeric_limits<double>::lowest();
  double y_max = 0.0;
  for (const Series& s : series) {
    for (const auto& [x, y] : s.points) {
      x_min = std::min(x_min, x);
      x_max = std::max(x_max, x);
      y_max = std::max(y_max, y);
    }
  }
  if (x_max <= x_min) x_max = x_min + 1.0;
  const double y_top = std::min(1.0, std::ceil(y_max * 10.0 + 0.5) / 10.0);
  const int plot_w = width - left - right;
  const int plot_h = height - top - bottom;
  auto px = [&](double x) { return left + static_cast<int>(std::lround((x - x_min) / (x_max - x_min) * plot_w)); };
  auto py = [&](double y) { return top + plot_h - static_cast<int>(std::lround(y / y_top * plot_h)); };
  PutText(image, title, {left + 40, 22}, 0.6);
  cv::rectangle(image, {left, top}, {left + plot_w, top + plot_h}, {0, 0, 0}, 1);
  for (int k = 0; k <= 5; ++k) {
    const double y = y_top * k / 5.0;
    cv::line(image, {left, py(y)}, {left + plot_w, py(y)}, {225, 225, 225}, 1);
    PutText(image, Percent(y), {left - 45, py(y) + 5}, 0.45);
  }
  for (const auto& [x, label] : x_ticks) {
    cv::line(image, {px(x), top + plot_h}, {px(x), top + plot_h + 5}, {0, 0, 0}, 1);
    PutText(image, label, {px(x) - 12, top + plot_h + 20}, 0.45);
  }
  PutText(image, x_name, {left + plot_w / 2 - 20, height - 15});
  PutText(image, y_name, {5, top - 10});
  for (size_t k = 0; k < series.size(); ++k) {
    const cv::Scalar colour = kColours[k % std::size(kColours)];
    std::vector<std::pair<double, double>> points = series[k].points;
    std::sort(points.begin(), points.end());
    for (size_t i = 0; i < points.size(); ++i) {
      const cv::Point at(px(points[i].first), py(points[i].second));
      cv::circle(image, at, 4, colour, cv::FILLED, cv::LINE_AA);
      if (i > 0) cv::line(image, {px(points[i - 1].first), py(points[i - 1].second)}, at, colour, 2, cv::LINE_AA);
    }
    const int legend_y = top + 20 + static_cast<int>(k) * 22;
    cv::line(image, {left + plot_w + 12, legend_y - 5}, {left + plot_w + 36, legend_y - 5}, colour, 2);
    PutText(image, series[k].label, {left + plot_w + 42, legend_y}, 0.45);
  }
  return image;
}

// Grouped bars: one group per label, one bar per series (values fractions).
cv::Mat BarPlot(const std::string& title, const std::vector<std::string>& groups, const std::vector<Series>& series) {
  const int group_w = std::max(60, 24 * static_cast<int>(series.size()) + 24);
  const int left = 70;
  const int width = std::max(520, left + group_w * static_cast<int>(groups.size()) + 170);
  const int height = 440;
  const int top = 40;
  const int bottom = 90;
  const int plot_h = height - top - bottom;
  cv::Mat image(height, width, CV_8UC3, cv::Scalar(255, 255, 255));
  PutText(image, title, {left, 25}, 0.6);
  auto py = [&](double y) { return top + plot_h - static_cast<int>(std::lround(y * plot_h)); };
  for (int k = 0; k <= 5; ++k) {
    cv::line(image, {left, py(k / 5.0)}, {left + group_w * static_cast<int>(groups.size()), py(k / 5.0)}, {225, 225, 225}, 1);
    PutText(image, Percent(k / 5.0), {left - 45, py(k / 5.0) + 5}, 0.45);
  }
  for (size_t g = 0; g < groups.size(); ++g) {
    const int x0 = left + static_cast<int>(g) * group_w + 12;
    for (size_t s = 0; s < series.size(); ++s) {
      if (g >= series[s].points.size()) continue;
      const int x = x0 + static_cast<int>(s) * 24;
      cv::rectangle(image, {x, py(series[s].points[g].second)}, {x + 20, py(0.0)}, kColours[s % std::size(kColours)], cv::FILLED);
    }
    PutText(image, groups[g].substr(0, 14), {x0 - 6, top + plot_h + 18 + static_cast<int>(g % 2) * 18}, 0.4);
  }
  const int legend_x = left + group_w * static_cast<int>(groups.size()) + 16;
  for (size_t s = 0; s < series.size(); ++s) {
    const int y = top + 20 + static_cast<int>(s) * 22;
    cv::rectangle(image, {legend_x, y - 12}, {legend_x + 16, y}, kColours[s % std::size(kColours)], cv::FILLED);
    PutText(image, series[s].label, {legend_x + 22, y}, 0.45);
  }
  return image;
}

void WritePng(const fs::path& path, const cv::Mat& image) {
  std::vector<unsigned char> bytes;
  if (!cv::imencode(".png", image, bytes)) throw InputError(path.string() + ": cannot encode the plot");
  WriteFileAtomically(path, std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size()));
}

// A sweep plot of one table: HOTA over a swept number, one line per (text key value, embedder).
void WriteSweepPlot(const Experiment& e, const ExperimentResult& r, const std::string& table, const std::string& key,
                    const std::string& x_name, const fs::path& path) {
  for (const char* subset : kSubsets) {
    std::vector<Series> series;
    std::set<double> xs;
    for (const std::string& embedder : e.embedders) {
      std::map<std::string, Series> by_label;
      for (const ExperimentVariant& v : e.variants) {
        if (v.table != table) continue;
        const VariantScores* scores = Find(r, subset, embedder, v.name);
        if (scores == nullptr) continue;
        double x = 0.0;
        if (key == "max_age") {
          x = v.max_age.value_or(0) == 0 ? -1.0 : static_cast<double>(*v.max_age);  // infinity: placed last below
        } else {
          const auto found = v.sweep.find(key);
          if (found == v.sweep.end()) continue;
          x = found->second;
        }
        std::string label = embedder;
        for (const auto& [name, value] : v.sweep_names) label += " " + value;
        by_label[label].label = label;
        by_label[label].points.emplace_back(x, scores->combined.at("HOTA"));
        xs.insert(x);
      }
      for (auto& [label, s] : by_label) series.push_back(s);
    }
    if (series.empty()) continue;
    std::vector<std::pair<double, std::string>> ticks;
    if (key == "max_age") {  // equal spacing: 30, 100, 500, inf
      std::vector<double> finite;
      for (const double x : xs) {
        if (x > 0) finite.push_back(x);
      }
      std::map<double, double> place;
      for (size_t k = 0; k < finite.size(); ++k) place[finite[k]] = static_cast<double>(k);
      place[-1.0] = static_cast<double>(finite.size());
      for (Series& s : series) {
        for (auto& point : s.points) point.first = place[point.first];
      }
      for (const auto& [x, at] : place) ticks.emplace_back(at, x < 0 ? "inf" : ShortestText(x));
    } else {
      for (const double x : xs) ticks.emplace_back(x, ShortestText(x));
    }
    fs::path file = path;
    file.replace_filename(path.stem().string() + "_" + subset + ".png");
    WritePng(file, LinePlot(table + ": HOTA, " + subset + " rounds (" + r.scale + " scale)", x_name, "HOTA %", series, ticks));
  }
}

}  // namespace

std::string FormatExperimentTables(const Experiment& e, const ExperimentResult& r) {
  std::string md = "# " + (e.name.empty() ? std::string("experiment") : e.name) + " at scale " + r.scale + "\n\n";
  md += std::to_string(r.sequences) + " test sequences, detections from the " + r.detections +
        " source. Each cell: ours (paper), in percent; IDSW is a count. ";
  md += "The paper's figures are TGRDB's 40 test videos with its detector and ResNet-18 re-id.\n";
  for (const std::string& table : TablesOf(e)) {
    for (const char* subset : kSubsets) {
      for (const std::string& embedder : e.embedders) {
        std::string rows;
        for (const ExperimentVariant& v : e.variants) {
          if (v.table != table) continue;
          const VariantScores* scores = Find(r, subset, embedder, v.name);
          if (scores == nullptr) continue;
          rows += "| " + v.name + " |";
          for (const char* metric : kTableMetrics) {
            const double ours = scores->combined.at(metric);
            std::string cell = std::string(metric) == "IDSW" ? std::to_string(static_cast<long>(ours)) : Percent(ours);
            const auto paper_subset = v.paper.find(subset);
            if (paper_subset != v.paper.end()) {
              const auto paper = paper_subset->second.find(metric);
              if (paper != paper_subset->second.end()) {
                char text[16];
                std::snprintf(text, sizeof(text), " (%.1f)", paper->second);
                cell += text;
              }
            }
            rows += " " + cell + " |";
          }
          rows += "\n";
        }
        if (rows.empty()) continue;
        md += "\n## Table " + table + ", " + subset + " rounds, " + embedder + " embedder\n\n| variant |";
        std::string rule = "|---|";
        for (const char* metric : kTableMetrics) {
          md += std::string(" ") + metric + " |";
          rule += "---|";
        }
        md += "\n" + rule + "\n" + rows;
      }
    }
  }
  if (!r.checks.empty()) {
    md += "\n## The paper's orderings\n\n| check | where | left | right | holds |\n|---|---|---|---|---|\n";
    for (const CheckOutcome& c : r.checks) {
      md += "| " + c.text + " | " + c.where + " | " + Percent(c.left) + " | " + Percent(c.right) + " | " +
            (c.passed ? "yes" : "**no**") + " |\n";
    }
  }
  return md;
}

std::string FormatExperimentJson(const Experiment& e, const ExperimentResult& r) {
  nlohmann::ordered_json j;
  j["experiment"] = e.name;
  j["scale"] = r.scale;
  j["detections"] = r.detections;
  j["sequences"] = r.sequences;
  j["passed"] = r.Passed();
  nlohmann::ordered_json scores = nlohmann::ordered_json::object();
  for (const auto& [subset, by_embedder] : r.scores) {
    for (const auto& [embedder, by_variant] : by_embedder) {
      for (const auto& [variant, s] : by_variant) {
        nlohmann::ordered_json& entry = scores[subset][embedder][variant];
        entry["COMBINED"] = s.combined;
        for (const auto& [sequence, fields] : s.sequences) entry["sequences"][sequence] = fields;
      }
    }
  }
  j["scores"] = scores;
  nlohmann::ordered_json checks = nlohmann::ordered_json::array();
  for (const CheckOutcome& c : r.checks) {
    checks.push_back({{"check", c.text}, {"where", c.where}, {"left", c.left}, {"right", c.right}, {"passed", c.passed}});
  }
  j["checks"] = checks;
  return j.dump(2) + "\n";
}

void WriteExperimentReport(const Experiment& e, const ExperimentResult& r, const fs::path& out) {
  WriteFileAtomically(out / "tables.md", FormatExperimentTables(e, r));
  WriteFileAtomically(out / "results.json", FormatExperimentJson(e, r));
  std::error_code error;
  fs::create_directories(out / "plots", error);
  if (error) throw InputError((out / "plots").string() + ": cannot create (" + error.message() + ")");
  for (const std::string& table : TablesOf(e)) {
    bool tau = false;
    bool age = false;
    bool parts = false;
    for (const ExperimentVariant& v : e.variants) {
      if (v.table != table) continue;
      tau = tau || v.sweep.count("tau") > 0;
      age = age || v.max_age.has_value();
      parts = parts || v.features.has_value();
    }
    if (tau) {
      WriteSweepPlot(e, r, table, "tau", "tau (max cosine distance)", out / "plots" / ("table_" + table + "_tau.png"));
    } else if (age) {
      WriteSweepPlot(e, r, table, "max_age", "alpha (max age, frames)", out / "plots" / ("table_" + table + "_alpha.png"));
    } else if (parts) {
      // per-sequence bars of the table's variants (wb / hs / wb+hs)
      for (const char* subset : kSubsets) {
        for (const std::string& embedder : e.embedders) {
          std::vector<std::string> sequences;
          std::vector<Series> series;
          for (const ExperimentVariant& v : e.variants) {
            if (v.table != table) continue;
            const VariantScores* scores = Find(r, subset, embedder, v.name);
            if (scores == nullptr) continue;
            Series s{v.name, {}};
            sequences.clear();
            for (const auto& [sequence, fields] : scores->sequences) {
              sequences.push_back(sequence);
              s.points.emplace_back(static_cast<double>(s.points.size()), fields.at("HOTA"));
            }
            series.push_back(s);
          }
          if (series.empty()) continue;
          WritePng(out / "plots" / ("table_" + table + "_" + subset + "_" + embedder + ".png"),
                   BarPlot(table + ": HOTA per sequence, " + subset + ", " + embedder, sequences, series));
        }
      }
    }
  }
}

}  // namespace tgrsim::experiment
