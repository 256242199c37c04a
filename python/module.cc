// The Python module `tgrsim`: the C++ library (scenarios, the frame generator with its exact ground
// truth, the evaluator, the trackers, scenario runs) for Python code. docs/python.md says how to use
// it; tests/python/ tests it.

#include <algorithm>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>
#include <yaml-cpp/yaml.h>

#include "common/input_error.h"
#include "harness/generate.h"
#include "harness/run.h"
#include "harness/scenario.h"
#include "harness/sequence_files.h"
#include "harness/tracking_config.h"
#include "metrics/evaluator.h"
#include "metrics/hota.h"
#include "metrics/report.h"
#include "python/convert.h"
#include "search/space.h"
#include "tracker/sequence_tracking.h"

namespace tgrsim::python {
namespace {

namespace fs = std::filesystem;

// A scenario as Python holds it: the parsed value and the file it came from.
struct PyScenario {
  harness::Scenario scenario;
  std::string source;  // the file (and "with overrides"), or the label of YAML text
};

std::string PathText(const py::handle& path) {
  return py::str(py::module_::import("os").attr("fspath")(path)).cast<std::string>();
}

// Scenario.load: the file as ReadScenarioFile reads it, each override set at its key path first.
PyScenario LoadScenario(const py::object& path_object, const std::optional<py::dict>& overrides) {
  const fs::path path = PathText(path_object);
  if (!overrides || overrides->empty()) return {harness::ReadScenarioFile(path), path.string()};
  YAML::Node root;
  const std::string text = ReadTextFile(path);
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& error) {
    // the reader gives the file's own message (line and column)
    return {harness::ParseScenarioYaml(text, path.string()), path.string()};
  }
  if (!root.IsDefined() || root.IsNull()) root = YAML::Node(YAML::NodeType::Map);
  for (const auto& [key, value] : *overrides) {
    if (!py::isinstance<py::str>(key)) {
      throw InputError(path.string() + ": overrides: keys are key paths (str), got " + py::repr(key).cast<std::string>());
    }
    const std::string name = key.cast<std::string>();
    search::SetKeyPath(root, name, ToYaml(value, "overrides[" + name + "]"));
  }
  YAML::Emitter emitter;
  emitter << root;
  const std::string label = path.string() + " (with overrides)";
  return {harness::ParseScenarioYamlOfFile(emitter.c_str(), label, path), label};
}

py::dict ScenarioDict(const harness::Scenario& scenario) {
  return ToPython(YAML::Load(harness::FormatScenarioYaml(scenario))).cast<py::dict>();
}

// One generated frame.
struct PyFrame {
  int index{0};  // 1-based, as img1/000001.jpg
  double time_s{0.0};
  std::string phase;
  py::object rgb;            // (H, W, 3) uint8, or None without images
  py::dict gt;               // the ground truth as arrays (docs/python.md)
  py::array_t<double> X_WC;  // (4, 4) optical camera pose in the world
  py::array_t<double> base_p_W;
  double base_heading_rad{0.0};
  double pan_rad{0.0};
  double tilt_rad{0.0};
  py::dict camera;  // the intrinsics, as the scenario's camera section
};

template <class T>
py::array_t<T> Column(size_t rows, size_t columns) {
  return columns == 1 ? py::array_t<T>(rows) : py::array_t<T>({rows, columns});
}

void PutBox(double* out, const sim::PixelBox& box) {
  out[0] = box.left_px;
  out[1] = box.top_px;
  out[2] = box.right_px;
  out[3] = box.bottom_px;
}

// The ground truth of a frame as arrays, one row per person in id order.
py::dict TruthArrays(const harness::FrameRecord& record, double min_visibility) {
  const std::vector<sim::PersonTruth>& people = record.people;
  const size_t n = people.size();
  auto ids = Column<int32_t>(n, 1);
  auto in_view = Column<bool>(n, 1);
  auto wb_tight = Column<double>(n, 4), wb_amodal = Column<double>(n, 4);
  auto hs_tight = Column<double>(n, 4), hs_amodal = Column<double>(n, 4);
  auto wb_pixels = Column<int32_t>(n, 1), hs_pixels = Column<int32_t>(n, 1);
  auto visibility = Column<double>(n, 1), hs_visibility = Column<double>(n, 1), in_field = Column<double>(n, 1);
  auto p_W = Column<double>(n, 3), p_C = Column<double>(n, 3), head_W = Column<double>(n, 3);
  for (size_t k = 0; k < n; ++k) {
    const sim::PersonTruth& p = people[k];
    ids.mutable_data()[k] = p.id;
    in_view.mutable_data()[k] = p.in_view;
    PutBox(wb_tight.mutable_data() + 4 * k, p.wb_tight);
    PutBox(wb_amodal.mutable_data() + 4 * k, p.wb_amodal);
    PutBox(hs_tight.mutable_data() + 4 * k, p.hs_tight);
    PutBox(hs_amodal.mutable_data() + 4 * k, p.hs_amodal);
    wb_pixels.mutable_data()[k] = p.wb_pixels;
    hs_pixels.mutable_data()[k] = p.hs_pixels;
    visibility.mutable_data()[k] = p.visibility;
    hs_visibility.mutable_data()[k] = p.hs_visibility;
    in_field.mutable_data()[k] = p.in_field;
    for (int i = 0; i < 3; ++i) {
      p_W.mutable_data()[3 * k + i] = p.p_W[i];
      p_C.mutable_data()[3 * k + i] = p.p_C[i];
      head_W.mutable_data()[3 * k + i] = p.head_W[i];
    }
  }
  py::dict gt;
  gt["ids"] = ids;
  gt["in_view"] = in_view;
  gt["wb_tight"] = wb_tight;
  gt["wb_amodal"] = wb_amodal;
  gt["hs_tight"] = hs_tight;
  gt["hs_amodal"] = hs_amodal;
  gt["wb_pixels"] = wb_pixels;
  gt["hs_pixels"] = hs_pixels;
  gt["visibility"] = visibility;
  gt["hs_visibility"] = hs_visibility;
  gt["in_field"] = in_field;
  gt["p_W"] = p_W;
  gt["p_C"] = p_C;
  gt["head_W"] = head_W;
  // the rows gt/gt.txt and gt/gt_hs.txt hold for this frame
  const std::vector<harness::FrameRecord> one = {record};
  gt["mot_wb"] =
      MotArray(harness::GroundTruthRows(one, harness::GtBox::kWholeBody, min_visibility), dataset::MotFileKind::kGroundTruth);
  gt["mot_hs"] =
      MotArray(harness::GroundTruthRows(one, harness::GtBox::kHeadShoulder, min_visibility), dataset::MotFileKind::kGroundTruth);
  return gt;
}

// Steps a scenario's world frame by frame (harness::SequenceGenerator), the GIL released while
// it simulates and renders.
class PyGenerator {
 public:
  PyGenerator(const PyScenario& scenario, bool images)
      : generator_(std::make_unique<harness::SequenceGenerator>(scenario.scenario, images)), images_(images) {
    camera_ = ScenarioDict(scenario.scenario)["camera"];
  }

  PyFrame Next() {
    bool more = false;
    {
      py::gil_scoped_release release;
      more = generator_->Next();
    }
    if (!more) throw py::stop_iteration();
    const harness::FrameRecord& record = generator_->frame();
    PyFrame frame;
    frame.index = record.frame;
    frame.time_s = record.time_s;
    frame.phase = record.phase;
    if (images_) {
      const cv::Mat& rgb = generator_->images().color_rgb;
      py::array_t<uint8_t> array({rgb.rows, rgb.cols, 3});
      for (int row = 0; row < rgb.rows; ++row) {
        std::copy_n(rgb.ptr<uint8_t>(row), static_cast<size_t>(rgb.cols) * 3, array.mutable_data(row, 0, 0));
      }
      frame.rgb = std::move(array);
    } else {
      frame.rgb = py::none();
    }
    frame.gt = TruthArrays(record, generator_->scenario().output.min_visibility);
    frame.X_WC = py::array_t<double>({4, 4});
    const Eigen::Matrix4d X_WC = record.X_WC.matrix();
    for (int r = 0; r < 4; ++r) {
      for (int c = 0; c < 4; ++c) frame.X_WC.mutable_at(r, c) = X_WC(r, c);
    }
    frame.base_p_W = py::array_t<double>(2);
    frame.base_p_W.mutable_at(0) = record.base_p_W.x();
    frame.base_p_W.mutable_at(1) = record.base_p_W.y();
    frame.base_heading_rad = record.base_heading_rad;
    frame.pan_rad = record.pan_rad;
    frame.tilt_rad = record.tilt_rad;
    frame.camera = camera_;
    return frame;
  }

 private:
  std::unique_ptr<harness::SequenceGenerator> generator_;
  bool images_;
  py::dict camera_;
};

// TrackEval's result of one sequence: {family: {field: value}}, the HOTA families' per-alpha
// fields as arrays of 19 alphas (as TrackEval keeps them), the rest as float or int.
py::dict ScoresDict(const metrics::SequenceScores& scores) {
  py::dict result;
  for (const metrics::FieldGroup& group : metrics::SummaryFields(scores)) {
    py::dict fields;
    for (const metrics::NamedValue& field : group.fields) {
      if (field.is_count) {
        fields[py::str(field.name)] = py::int_(static_cast<long long>(field.value));
      } else {
        fields[py::str(field.name)] = py::float_(field.value);
      }
    }
    result[py::str(group.metric)] = fields;
  }
  auto per_alpha = [&](const std::optional<metrics::HotaResult>& hota, const char* family, const std::string& prefix,
                       bool assoc_counts) {
    if (!hota) return;
    py::dict fields = result[family].cast<py::dict>();
    auto put = [&](const std::string& name, const metrics::AlphaArray& values) {
      py::array_t<double> array(static_cast<py::ssize_t>(values.size()));
      std::copy(values.begin(), values.end(), array.mutable_data());
      fields[py::str(prefix + name)] = array;
    };
    put("HOTA", hota->hota);
    put("DetA", hota->det_a);
    put("AssA", hota->ass_a);
    put("DetRe", hota->det_re);
    put("DetPr", hota->det_pr);
    put("AssRe", hota->ass_re);
    put("AssPr", hota->ass_pr);
    put("LocA", hota->loc_a);
    put("OWTA", hota->owta);
    put("HOTA_TP", hota->hota_tp);
    put("HOTA_FN", hota->hota_fn);
    put("HOTA_FP", hota->hota_fp);
    if (assoc_counts) {
      put("TP", hota->assoc_tp);
      put("FN", hota->assoc_fn);
      put("FP", hota->assoc_fp);
    }
  };
  per_alpha(scores.hota, "HOTA", "", false);
  per_alpha(scores.tgr_hota, "TGR_HOTA", "TGR_", true);
  per_alpha(scores.tgrp_hota, "TGRP_HOTA", "TGRP_", true);
  return result;
}

metrics::SequenceScores ScoreOne(const py::handle& gt, const py::handle& pred, std::optional<int> seq_length,
                                 const metrics::EvalOptions& options, const std::string& gt_label,
                                 const std::string& pred_label) {
  const int max_length = seq_length.value_or(std::numeric_limits<int>::max());
  const std::string gt_name = IsPath(gt) ? PathText(gt) : gt_label;
  const std::string pred_name = IsPath(pred) ? PathText(pred) : pred_label;
  const auto gt_rows = MotRowsOf(gt, gt_name, dataset::MotFileKind::kGroundTruth, max_length);
  const auto pred_rows = MotRowsOf(pred, pred_name, dataset::MotFileKind::kTracker, max_length);
  const int length = seq_length ? *seq_length : metrics::LastFrame(gt_rows, pred_rows);
  py::gil_scoped_release release;
  return metrics::ScoreSequence(metrics::PrepareSequence(gt_rows, pred_rows, length, options.preproc, gt_name, pred_name),
                                options.metrics);
}

bool IsSequenceList(const py::handle& value) { return py::isinstance<py::list>(value) || py::isinstance<py::tuple>(value); }

py::dict Evaluate(const py::object& gt, const py::object& pred, const py::object& seq_length, const std::string& metric_list,
                  const std::optional<std::vector<std::string>>& names) {
  metrics::EvalOptions options;
  options.metrics = metrics::MetricSelection::Parse(metric_list);
  if (!IsSequenceList(gt)) {
    if (IsSequenceList(pred)) throw InputError("evaluate: gt is one sequence but pred is a list");
    std::optional<int> length;
    if (!seq_length.is_none()) length = seq_length.cast<int>();
    if (length && *length < 1) throw InputError("evaluate: seq_length must be at least 1, got " + std::to_string(*length));
    return ScoresDict(ScoreOne(gt, pred, length, options, "gt", "pred"));
  }
  const py::sequence gts = gt.cast<py::sequence>();
  if (!IsSequenceList(pred) || py::len(pred) != py::len(gt)) {
    throw InputError("evaluate: gt is a list of " + std::to_string(py::len(gt)) + " sequences; pred must be a list of as many");
  }
  const py::sequence preds = pred.cast<py::sequence>();
  const size_t count = py::len(gts);
  if (names && names->size() != count) {
    throw InputError("evaluate: " + std::to_string(names->size()) + " names for " + std::to_string(count) + " sequences");
  }
  if (!seq_length.is_none() && !IsSequenceList(seq_length)) {
    throw InputError("evaluate: with a list of sequences, seq_length is a list of as many lengths (or None)");
  }
  std::vector<metrics::SequenceScores> scores;
  py::dict result;
  for (size_t k = 0; k < count; ++k) {
    const std::string name = names ? (*names)[k] : "seq" + std::to_string(k + 1);
    std::optional<int> length;
    if (!seq_length.is_none()) {
      const py::sequence lengths = seq_length.cast<py::sequence>();
      if (py::len(lengths) != count) throw InputError("evaluate: seq_length must list one length per sequence");
      if (!lengths[k].is_none()) length = lengths[k].cast<int>();
    }
    scores.push_back(
        ScoreOne(gts[k], preds[k], length, options, "gt[" + std::to_string(k) + "]", "pred[" + std::to_string(k) + "]"));
    result[py::str(name)] = ScoresDict(scores.back());
  }
  result["COMBINED"] = ScoresDict(metrics::CombineScores(scores, options.metrics));
  return result;
}

// The tracking options of a config dict (sections detector, embedder, tracker) and the shortcuts.
tracker::TrackingOptions TrackingOptionsOf(const std::optional<py::dict>& config, const std::optional<std::string>& tracker) {
  YAML::Node root(YAML::NodeType::Map);
  if (config) root = ToYaml(*config, "config");
  if (tracker) root["tracker"]["type"] = *tracker;
  YAML::Emitter emitter;
  emitter << root;
  return harness::ParseTrackingConfigYaml(emitter.c_str(), "tracking config");
}

py::array_t<double> Track(const py::object& sequence, const std::optional<std::string>& tracker,
                          const std::optional<py::dict>& config) {
  const tracker::TrackingOptions options = TrackingOptionsOf(config, tracker);
  const fs::path folder = PathText(sequence);
  std::vector<dataset::MotRow> rows;
  {
    py::gil_scoped_release release;
    rows = tracker::TrackSequence(folder, options);
  }
  return MotArray(rows, dataset::MotFileKind::kTracker);
}

py::dict RunDict(const harness::Scenario& scenario, const harness::RunResult& result) {
  py::dict out;
  out["scenario"] = scenario.name;
  out["tracker"] = result.tracker_name;
  out["outcome"] = std::string(harness::NamesOf(result.outcome).Name(result.outcome));
  out["passed"] = result.passed;
  py::dict figures;
  for (const auto& [name, value] : result.figures) figures[py::str(name)] = value;
  out["figures"] = figures;
  py::list verdicts;
  for (const harness::Verdict& v : result.verdicts) {
    py::dict verdict;
    verdict["criterion"] = v.criterion.Text();
    verdict["status"] = std::string(harness::NamesOf(v.status).Name(v.status));
    verdict["passed"] = v.passed;
    verdict["value"] = v.value;
    verdict["first_frame"] = v.first_frame;
    verdict["last_frame"] = v.last_frame;
    verdict["frames_judged"] = v.frames_judged;
    verdict["margin_s"] = v.margin_s;
    verdict["detail"] = v.detail;
    verdicts.append(verdict);
  }
  out["verdicts"] = verdicts;
  py::list events;
  for (const harness::EventOutcome& e : result.events) {
    py::dict event;
    event["name"] = e.name;
    event["kind"] = std::string(sim::NamesOf(e.kind).Name(e.kind));
    event["people"] = e.people;
    event["start_frame"] = e.start_frame;
    event["end_frame"] = e.end_frame;
    event["realised"] = e.realised;
    event["finding"] = e.finding;
    events.append(event);
  }
  out["events"] = events;
  out["summary"] = harness::FormatRunSummary(scenario, result);
  return out;
}

py::dict Run(const PyScenario& scenario, const py::object& out, bool video, const py::object& tracker_output,
             const std::string& tracker_command) {
  harness::RunOptions options;
  options.video = video;
  if (!tracker_output.is_none()) options.tracker_output = PathText(tracker_output);
  options.tracker_command = tracker_command;
  harness::RunResult result;
  if (out.is_none()) {
    if (options.External()) throw InputError("run: an external tracker needs a report folder (out=...)");
    py::gil_scoped_release release;
    result = harness::RunInMemory(scenario.scenario, options);
  } else {
    options.report_dir = PathText(out);
    py::gil_scoped_release release;
    result = harness::RunScenario(scenario.scenario, options);
  }
  return RunDict(scenario.scenario, result);
}

}  // namespace
}  // namespace tgrsim::python

PYBIND11_MODULE(tgrsim, m) {
  namespace py = pybind11;
  using namespace tgrsim::python;  // NOLINT(google-build-using-namespace): the module's own names
  m.doc() =
      "tgrsim: tour-guide robot tracking harness (scenarios, frames with exact ground truth, TrackEval's "
      "figures, trackers, scenario runs)";
  // bad input (a file, a value, an argument) is a ValueError with the CLI's message
  py::register_exception_translator([](std::exception_ptr error) {
    try {
      if (error) std::rethrow_exception(error);
    } catch (const tgrsim::InputError& input) {
      PyErr_SetString(PyExc_ValueError, input.what());
    }
  });

  py::class_<PyScenario>(m, "Scenario", "A scenario file, parsed and checked (docs/scenarios.md)")
      .def_static("load", &LoadScenario, py::arg("path"), py::arg("overrides") = py::none(),
                  "Reads a scenario file; overrides maps key paths ('duration_s', 'group.seed', "
                  "'script.actions[0].start_s') to values set before it is checked")
      .def_static(
          "from_yaml",
          [](const std::string& text, const std::string& label) {
            return PyScenario{tgrsim::harness::ParseScenarioYaml(text, label), label};
          },
          py::arg("text"), py::arg("label") = "<yaml>", "Parses scenario YAML text")
      .def_property_readonly("name", [](const PyScenario& s) { return s.scenario.name; })
      .def_property_readonly("source", [](const PyScenario& s) { return s.source; })
      .def(
          "to_dict", [](const PyScenario& s) { return ScenarioDict(s.scenario); },
          "The scenario with every value spelled out, as a dict")
      .def(
          "to_yaml", [](const PyScenario& s) { return tgrsim::harness::FormatScenarioYaml(s.scenario); },
          "The scenario as YAML with every value spelled out (tgrsim reads it back to the same scenario)")
      .def("__repr__", [](const PyScenario& s) { return "<tgrsim.Scenario '" + s.scenario.name + "' from " + s.source + ">"; });

  py::class_<PyFrame>(m, "Frame", "One generated frame: the image, the exact ground truth, the camera")
      .def_readonly("index", &PyFrame::index, "1-based, as img1/000001.jpg")
      .def_readonly("time_s", &PyFrame::time_s)
      .def_readonly("phase", &PyFrame::phase, "tour phase: greeting, transit_E1, dwell_E1, ...")
      .def_readonly("rgb", &PyFrame::rgb, "(H, W, 3) uint8 RGB, or None when generated without images")
      .def_readonly("gt", &PyFrame::gt, "ground truth arrays by name, one row per person in id order")
      .def_readonly("X_WC", &PyFrame::X_WC, "(4, 4) optical camera pose in the world (+z forward, +y down)")
      .def_readonly("base_p_W", &PyFrame::base_p_W, "robot base on the floor (m)")
      .def_readonly("base_heading_rad", &PyFrame::base_heading_rad)
      .def_readonly("pan_rad", &PyFrame::pan_rad)
      .def_readonly("tilt_rad", &PyFrame::tilt_rad)
      .def_readonly("camera", &PyFrame::camera, "the intrinsics (the scenario's camera section)")
      .def("__repr__", [](const PyFrame& f) { return "<tgrsim.Frame " + std::to_string(f.index) + " " + f.phase + ">"; });

  py::class_<PyGenerator>(m, "Generator", "Steps a scenario's tour frame by frame, rendering each frame")
      .def(py::init<const PyScenario&, bool>(), py::arg("scenario"), py::arg("images") = true,
           "images=False renders only what the ground truth needs (faster; Frame.rgb is None)")
      .def("__iter__", [](PyGenerator& g) -> PyGenerator& { return g; })
      .def("__next__", &PyGenerator::Next);

  m.def("evaluate", &Evaluate, py::arg("gt"), py::arg("pred"), py::arg("seq_length") = py::none(),
        py::arg("metrics") = "HOTA,CLEAR,Identity,TGR_HOTA,TGRP_HOTA", py::arg("names") = py::none(),
        "Scores tracker output against ground truth as TrackEval does: each a MOTChallenge file path or an "
        "array of its rows, or lists of them (one per sequence, plus COMBINED). Returns {family: {field: value}} "
        "under TrackEval's names; the HOTA families' per-alpha fields are arrays of 19 alphas");
  m.def("track", &Track, py::arg("sequence"), py::arg("tracker") = py::none(), py::arg("config") = py::none(),
        "Tracks a MOTChallenge / TGRDB sequence folder as `tgrsim track` does; config holds the sections "
        "detector, embedder, tracker (docs/scenarios.md); returns the (N, 10) MOTChallenge rows");
  m.def("run", &Run, py::arg("scenario"), py::arg("out") = py::none(), py::arg("video") = false,
        py::arg("tracker_output") = py::none(), py::arg("tracker_command") = "",
        "Runs a scenario as `tgrsim run` does (a report folder when out is given, else in memory); returns the "
        "figures, verdicts, scripted events and outcome");
  m.attr("__version__") = "0.1.0";
}
