#include "search/search.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <set>
#include <tuple>

#include <nlohmann/json.hpp>

#include "common/fingerprint.h"
#include "common/input_error.h"
#include "harness/run.h"
#include "search/report.h"
#include "search/shrink.h"

namespace tgrsim::search {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

std::string RunName(int index) {
  char name[32];
  std::snprintf(name, sizeof(name), "%05d", index);
  return name;
}

fs::path RunFile(const fs::path& out, int index) { return out / "runs" / (RunName(index) + ".json"); }

// The settings a resumed or sharded search must share with the one that started it.
json Settings(const SearchSpace& space, const SearchOptions& o) {
  return {{"space", space.name},          {"space_fingerprint", space.fingerprint},
          {"sampler", o.sampler},         {"seed", o.seed},
          {"budget", o.budget},           {"round_size", o.round_size},
          {"elite_share", o.elite_share}, {"tracking", o.adjust_text}};
}

struct State {
  int rounds_done{0};
  std::string sampler_state;  // before the next round's draw; empty: a fresh sampler
  bool finished{false};
};

SamplerContext ContextOf(const SearchSpace& space, const SearchOptions& o) {
  SamplerContext context;
  for (const Parameter& p : space.parameters) {
    context.choices.push_back(p.kind == Parameter::Kind::kChoice ? static_cast<int>(p.choices.size()) : 0);
  }
  context.seed = o.seed;
  context.elite_share = o.elite_share;
  return context;
}

State LoadState(const SearchSpace& space, const SearchOptions& o) {
  const fs::path file = o.out / "search.json";
  std::error_code error;
  if (!fs::exists(file, error)) {
    if (fs::exists(o.out, error) && !fs::is_directory(o.out, error)) throw InputError(o.out.string() + ": not a folder");
    // a new search goes into a missing or empty folder, or one holding only what a search writes
    // (its runs, a Slurm submission's logs)
    if (fs::is_directory(o.out, error)) {
      const std::set<std::string> ours = {"runs", "slurm-logs"};
      for (const fs::directory_entry& entry : fs::directory_iterator(o.out, error)) {
        if (ours.count(entry.path().filename().string()) == 0) {
          throw InputError(o.out.string() + ": a folder that holds something other than a search (" +
                           entry.path().filename().string() + ", and no search.json): give a new or empty folder");
        }
      }
    }
    return {};
  }
  json j;
  try {
    j = json::parse(ReadTextFile(file));
  } catch (const json::exception& e) {
    throw InputError(file.string() + ": not a search state (" + e.what() + ")");
  }
  const json want = Settings(space, o);
  if (j.value("settings", json()) != want) {
    throw InputError(file.string() + ": this folder holds a search with other settings (" + j.value("settings", json()).dump() +
                     "; asked for " + want.dump() +
                     "): give another --out, or the same space, sampler, seed, budget, round size and tracking flags");
  }
  State s;
  s.rounds_done = j.at("rounds_done").get<int>();
  s.sampler_state = j.at("sampler_state").get<std::string>();
  s.finished = j.at("finished").get<bool>();
  return s;
}

void SaveState(const SearchSpace& space, const SearchOptions& o, const State& s) {
  const json j = {{"settings", Settings(space, o)},
                  {"rounds_done", s.rounds_done},
                  {"sampler_state", s.sampler_state},
                  {"finished", s.finished}};
  fs::create_directories(o.out);
  WriteFileAtomically(o.out / "search.json", j.dump(1) + "\n");
}

std::unique_ptr<Sampler> SamplerAt(const SearchSpace& space, const SearchOptions& o, const State& s) {
  std::unique_ptr<Sampler> sampler = MakeSampler(o.sampler, ContextOf(space, o));
  if (!s.sampler_state.empty()) {
    try {
      sampler->LoadState(s.sampler_state);
    } catch (const std::exception& error) {
      throw InputError((o.out / "search.json").string() + ": sampler_state is not a " + o.sampler + " state (" + error.what() +
                       ")");
    }
  }
  return sampler;
}

int RoundCount(const SearchOptions& o) { return (o.budget + o.round_size - 1) / o.round_size; }
int RoundLength(const SearchOptions& o, int round) { return std::min(o.round_size, o.budget - round * o.round_size); }

void Log(const SearchOptions& o, const std::string& line) {
  if (o.log) o.log(line);
}

std::string Margin(double m) {
  if (std::isnan(m)) return "n/a";
  char text[32];
  std::snprintf(text, sizeof(text), "%+.3f", m);
  return text;
}

RunRecord RunPoint(const SearchSpace& space, const SearchOptions& o, const Point& u, int index, int round) {
  harness::Scenario scenario = ScenarioOf(space, o, u);
  RunRecord record = EvaluateScenario(space, scenario);
  record.index = index;
  record.round = round;
  record.u = u;
  for (size_t k = 0; k < space.parameters.size(); ++k) record.values.push_back(space.parameters[k].TextAt(u[k]));
  std::string values;
  for (size_t k = 0; k < space.parameters.size(); ++k) values += " " + space.parameters[k].key + "=" + record.values[k];
  std::string line = "run " + std::to_string(index) + "/" + std::to_string(o.budget) + " (round " + std::to_string(round) +
                     "):" + values + " -> " + NamesOf(record.verdict).Name(record.verdict) + ", margin " +
                     Margin(record.robustness);
  if (record.verdict == RunVerdict::kFail) line += ", " + record.failure.Text();
  if (record.verdict == RunVerdict::kPremise) line += ", premise slack " + Margin(record.premise_slack);
  char seconds[32];
  std::snprintf(seconds, sizeof(seconds), " (%.1f s)", record.seconds);
  Log(o, line + seconds);
  return record;
}

std::vector<RunRecord> ReadRound(const SearchOptions& o, int round, const std::vector<Point>& points, bool require_all) {
  std::vector<RunRecord> records;
  std::vector<int> missing;
  for (size_t k = 0; k < points.size(); ++k) {
    const int index = round * o.round_size + static_cast<int>(k) + 1;
    const fs::path file = RunFile(o.out, index);
    std::error_code error;
    if (!fs::exists(file, error)) {
      missing.push_back(index);
      continue;
    }
    RunRecord r = RecordFromJson(ReadTextFile(file), file.string());
    if (r.index != index || r.u != points[k]) {
      throw InputError(file.string() + ": run " + std::to_string(r.index) +
                       " is not the point this search draws there (another search's run?)");
    }
    records.push_back(std::move(r));
  }
  if (require_all && !missing.empty()) {
    std::string list;
    for (int index : missing) list += (list.empty() ? "" : ", ") + std::to_string(index);
    throw InputError(o.out.string() + ": round " + std::to_string(round + 1) + " is not complete: runs " + list +
                     " are missing (a shard that did not finish: run it again with its --shard)");
  }
  return records;
}

std::vector<RunRecord> ReadAllRuns(const SearchSpace& space, const SearchOptions& o) {
  std::vector<RunRecord> records;
  State replay;  // draw every round again from a fresh sampler, learning as the search did
  std::unique_ptr<Sampler> sampler = SamplerAt(space, o, replay);
  for (int round = 0; round < RoundCount(o); ++round) {
    const std::vector<Point> points = sampler->Draw(RoundLength(o, round));
    std::vector<RunRecord> runs = ReadRound(o, round, points, true);
    std::vector<double> ranking;
    for (const RunRecord& r : runs) ranking.push_back(r.ranking);
    sampler->Learn(points, ranking);
    for (RunRecord& r : runs) records.push_back(std::move(r));
  }
  return records;
}

// Writes one failure as a standalone scenario file with its fingerprints and a header.
void WriteFailureFile(const fs::path& path, harness::Scenario scenario, const RunRecord& record, const std::string& header) {
  scenario.replay.ground_truth_hash = record.ground_truth_hash;
  scenario.replay.tracks_hash = record.tracks_hash;
  WriteFileAtomically(path, header + harness::FormatScenarioYaml(scenario));
}

// Runs a written failure file again: does it reproduce its fingerprints and fail the same way?
bool Replays(const SearchSpace& space, const fs::path& path, const FailureSignature& signature, RunRecord* run) {
  const harness::Scenario scenario = harness::ReadScenarioFile(path);
  const harness::RunResult result = harness::RunInMemory(scenario, {});
  *run = Assess(space, scenario, result);
  return !result.replay_differs && run->verdict == RunVerdict::kFail && run->failure.SameAs(signature);
}

// Writes the results of a search whose rounds are all merged (records: all its runs).
void Finish(const SearchSpace& space, const SearchOptions& o, const std::vector<RunRecord>& records, State* state) {
  WriteFileAtomically(o.out / "results.csv", FormatResultsCsv(space, records));
  WriteFileAtomically(o.out / "timings.csv", FormatTimingsCsv(records));
  fs::create_directories(o.out / "failures");
  std::vector<FailureFile> failures;
  for (const RunRecord& r : records) {
    if (r.verdict != RunVerdict::kFail || !o.failure_files) continue;
    FailureFile f;
    f.index = r.index;
    f.signature = r.failure;
    f.robustness = r.robustness;
    const std::string name = space.name + "-run" + RunName(r.index);
    f.file = "failures/" + name + ".yaml";
    f.shrunk_file = "failures/" + name + "-shrunk.yaml";
    harness::Scenario scenario = ScenarioOf(space, o, r.u);
    scenario.name = name;
    std::string header = "# tgrsim search " + space.file.filename().string() + ", run " + std::to_string(r.index) + " (sampler " +
                         o.sampler + ", seed " + std::to_string(o.seed) + "): FAILED " + r.failure.Text() + ", margin " +
                         Margin(r.robustness) + "\n# parameters:";
    for (size_t k = 0; k < space.parameters.size(); ++k) header += " " + space.parameters[k].key + "=" + r.values[k];
    header += "\n# replay: tgrsim run " + f.file + " (exits 1; 5 if the ground truth or tracks differ from replay:)\n";
    WriteFailureFile(o.out / f.file, scenario, r, header);
    RunRecord replay;
    f.replayed = Replays(space, o.out / f.file, r.failure, &replay);
    f.frames = r.frames;
    f.actors = ActorCount(scenario);
    Log(o, "failure " + f.file + ": replay " + (f.replayed ? "reproduced" : "DIFFERS"));

    ShrinkOutcome shrunk =
        Shrink(space, scenario, r, o.shrink_steps, [&](const harness::Scenario& s) { return EvaluateScenario(space, s); });
    shrunk.scenario.name = name + "-shrunk";
    f.shrink_steps = shrunk.steps;
    f.shrink_runs = shrunk.runs;
    f.shrunk_frames = shrunk.record.frames;
    f.shrunk_actors = ActorCount(shrunk.scenario);
    std::string steps;
    for (const std::string& step : shrunk.steps) steps += (steps.empty() ? "" : "; ") + step;
    const std::string shrunk_header = "# shrunk from " + name + ".yaml in " + std::to_string(shrunk.runs) +
                                      " runs: " + (steps.empty() ? std::string("no move kept the failure") : steps) +
                                      "\n# FAILED " + shrunk.record.failure.Text() + ", margin " +
                                      Margin(shrunk.record.robustness) + "\n# replay: tgrsim run " + f.shrunk_file + "\n";
    WriteFailureFile(o.out / f.shrunk_file, shrunk.scenario, shrunk.record, shrunk_header);
    // not shrunk: the same scenario as the original, replayed above
    f.shrunk_replayed = steps.empty() ? f.replayed : Replays(space, o.out / f.shrunk_file, r.failure, &replay);
    Log(o, "failure " + f.shrunk_file + ": " + (steps.empty() ? "not shrunk" : steps) + "; replay " +
               (f.shrunk_replayed ? "reproduced" : "DIFFERS"));
    failures.push_back(f);
  }
  WriteFileAtomically(o.out / "failures.csv", FormatFailuresCsv(failures));
  WriteSearchReport(space, {o.sampler, o.seed, o.budget, o.adjust_text}, records, failures, o.out);
  state->finished = true;
  SaveState(space, o, *state);
}

}  // namespace

void SearchOptions::ValidateOrThrow() const {
  if (out.empty()) throw InputError("search: --out is required");
  MakeSampler(sampler, {});
  if (budget < 1 || budget > 1000000) throw InputError("search: --budget must lie in 1..1000000, got " + std::to_string(budget));
  if (round_size < 1) throw InputError("search: --round-size must be at least 1, got " + std::to_string(round_size));
  if (!(elite_share > 0.0 && elite_share <= 1.0)) {
    throw InputError("search: --elite-share must lie in (0, 1], got " + ShortestText(elite_share));
  }
  if (shrink_steps < 0) throw InputError("search: --shrink-steps must be >= 0, got " + std::to_string(shrink_steps));
  if (shards < 1 || shard < 0 || shard > shards) {
    throw InputError("search: --shard must be i/N with 1 <= i <= N, got " + std::to_string(shard) + "/" + std::to_string(shards));
  }
  if (merge && shard != 0) throw InputError("search: --merge runs no shard: give it without --shard");
}

harness::Scenario ScenarioOf(const SearchSpace& space, const SearchOptions& options, const Point& u) {
  harness::Scenario scenario = space.ScenarioAt(u);
  if (options.adjust) options.adjust(scenario);
  scenario.ValidateOrThrow();
  return scenario;
}

int CountDistinctFailures(const SearchSpace& space, const std::vector<RunRecord>& records) {
  std::set<std::tuple<std::string, std::string, std::vector<int>, std::vector<int>>> cells;
  for (const RunRecord& r : records) {
    if (r.verdict != RunVerdict::kFail) continue;
    std::vector<int> cell;
    for (size_t k = 0; k < space.parameters.size(); ++k) cell.push_back(space.parameters[k].BinOf(r.u[k], kCellBins));
    cells.insert({r.failure.criterion, r.failure.event, r.failure.people, cell});
  }
  return static_cast<int>(cells.size());
}

SearchStatus RunSearch(const SearchSpace& space, const SearchOptions& o) {
  o.ValidateOrThrow();
  // every point's scenario can be made: checked before anything is written (ScenarioOf throws)
  ScenarioOf(space, o, Point(space.parameters.size(), 0.5));
  State state = LoadState(space, o);
  SearchStatus status;
  status.rounds = RoundCount(o);
  while (state.rounds_done < status.rounds && !state.finished) {
    const int round = state.rounds_done;
    std::unique_ptr<Sampler> sampler = SamplerAt(space, o, state);
    const std::vector<Point> points = sampler->Draw(RoundLength(o, round));
    if (!o.merge) {
      fs::create_directories(o.out / "runs");
      for (size_t k = 0; k < points.size(); ++k) {
        if (o.shard != 0 && static_cast<int>(k % static_cast<size_t>(o.shards)) != o.shard - 1) continue;
        const int index = round * o.round_size + static_cast<int>(k) + 1;
        std::error_code error;
        if (fs::exists(RunFile(o.out, index), error)) continue;  // done before a kill, or by this shard earlier
        const RunRecord record = RunPoint(space, o, points[k], index, round + 1);
        WriteFileAtomically(RunFile(o.out, index), RecordToJson(record));
      }
      if (o.shard != 0) break;  // a shard runs its part of one round; --merge moves on
    }
    const std::vector<RunRecord> runs = ReadRound(o, round, points, true);
    std::vector<double> ranking;
    for (const RunRecord& r : runs) ranking.push_back(r.ranking);
    sampler->Learn(points, ranking);
    state.sampler_state = sampler->SaveState();
    state.rounds_done = round + 1;
    SaveState(space, o, state);
    int failed = 0;
    for (const RunRecord& r : runs) failed += r.verdict == RunVerdict::kFail ? 1 : 0;
    Log(o, "round " + std::to_string(round + 1) + " of " + std::to_string(status.rounds) + " merged: " + std::to_string(failed) +
               " of " + std::to_string(runs.size()) + " failed");
    if (o.merge) break;  // one round per merge (Slurm: an array per round, then its merge)
  }
  status.rounds_done = state.rounds_done;
  if (state.rounds_done == status.rounds) {
    const std::vector<RunRecord> records = ReadAllRuns(space, o);
    if (!state.finished && o.shard == 0) Finish(space, o, records, &state);
    status.runs_done = static_cast<int>(records.size());
    for (const RunRecord& r : records) status.failures += r.verdict == RunVerdict::kFail ? 1 : 0;
    status.distinct_failures = CountDistinctFailures(space, records);
  }
  status.finished = state.finished;
  return status;
}

}  // namespace tgrsim::search
