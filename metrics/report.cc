#include "metrics/report.h"

#include <algorithm>
#include <cstdio>

#include "metrics/numpy_sum.h"

namespace tgrsim::metrics {
namespace {

// numpy.mean over the alphas, summed in numpy's order.
double Mean(const AlphaArray& values) {
  return NumpyPairwiseSum(values.data(), values.size()) / static_cast<double>(values.size());
}

std::vector<NamedValue> HotaFields(const HotaResult& r, const std::string& prefix) {
  return {
      {prefix + "HOTA", Mean(r.hota)},    {prefix + "DetA", Mean(r.det_a)},   {prefix + "AssA", Mean(r.ass_a)},
      {prefix + "DetRe", Mean(r.det_re)}, {prefix + "DetPr", Mean(r.det_pr)}, {prefix + "AssRe", Mean(r.ass_re)},
      {prefix + "AssPr", Mean(r.ass_pr)}, {prefix + "LocA", Mean(r.loc_a)},   {prefix + "OWTA", Mean(r.owta)},
      {prefix + "HOTA(0)", r.hota_0},     {prefix + "LocA(0)", r.loc_a_0},    {prefix + "HOTALocA(0)", r.hota_loc_a_0},
  };
}

std::vector<NamedValue> ClearFields(const ClearResult& r) {
  return {
      {"MOTA", r.mota},
      {"MOTP", r.motp},
      {"MODA", r.moda},
      {"CLR_Re", r.clr_re},
      {"CLR_Pr", r.clr_pr},
      {"MTR", r.mtr},
      {"PTR", r.ptr},
      {"MLR", r.mlr},
      {"sMOTA", r.smota},
      {"CLR_TP", double(r.clr_tp), true},
      {"CLR_FN", double(r.clr_fn), true},
      {"CLR_FP", double(r.clr_fp), true},
      {"IDSW", double(r.idsw), true},
      {"MT", double(r.mt), true},
      {"PT", double(r.pt), true},
      {"ML", double(r.ml), true},
      {"Frag", double(r.frag), true},
  };
}

// CLEAR's extra fields: in the JSON, not in the table (as TrackEval).
std::vector<NamedValue> ClearExtraFields(const ClearResult& r) {
  return {{"CLR_F1", r.clr_f1},
          {"FP_per_frame", r.fp_per_frame},
          {"MOTAL", r.motal},
          {"MOTP_sum", r.motp_sum},
          {"CLR_Frames", double(r.clr_frames), true}};
}

std::vector<NamedValue> IdentityFields(const IdentityResult& r) {
  return {{"IDF1", r.idf1},
          {"IDR", r.idr},
          {"IDP", r.idp},
          {"IDTP", double(r.idtp), true},
          {"IDFN", double(r.idfn), true},
          {"IDFP", double(r.idfp), true}};
}

std::vector<NamedValue> CountFields(const CountResult& r) {
  return {{"Dets", double(r.dets), true},
          {"GT_Dets", double(r.gt_dets), true},
          {"IDs", double(r.ids), true},
          {"GT_IDs", double(r.gt_ids), true}};
}

nlohmann::json ValueJson(const NamedValue& field) {
  if (field.is_count) return static_cast<long long>(field.value);
  return field.value;
}

nlohmann::json AlphaJson(const AlphaArray& values, bool is_count) {
  nlohmann::json array = nlohmann::json::array();
  for (const double value : values) {
    array.push_back(is_count ? nlohmann::json(static_cast<long long>(value)) : nlohmann::json(value));
  }
  return array;
}

void AddPerAlpha(const HotaResult& r, const std::string& prefix, bool with_assoc_counts, nlohmann::json& out) {
  const std::pair<const char*, const AlphaArray*> fractions[] = {{"HOTA", &r.hota},    {"DetA", &r.det_a},   {"AssA", &r.ass_a},
                                                                 {"DetRe", &r.det_re}, {"DetPr", &r.det_pr}, {"AssRe", &r.ass_re},
                                                                 {"AssPr", &r.ass_pr}, {"LocA", &r.loc_a},   {"OWTA", &r.owta}};
  for (const auto& [name, values] : fractions) out[prefix + name] = AlphaJson(*values, false);
  out[prefix + "HOTA_TP"] = AlphaJson(r.hota_tp, true);
  out[prefix + "HOTA_FN"] = AlphaJson(r.hota_fn, true);
  out[prefix + "HOTA_FP"] = AlphaJson(r.hota_fp, true);
  if (with_assoc_counts) {
    out[prefix + "TP"] = AlphaJson(r.assoc_tp, true);
    out[prefix + "FN"] = AlphaJson(r.assoc_fn, true);
    out[prefix + "FP"] = AlphaJson(r.assoc_fp, true);
  }
}

nlohmann::json ScoresJson(const SequenceScores& scores) {
  nlohmann::json out = nlohmann::json::object();
  for (const FieldGroup& group : SummaryFields(scores)) {
    for (const NamedValue& field : group.fields) out[field.name] = ValueJson(field);
  }
  if (scores.clear) {
    for (const NamedValue& field : ClearExtraFields(*scores.clear)) out[field.name] = ValueJson(field);
  }
  nlohmann::json per_alpha = nlohmann::json::object();
  if (scores.hota || scores.tgr_hota || scores.tgrp_hota) per_alpha["alpha"] = AlphaJson(HotaAlphas(), false);
  if (scores.hota) AddPerAlpha(*scores.hota, "", false, per_alpha);
  if (scores.tgr_hota) AddPerAlpha(*scores.tgr_hota, "TGR_", true, per_alpha);
  if (scores.tgrp_hota) AddPerAlpha(*scores.tgrp_hota, "TGRP_", true, per_alpha);
  if (!per_alpha.empty()) out["per_alpha"] = std::move(per_alpha);
  return out;
}

std::string Cell(const NamedValue& field) {
  char buffer[64];
  if (field.is_count) {
    std::snprintf(buffer, sizeof(buffer), "%lld", static_cast<long long>(field.value));
  } else {
    std::snprintf(buffer, sizeof(buffer), "%.3f", 100.0 * field.value);
  }
  return buffer;
}

std::string TrimRight(std::string text) {
  while (!text.empty() && text.back() == ' ') text.pop_back();
  return text;
}

void AppendPadded(std::string& line, const std::string& text, size_t width) {
  line += text;
  line.append(text.size() < width ? width - text.size() : 1, ' ');
}

}  // namespace

std::vector<FieldGroup> SummaryFields(const SequenceScores& scores) {
  std::vector<FieldGroup> groups;
  if (scores.hota) groups.push_back({"HOTA", HotaFields(*scores.hota, "")});
  if (scores.clear) groups.push_back({"CLEAR", ClearFields(*scores.clear)});
  if (scores.identity) groups.push_back({"Identity", IdentityFields(*scores.identity)});
  if (scores.tgr_hota) groups.push_back({"TGR_HOTA", HotaFields(*scores.tgr_hota, "TGR_")});
  if (scores.tgrp_hota) groups.push_back({"TGRP_HOTA", HotaFields(*scores.tgrp_hota, "TGRP_")});
  groups.push_back({"Count", CountFields(scores.count)});
  return groups;
}

std::string FormatTables(const std::vector<TrackerEvaluation>& evaluations) {
  constexpr size_t kNameWidth = 35;   // TrackEval's first column
  constexpr size_t kValueWidth = 10;  // TrackEval's value columns
  std::string out;
  for (const TrackerEvaluation& evaluation : evaluations) {
    const std::vector<FieldGroup> combined_groups = SummaryFields(evaluation.combined);
    for (size_t g = 0; g < combined_groups.size(); ++g) {
      const FieldGroup& header_group = combined_groups[g];
      std::string title = header_group.metric + ": " + evaluation.tracker + "-pedestrian";
      size_t name_width = std::max(kNameWidth, title.size() + 1);
      for (const std::string& name : evaluation.sequence_names) name_width = std::max(name_width, name.size() + 1);
      std::string line;
      AppendPadded(line, title, name_width);
      for (const NamedValue& field : header_group.fields) AppendPadded(line, field.name, kValueWidth);
      out += "\n" + TrimRight(line) + "\n";
      auto print_row = [&](const std::string& name, const SequenceScores& scores) {
        const FieldGroup group = SummaryFields(scores)[g];
        std::string row;
        AppendPadded(row, name, name_width);
        for (size_t f = 0; f < group.fields.size(); ++f) {
          AppendPadded(row, Cell(group.fields[f]), std::max(kValueWidth, header_group.fields[f].name.size() + 1));
        }
        out += TrimRight(row) + "\n";
      };
      for (size_t s = 0; s < evaluation.sequences.size(); ++s) {
        print_row(evaluation.sequence_names[s], evaluation.sequences[s]);
      }
      print_row("COMBINED", evaluation.combined);
    }
  }
  return out;
}

nlohmann::json ToJson(const std::vector<TrackerEvaluation>& evaluations) {
  nlohmann::json out = nlohmann::json::object();
  for (const TrackerEvaluation& evaluation : evaluations) {
    nlohmann::json tracker = nlohmann::json::object();
    for (size_t s = 0; s < evaluation.sequences.size(); ++s) {
      tracker[evaluation.sequence_names[s]] = ScoresJson(evaluation.sequences[s]);
    }
    tracker["COMBINED"] = ScoresJson(evaluation.combined);
    out[evaluation.tracker] = std::move(tracker);
  }
  return out;
}

}  // namespace tgrsim::metrics
