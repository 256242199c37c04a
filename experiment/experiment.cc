#include "experiment/experiment.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <set>

#include "common/fingerprint.h"
#include "common/input_error.h"
#include "common/stopwatch.h"
#include "common/yaml_fields.h"
#include "dataset/mot_file.h"
#include "dataset/seqinfo.h"
#include "experiment/experiment_report.h"
#include "harness/generate.h"
#include "harness/tracking_config.h"
#include "metrics/evaluator.h"
#include "metrics/report.h"
#include "tracker/registry.h"
#include "tracker/sequence_tracking.h"

namespace tgrsim::experiment {
namespace {

namespace fs = std::filesystem;

constexpr const char* kEmbedderNames[] = {"learned", "builtin"};
constexpr const char* kMetricNames[] = {"HOTA", "DetA",     "AssA",     "AssRe",     "AssPr",     "LocA",
                                        "MOTA", "IDF1",     "IDSW",     "IDP",       "IDR",       "MT",
                                        "ML",   "TGR_HOTA", "TGR_AssA", "TGR_AssRe", "TGR_AssPr", "TGR_DetA"};

// A variant as written: a key given a list is swept.
struct RawVariant {
  std::string name;
  std::string table;
  std::string tracker;
  std::string embedder;
  std::string boxes;
  std::vector<std::string> features;
  std::vector<double> tau;
  std::vector<int> max_age;
  std::vector<std::string> distance;
  std::vector<int> gallery;
  std::map<std::string, std::map<std::string, double>> paper;
  int line{0};
};

struct RawCheck {
  std::string check;
  std::string subset;
  std::string embedder;
  std::vector<std::string> scales;
  int line{0};
};

// Expands a variant's lists into one variant per combination, in the order the keys are listed.
std::vector<ExperimentVariant> Expand(const RawVariant& raw) {
  std::vector<ExperimentVariant> out(1);
  out[0].name = raw.name;
  out[0].table = raw.table;
  out[0].tracker = raw.tracker;
  out[0].paper = raw.paper;
  if (!raw.embedder.empty()) out[0].embedder = raw.embedder;
  if (!raw.boxes.empty()) out[0].boxes = raw.boxes;
  auto sweep = [&](const auto& values, const char* key, auto set) {
    if (values.empty()) return;
    std::vector<ExperimentVariant> next;
    for (const ExperimentVariant& v : out) {
      for (const auto& value : values) {
        ExperimentVariant w = v;
        set(w, value);
        if (values.size() > 1) {
          if constexpr (std::is_same_v<std::decay_t<decltype(value)>, std::string>) {
            w.name += "_" + value;
            w.sweep_names[key] = value;
          } else {
            w.name += std::string("_") + key + ShortestText(static_cast<double>(value));
            w.sweep[key] = static_cast<double>(value);
          }
        }
        next.push_back(w);
      }
    }
    out = std::move(next);
  };
  sweep(raw.features, "features", [](ExperimentVariant& v, const std::string& x) { v.features = x; });
  sweep(raw.tau, "tau", [](ExperimentVariant& v, double x) { v.tau = x; });
  sweep(raw.max_age, "max_age", [](ExperimentVariant& v, int x) { v.max_age = x; });
  sweep(raw.distance, "distance", [](ExperimentVariant& v, const std::string& x) { v.distance = x; });
  sweep(raw.gallery, "gallery", [](ExperimentVariant& v, int x) { v.gallery = x; });
  return out;
}

void CheckOneOf(const std::string& label, int line, const std::string& what, const std::string& value,
                const std::vector<std::string>& names) {
  if (std::find(names.begin(), names.end(), value) != names.end()) return;
  throw InputError(LocatedMessage(label, line, what + " must be one of " + JoinChoices(names) + ", got '" + value + "'"));
}

// Parses "A.METRIC > B.METRIC" (or >=) into the check.
void ParseCheckText(const RawCheck& raw, const std::string& label, ExperimentCheck* check) {
  const std::string& text = raw.check;
  const size_t op_at = text.find('>');
  auto fail = [&](const std::string& why) { throw InputError(LocatedMessage(label, raw.line, "check '" + text + "' " + why)); };
  if (op_at == std::string::npos) fail("must read VARIANT.METRIC > VARIANT.METRIC (or >=)");
  const bool or_equal = op_at + 1 < text.size() && text[op_at + 1] == '=';
  check->op = or_equal ? ">=" : ">";
  auto side = [&](std::string_view part, std::string* variant, std::string* metric) {
    const std::string_view trimmed = TrimSpaces(part);
    const size_t dot = trimmed.rfind('.');
    if (dot == std::string::npos || dot == 0 || dot + 1 == trimmed.size()) {
      fail("must read VARIANT.METRIC > VARIANT.METRIC (or >=)");
    }
    *variant = std::string(trimmed.substr(0, dot));
    *metric = std::string(trimmed.substr(dot + 1));
    const std::vector<std::string> metrics(std::begin(kMetricNames), std::end(kMetricNames));
    if (std::find(metrics.begin(), metrics.end(), *metric) == metrics.end()) {
      fail("names metric '" + *metric + "'; known: " + JoinChoices(metrics));
    }
  };
  side(std::string_view(text).substr(0, op_at), &check->left, &check->left_metric);
  side(std::string_view(text).substr(op_at + (or_equal ? 2 : 1)), &check->right, &check->right_metric);
}

}  // namespace

void ExperimentScale::ValidateOrThrow() const {
  if (groups < 1) throw FieldError(groups, "scale " + name + ": groups must be at least 1, got " + std::to_string(groups));
  for (const int round : rounds) {
    if (round < 0 || round > 4) {
      throw FieldError(rounds, "scale " + name + ": rounds must lie in 0..4 (0: casual), got " + std::to_string(round));
    }
  }
  if (!(duration_s >= 0.0)) {
    throw FieldError(duration_s,
                     "scale " + name + ": duration_s must be >= 0 (0: the whole tour), got " + ShortestText(duration_s));
  }
  if (image_px < 64 || image_px > 4096) {
    throw FieldError(image_px, "scale " + name + ": image_px must lie in 64..4096, got " + std::to_string(image_px));
  }
}

Experiment ParseExperimentYaml(std::string_view text, std::string_view file_label, const fs::path& folder) {
  const std::string label(file_label);
  const YAML::Node root = LoadOneYamlDocument(text, label);
  YamlReader r(root, label, "an experiment");
  r.Require({"scenario", "scales", "variants"});
  Experiment e;
  e.file_label = label;
  std::string scenario;
  std::vector<ExperimentScale> scales;
  std::vector<RawVariant> raw_variants;
  std::vector<RawCheck> raw_checks;
  e.embedders = {"learned"};
  r.Value("name", e.name);
  r.Value("scenario", scenario);
  r.Value("seed", e.seed);
  r.Value("scale", e.default_scale);
  r.Sweep("embedders", e.embedders);
  r.List("scales", scales, [&](ExperimentScale& s, size_t k) {
    r.Require({"name"});
    r.Value("name", s.name);
    r.Value("groups", s.groups);
    r.Sweep("rounds", s.rounds);
    r.Value("duration_s", s.duration_s);
    r.Value("image_px", s.image_px);
    return "scale " + std::to_string(k + 1);
  });
  r.List("variants", raw_variants, [&](RawVariant& v, size_t k) {
    r.Require({"name", "table"});
    v.line = r.Line();
    r.Value("name", v.name);
    r.Value("table", v.table);
    r.Value("tracker", v.tracker);
    r.Value("embedder", v.embedder);
    r.Value("boxes", v.boxes);
    r.Sweep("features", v.features);
    r.Sweep("tau", v.tau);
    r.Sweep("max_age", v.max_age);
    r.Sweep("distance", v.distance);
    r.Sweep("gallery", v.gallery);
    r.Section("paper", [&] {
      for (const char* subset : {"casual", "same_cloth"}) {
        r.Section(subset, [&] {
          for (const char* metric : kMetricNames) {
            double value = std::nan("");
            r.Value(metric, value);
            if (!std::isnan(value)) v.paper[subset][metric] = value;
          }
        });
      }
    });
    return "variant " + std::to_string(k + 1);
  });
  r.List("checks", raw_checks, [&](RawCheck& c, size_t k) {
    r.Require({"check"});
    c.line = r.Line();
    r.Value("check", c.check);
    r.Value("subset", c.subset);
    r.Value("embedder", c.embedder);
    r.Sweep("scales", c.scales);
    return "check " + std::to_string(k + 1);
  });
  r.Finish();

  e.scenario_file = fs::path(scenario).is_relative() ? folder / scenario : fs::path(scenario);
  for (const ExperimentScale& s : scales) {
    ValidateAtKeyLine(r, [&] { s.ValidateOrThrow(); });
    if (!e.scales.emplace(s.name, s).second) {
      throw InputError(LocatedMessage(label, r.LineOfField(&s.name).value_or(1), "scale '" + s.name + "' is given twice"));
    }
  }
  std::vector<std::string> scale_names;
  for (const auto& [name, s] : e.scales) scale_names.push_back(name);
  if (e.scales.empty()) throw InputError(LocatedMessage(label, 1, "scales must name at least one scale"));
  if (e.default_scale.empty()) e.default_scale = scales.front().name;
  CheckOneOf(label, r.LineOfField(&e.default_scale).value_or(1), "scale", e.default_scale, scale_names);
  const std::vector<std::string> embedders(std::begin(kEmbedderNames), std::end(kEmbedderNames));
  for (const std::string& name : e.embedders)
    CheckOneOf(label, r.LineOfField(&e.embedders).value_or(1), "embedders", name, embedders);

  const std::vector<std::string>& parts = NamesOf(tracker::FeatureParts{}).Names();
  std::set<std::string> names;
  for (const RawVariant& raw : raw_variants) {
    if (!raw.tracker.empty())
      CheckOneOf(label, raw.line, "variant " + raw.name + ": tracker", raw.tracker, tracker::TrackerNames());
    if (!raw.embedder.empty()) CheckOneOf(label, raw.line, "variant " + raw.name + ": embedder", raw.embedder, e.embedders);
    for (const std::string& f : raw.features) CheckOneOf(label, raw.line, "variant " + raw.name + ": features", f, parts);
    if (!raw.boxes.empty())
      CheckOneOf(label, raw.line, "variant " + raw.name + ": boxes", raw.boxes, NamesOf(tracker::TrackedBoxes{}).Names());
    for (const std::string& d : raw.distance)
      CheckOneOf(label, raw.line, "variant " + raw.name + ": distance", d, {"mean", "min"});
    for (ExperimentVariant& v : Expand(raw)) {
      if (!names.insert(v.name).second) {
        throw InputError(LocatedMessage(label, raw.line, "variant name '" + v.name + "' is given twice"));
      }
      e.variants.push_back(std::move(v));
    }
  }
  for (const RawCheck& raw : raw_checks) {
    ExperimentCheck check;
    check.text = raw.check;
    check.line = raw.line;
    check.subset = raw.subset;
    check.embedder = raw.embedder;
    check.scales = raw.scales;
    ParseCheckText(raw, label, &check);
    for (const std::string* variant : {&check.left, &check.right}) {
      if (names.count(*variant) == 0) {
        throw InputError(
            LocatedMessage(label, raw.line, "check '" + raw.check + "' names variant '" + *variant + "', which no variant is"));
      }
    }
    if (!check.subset.empty()) CheckOneOf(label, raw.line, "check subset", check.subset, {"casual", "same_cloth"});
    if (!check.embedder.empty()) CheckOneOf(label, raw.line, "check embedder", check.embedder, e.embedders);
    for (const std::string& scale : check.scales) CheckOneOf(label, raw.line, "check scales", scale, scale_names);
    e.checks.push_back(check);
  }
  return e;
}

Experiment ReadExperimentFile(const fs::path& path) {
  return ParseExperimentYaml(ReadTextFile(path), path.string(), path.parent_path());
}

bool ExperimentResult::Passed() const {
  return complete && std::all_of(checks.begin(), checks.end(), [](const CheckOutcome& c) { return c.passed; });
}

namespace {

// A stage's stamp file holds the fingerprint of its settings; a stage is reused only when it matches.
bool StampMatches(const fs::path& stamp, const std::string& fingerprint) {
  std::error_code error;
  if (!fs::exists(stamp, error)) return false;
  try {
    return ReadTextFile(stamp) == fingerprint + "\n";
  } catch (const InputError&) {
    return false;
  }
}

void WriteStamp(const fs::path& stamp, const std::string& fingerprint) { WriteFileAtomically(stamp, fingerprint + "\n"); }

// The embedders a variant runs with: its own, each of the experiment's when it uses appearance, or
// the first (the boxes are the same in every feature set) when it does not.
std::vector<std::string> EmbeddersOf(const ExperimentVariant& v, const Experiment& e, bool uses_appearance) {
  if (v.embedder) return {*v.embedder};
  if (!uses_appearance) return {e.embedders.front()};
  return e.embedders;
}

tracker::TrackingOptions VariantOptions(const tracker::TrackingOptions& base, const ExperimentVariant& v) {
  tracker::TrackingOptions options = base;
  if (!v.tracker.empty()) options.tracker = tracker::MakeTrackerSpec(v.tracker);
  if (v.features) options.parts = *NamesOf(tracker::FeatureParts{}).Find(*v.features);
  if (v.boxes) options.boxes = *NamesOf(tracker::TrackedBoxes{}).Find(*v.boxes);
  tracker::TrackerConfig& t = *options.tracker.config;
  auto set = [&](const char* key, auto value) {
    FieldSetter<decltype(value)> setter(key, value);
    t.Visit(setter);
    if (!setter.Found()) throw InputError("variant " + v.name + ": tracker " + options.tracker.name + " has no key " + key);
  };
  if (v.tau) set("max_cosine_distance", *v.tau);
  if (v.max_age) set("max_age", *v.max_age);
  if (v.distance) set("distance", *v.distance);
  if (v.gallery) set("gallery_budget", *v.gallery);
  options.ValidateOrThrow();
  return options;
}

struct PlannedSequence {
  dataset_builder::DatasetEntry entry;
  std::string subset;  // casual or same_cloth
  fs::path dir;
  bool in_shard{true};
};

std::string FormatEta(double seconds) {
  char text[32];
  if (seconds < 90) {
    std::snprintf(text, sizeof(text), "%.0f s", seconds);
  } else {
    std::snprintf(text, sizeof(text), "%.1f min", seconds / 60.0);
  }
  return text;
}

}  // namespace

ExperimentResult RunExperiment(const Experiment& experiment, const ExperimentOptions& options) {
  Stopwatch clock;
  const std::string scale_name = options.scale.empty() ? experiment.default_scale : options.scale;
  const auto found = experiment.scales.find(scale_name);
  if (found == experiment.scales.end()) {
    std::vector<std::string> names;
    for (const auto& [name, s] : experiment.scales) names.push_back(name);
    throw InputError("--scale must be one of " + JoinChoices(names) + " (the scales of " + experiment.file_label + "), got '" +
                     scale_name + "'");
  }
  const ExperimentScale& scale = found->second;
  options.shard.ValidateOrThrow();

  harness::Scenario base = harness::ReadScenarioFile(experiment.scenario_file);
  base.camera.width_px = scale.image_px;
  base.camera.height_px = scale.image_px;
  // the scale's size replaces the scenario's: focal length and centre follow it (a scenario's own
  // intrinsics are for its own size)
  camera_model::UseDefaultFocalAndCentre(base.camera);
  base.duration_s = scale.duration_s;
  base.output.video = false;
  base.output.overlay = false;
  // the tracking the variants start from: the scenario's, on the detection source asked for (the
  // rendered sequences do not depend on it)
  tracker::TrackingOptions base_tracking = base.tracking;
  if (!options.detections.empty()) {
    const std::vector<std::string> sources = tracker::DetectionSourceNames();
    if (std::find(sources.begin(), sources.end(), options.detections) == sources.end()) {
      throw InputError("--detections must be one of " + JoinChoices(sources) + ", got '" + options.detections + "'");
    }
    base_tracking.detector = tracker::MakeDetectionSourceSpec(options.detections);
  }
  if (base_tracking.detector.config->ReadsSequenceFiles()) {
    throw InputError("experiment: detection source " + base_tracking.detector.name +
                     " reads a sequence's files; the experiment renders its sequences (use sim, hog or learned)");
  }
  // features and tracks are kept per detection source, so that runs on different detections share
  // the rendered sequences and keep their own results
  const std::string detections = base_tracking.detector.name;
  auto features_folder = [&](const std::string& embedder, const std::string& sequence) {
    return options.out / "features" / scale.name / detections / embedder / sequence;
  };
  auto tracks_file = [&](const std::string& variant, const std::string& embedder, const std::string& sequence) {
    return options.out / "tracks" / scale.name / detections / variant / embedder / (sequence + ".txt");
  };
  dataset_builder::DatasetConfig plan_config;
  plan_config.groups = scale.groups;
  plan_config.seed = experiment.seed;
  std::vector<PlannedSequence> plan;
  for (dataset_builder::DatasetEntry& entry : dataset_builder::PlanDataset(base, plan_config)) {
    if (entry.split != "test") continue;
    if (!scale.rounds.empty() && std::find(scale.rounds.begin(), scale.rounds.end(), entry.round) == scale.rounds.end()) continue;
    PlannedSequence p;
    p.subset = entry.round == 0 ? "casual" : "same_cloth";
    p.dir = options.out / "data" / ("TGRSIM-" + scale.name) / entry.name;
    p.entry = std::move(entry);
    plan.push_back(std::move(p));
  }
  if (plan.empty()) throw InputError(experiment.file_label + ": scale " + scale.name + " plans no test sequence (more groups?)");
  for (size_t k = 0; k < plan.size(); ++k) plan[k].in_shard = dataset_builder::InShard(options.shard, k);

  // what each variant runs with, validated before anything is rendered
  struct Job {
    const ExperimentVariant* variant;
    std::string embedder;
    tracker::TrackingOptions tracking;
  };
  std::vector<Job> jobs;
  for (const ExperimentVariant& v : experiment.variants) {
    const tracker::TrackingOptions tracking = VariantOptions(base_tracking, v);
    for (const std::string& embedder : EmbeddersOf(v, experiment, tracking.UsesAppearance()))
      jobs.push_back({&v, embedder, tracking});
  }

  ExperimentResult result;
  result.scale = scale.name;
  result.detections = detections;
  result.sequences = static_cast<int>(plan.size());
  auto say = [&](const std::string& line) {
    if (options.progress) options.progress(line);
  };
  int done = 0;
  const int in_shard =
      static_cast<int>(std::count_if(plan.begin(), plan.end(), [](const PlannedSequence& p) { return p.in_shard; }));
  double work_s = 0.0;
  int worked = 0;
  for (const PlannedSequence& p : plan) {
    if (!p.in_shard) continue;
    Stopwatch sequence_clock;
    bool did_work = false;
    const std::string name = p.entry.name;
    auto step = [&](const std::string& what) {
      char head[64];
      std::snprintf(head, sizeof(head), "[%d/%d] ", done + 1, in_shard);
      std::string eta;
      if (worked > 0) eta = " (about " + FormatEta(work_s / worked * (in_shard - done)) + " left)";
      say(head + name + ": " + what + eta);
    };
    // 1. the sequence, rendered once
    const std::string sequence_print = Fingerprint(harness::FormatScenarioYaml(p.entry.scenario));
    if (!StampMatches(p.dir / "experiment.stamp", sequence_print)) {
      step("rendering");
      harness::WriteOptions write;
      write.images = true;
      harness::WriteSequence(p.entry.scenario, p.dir, write);
      WriteStamp(p.dir / "experiment.stamp", sequence_print);
      ++result.sequences_rendered;
      did_work = true;
    }
    // 2. detections and features, once per embedder
    std::map<std::string, std::string> features_prints;  // embedder -> fingerprint of its feature set
    for (const std::string& embedder : experiment.embedders) {
      const fs::path features = features_folder(embedder, name);
      tracker::TrackingOptions embed = base_tracking;
      embed.tracker = tracker::MakeTrackerSpec("tgrmpt");  // uses appearance: every box gets its features
      embed.embedder = *NamesOf(tracker::EmbedderKind{}).Find(embedder);
      embed.parts = tracker::FeatureParts::kBoth;
      embed.boxes = tracker::TrackedBoxes::kWholeBody;
      const std::string features_print = Fingerprint(sequence_print + harness::FormatTrackingConfigYaml(embed));
      features_prints[embedder] = features_print;
      if (!StampMatches(features / "experiment.stamp", features_print)) {
        step("embedding (" + embedder + ")");
        embed.export_features = features;
        tracker::TrackSequence(p.dir, embed);
        WriteStamp(features / "experiment.stamp", features_print);
        ++result.feature_sets_computed;
        did_work = true;
      }
    }
    // 3. every variant on the cached features
    for (const Job& job : jobs) {
      const fs::path features = features_folder(job.embedder, name);
      tracker::TrackingOptions run = job.tracking;
      run.detector = tracker::MakeDetectionSourceSpec("features");
      FieldSetter<std::string> wb("features_wb", (features / "det_wb.npy").string());
      FieldSetter<std::string> hs("features_hs", (features / "det_hs.npy").string());
      run.detector.config->Visit(wb);
      run.detector.config->Visit(hs);
      run.embedder = *NamesOf(tracker::EmbedderKind{}).Find(job.embedder);
      const fs::path tracks = tracks_file(job.variant->name, job.embedder, name);
      const std::string tracks_print = Fingerprint(features_prints.at(job.embedder) + harness::FormatTrackingConfigYaml(run));
      const fs::path stamp = tracks.parent_path() / (name + ".stamp");
      if (StampMatches(stamp, tracks_print) && fs::exists(tracks)) continue;
      std::error_code error;
      fs::create_directories(tracks.parent_path(), error);
      if (error) throw InputError(tracks.parent_path().string() + ": cannot create (" + error.message() + ")");
      const std::vector<dataset::MotRow> rows = tracker::TrackSequence(p.dir, run);
      WriteFileAtomically(tracks, dataset::FormatMotText(rows, dataset::MotFileKind::kTracker));
      WriteStamp(stamp, tracks_print);
      ++result.tracker_runs;
      did_work = true;
    }
    if (did_work) {
      work_s += sequence_clock.Seconds();
      ++worked;
    }
    step(did_work ? "done" : "done (all from the cache)");
    ++done;
  }

  // 4. scores, once every sequence of the plan is there
  result.complete = true;
  for (const PlannedSequence& p : plan) {
    for (const Job& job : jobs) {
      const fs::path tracks = tracks_file(job.variant->name, job.embedder, p.entry.name);
      std::error_code error;
      if (!fs::exists(tracks, error)) result.complete = false;
    }
  }
  if (!result.complete) {
    result.wall_s = clock.Seconds();
    return result;
  }
  const metrics::MetricSelection metrics = metrics::MetricSelection::Parse("HOTA,CLEAR,Identity,TGR_HOTA");
  struct GroundTruth {
    int seq_length{0};
    fs::path file[2];  // by TrackedBoxes: gt.txt, gt_hs.txt
    std::vector<dataset::MotRow> rows[2];
  };
  std::vector<GroundTruth> truths;  // per planned sequence, read once for every variant
  for (const PlannedSequence& p : plan) {
    GroundTruth truth;
    truth.seq_length = dataset::ReadSeqInfo(p.dir / "seqinfo.ini").seq_length;
    truth.file[0] = p.dir / "gt" / "gt.txt";
    truth.file[1] = p.dir / "gt" / "gt_hs.txt";
    for (int k = 0; k < 2; ++k)
      truth.rows[k] = dataset::ReadMotFile(truth.file[k], dataset::MotFileKind::kGroundTruth, truth.seq_length);
    truths.push_back(std::move(truth));
  }
  for (const std::string subset : {"casual", "same_cloth"}) {
    for (const Job& job : jobs) {
      std::vector<metrics::SequenceScores> per_sequence;
      VariantScores scores;
      for (size_t k = 0; k < plan.size(); ++k) {
        const PlannedSequence& p = plan[k];
        if (p.subset != subset) continue;
        const GroundTruth& truth = truths[k];
        const fs::path tracks = tracks_file(job.variant->name, job.embedder, p.entry.name);
        const std::vector<dataset::MotRow> rows = dataset::ReadMotFile(tracks, dataset::MotFileKind::kTracker, truth.seq_length);
        // a variant is scored against the truth of the boxes it tracks
        const int part = job.tracking.boxes == tracker::TrackedBoxes::kWholeBody ? 0 : 1;
        per_sequence.push_back(metrics::ScoreSequence(
            metrics::PrepareSequence(truth.rows[part], rows, truth.seq_length, {}, truth.file[part].string(), tracks.string()),
            metrics));
        for (const metrics::FieldGroup& group : metrics::SummaryFields(per_sequence.back())) {
          for (const metrics::NamedValue& field : group.fields) scores.sequences[p.entry.name][field.name] = field.value;
        }
      }
      if (per_sequence.empty()) continue;
      for (const metrics::FieldGroup& group : metrics::SummaryFields(metrics::CombineScores(per_sequence, metrics))) {
        for (const metrics::NamedValue& field : group.fields) scores.combined[field.name] = field.value;
      }
      // a variant without appearance ran once: its scores stand for every embedder
      const bool one_for_all = !job.variant->embedder && !job.tracking.UsesAppearance();
      for (const std::string& embedder : one_for_all ? experiment.embedders : std::vector<std::string>{job.embedder}) {
        result.scores[subset][embedder][job.variant->name] = scores;
      }
    }
  }
  // 5. the paper's orderings
  for (const ExperimentCheck& check : experiment.checks) {
    if (!check.scales.empty() && std::find(check.scales.begin(), check.scales.end(), scale.name) == check.scales.end()) continue;
    for (const auto& [subset, by_embedder] : result.scores) {
      if (!check.subset.empty() && check.subset != subset) continue;
      for (const auto& [embedder, by_variant] : by_embedder) {
        if (!check.embedder.empty() && check.embedder != embedder) continue;
        const auto left = by_variant.find(check.left);
        const auto right = by_variant.find(check.right);
        if (left == by_variant.end() || right == by_variant.end()) continue;
        CheckOutcome outcome;
        outcome.text = check.text;
        outcome.where = subset + "/" + embedder;
        outcome.left = left->second.combined.at(check.left_metric);
        outcome.right = right->second.combined.at(check.right_metric);
        outcome.passed = check.op == ">" ? outcome.left > outcome.right : outcome.left >= outcome.right;
        result.checks.push_back(outcome);
      }
    }
  }
  result.wall_s = clock.Seconds();
  WriteExperimentReport(experiment, result, options.out);
  return result;
}

}  // namespace tgrsim::experiment
