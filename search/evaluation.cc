#include "search/evaluation.h"

#include <algorithm>
#include <cmath>

#include <nlohmann/json.hpp>

#include "common/input_error.h"
#include "common/stopwatch.h"

namespace tgrsim::search {
namespace {

using nlohmann::json;

// A run whose premise failed ranks after every run whose premise held, by how far it missed.
constexpr double kPremiseRank = 1000.0;

double TermMargin(const ObjectiveTerm& term, const harness::Verdict& verdict, double frame_rate_hz) {
  using Status = harness::Verdict::Status;
  if (verdict.status == Status::kInconclusive || verdict.status == Status::kNotJudged) return kNaN;
  if (term.criterion.OnEvent()) {
    if (std::isfinite(verdict.margin_s)) return verdict.margin_s / term.scale;
    // failed without a measure of by how much (the id never came back): by its whole window
    if (verdict.status == Status::kFail) return -(verdict.last_frame - verdict.first_frame + 1) / frame_rate_hz / term.scale;
    return kNaN;
  }
  if (!std::isfinite(verdict.value)) return kNaN;
  const double t = term.criterion.threshold;
  switch (term.criterion.op) {
    case harness::Criterion::Op::kAtLeast:
    case harness::Criterion::Op::kAbove: return (verdict.value - t) / term.scale;
    case harness::Criterion::Op::kAtMost:
    case harness::Criterion::Op::kBelow: return (t - verdict.value) / term.scale;
  }
  return kNaN;
}

json Number(double value) { return std::isfinite(value) ? json(value) : json(nullptr); }
double NumberOf(const json& value) { return value.is_null() ? kNaN : value.get<double>(); }

}  // namespace

const NameTable<RunVerdict>& NamesOf(RunVerdict) {
  static const NameTable<RunVerdict> kNames = {
      {RunVerdict::kPass, "pass"}, {RunVerdict::kFail, "fail"}, {RunVerdict::kPremise, "premise"}};
  return kNames;
}

std::string FailureSignature::Text() const {
  std::string text = criterion;
  if (!event.empty()) {
    text += " [" + event_kind;
    for (size_t k = 0; k < people.size(); ++k) text += (k == 0 ? " P" : ",P") + std::to_string(people[k]);
    text += "]";
  }
  return text;
}

RunRecord Assess(const SearchSpace& space, const harness::Scenario& scenario, const harness::RunResult& result) {
  RunRecord record;
  record.frames = result.timings.frames;
  record.ground_truth_hash = result.ground_truth_hash;
  record.tracks_hash = result.tracks_hash;
  record.premise_held = true;
  for (const harness::EventOutcome& e : result.events) {
    record.premise_held = record.premise_held && e.realised;
    if (std::isfinite(e.premise_slack)) {
      record.premise_slack = std::isnan(record.premise_slack) ? e.premise_slack : std::min(record.premise_slack, e.premise_slack);
    } else if (!e.realised) {
      record.premise_slack = -1.0;  // not started: as far from holding as a rule measures
    }
  }
  // a term fails with a margin below 0; one without a margin judged nothing (a figure that could
  // not be computed, an inconclusive or unjudged event criterion)
  bool failed = false;
  bool unjudged = false;
  const harness::Verdict* worst = nullptr;
  double worst_margin = 0.0;
  for (size_t k = 0; k < space.objective.size(); ++k) {
    const harness::Verdict& v = result.verdicts.at(k);
    TermResult term;
    term.status = harness::NamesOf(v.status).Name(v.status);
    term.value = v.criterion.OnEvent() ? v.margin_s : v.value;
    term.margin = TermMargin(space.objective[k], v, scenario.world.frame_rate_hz);
    if (std::isnan(term.margin)) {
      unjudged = true;
    } else {
      record.robustness = std::isnan(record.robustness) ? term.margin : std::min(record.robustness, term.margin);
      if (v.status == harness::Verdict::Status::kFail) {
        failed = true;
        if (worst == nullptr || term.margin < worst_margin) {
          worst = &v;
          worst_margin = term.margin;
        }
      }
    }
    record.terms.push_back(term);
  }
  // as `tgrsim run` decides: a failure counts when every event happened, even beside a term that
  // judged nothing; without a failure, a term that judged nothing makes the run test nothing
  record.premise_held = record.premise_held && (failed || !unjudged);
  if (!record.premise_held) {
    record.verdict = RunVerdict::kPremise;
    record.robustness = kNaN;
    const double missed = std::isfinite(record.premise_slack) ? std::max(0.0, -record.premise_slack) : 1.0;
    record.ranking = kPremiseRank + missed;
    return record;
  }
  record.ranking = std::isfinite(record.robustness) ? record.robustness : 0.0;
  record.verdict = failed ? RunVerdict::kFail : RunVerdict::kPass;
  if (failed) {
    FailureSignature& f = record.failure;
    f.criterion = worst->criterion.Text();
    f.event = worst->criterion.event;
    f.last_frame = worst->last_frame;
    for (const harness::EventOutcome& e : result.events) {
      if (e.name != f.event || f.event.empty()) continue;
      f.event_kind = sim::NamesOf(e.kind).Name(e.kind);
      f.people = e.people;
      std::sort(f.people.begin(), f.people.end());
    }
  }
  return record;
}

RunRecord EvaluateScenario(const SearchSpace& space, const harness::Scenario& scenario) {
  const Stopwatch stopwatch;
  const harness::RunResult result = harness::RunInMemory(scenario, {});
  RunRecord record = Assess(space, scenario, result);
  record.seconds = stopwatch.Seconds();
  return record;
}

std::string RecordToJson(const RunRecord& r) {
  json terms = json::array();
  for (const TermResult& t : r.terms)
    terms.push_back({{"value", Number(t.value)}, {"status", t.status}, {"margin", Number(t.margin)}});
  json failure = nullptr;
  if (r.verdict == RunVerdict::kFail) {
    failure = {{"criterion", r.failure.criterion},
               {"event", r.failure.event},
               {"event_kind", r.failure.event_kind},
               {"people", r.failure.people},
               {"last_frame", r.failure.last_frame}};
  }
  const json record = {{"index", r.index},
                       {"round", r.round},
                       {"u", r.u},
                       {"values", r.values},
                       {"terms", terms},
                       {"premise_held", r.premise_held},
                       {"premise_slack", Number(r.premise_slack)},
                       {"robustness", Number(r.robustness)},
                       {"ranking", r.ranking},
                       {"verdict", NamesOf(r.verdict).Name(r.verdict)},
                       {"failure", failure},
                       {"frames", r.frames},
                       {"ground_truth_hash", r.ground_truth_hash},
                       {"tracks_hash", r.tracks_hash},
                       {"seconds", r.seconds}};
  return record.dump(1) + "\n";
}

RunRecord RecordFromJson(const std::string& text, const std::string& label) {
  try {
    const json j = json::parse(text);
    RunRecord r;
    r.index = j.at("index").get<int>();
    r.round = j.at("round").get<int>();
    r.u = j.at("u").get<Point>();
    r.values = j.at("values").get<std::vector<std::string>>();
    for (const json& t : j.at("terms")) {
      r.terms.push_back({NumberOf(t.at("value")), t.at("status").get<std::string>(), NumberOf(t.at("margin"))});
    }
    r.premise_held = j.at("premise_held").get<bool>();
    r.premise_slack = NumberOf(j.at("premise_slack"));
    r.robustness = NumberOf(j.at("robustness"));
    r.ranking = j.at("ranking").get<double>();
    const std::string verdict = j.at("verdict").get<std::string>();
    const auto found = NamesOf(RunVerdict{}).Find(verdict);
    if (!found) throw InputError("verdict '" + verdict + "' is not pass, fail or premise");
    r.verdict = *found;
    if (!j.at("failure").is_null()) {
      const json& f = j.at("failure");
      r.failure = {f.at("criterion").get<std::string>(), f.at("event").get<std::string>(), f.at("event_kind").get<std::string>(),
                   f.at("people").get<std::vector<int>>(), f.at("last_frame").get<int>()};
    }
    r.frames = j.at("frames").get<int>();
    r.ground_truth_hash = j.at("ground_truth_hash").get<std::string>();
    r.tracks_hash = j.at("tracks_hash").get<std::string>();
    r.seconds = j.at("seconds").get<double>();
    return r;
  } catch (const json::exception& error) {
    throw InputError(label + ": not a search run record (" + error.what() + ")");
  } catch (const InputError& error) {
    throw InputError(label + ": " + error.what());
  }
}

}  // namespace tgrsim::search
