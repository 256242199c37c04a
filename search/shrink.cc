#include "search/shrink.h"

#include <algorithm>
#include <cmath>
#include <optional>

#include "common/input_error.h"
#include "sim/script.h"

namespace tgrsim::search {
namespace {

// The people an action names (actor, the one it goes with, the one it follows).
std::vector<int> PeopleOf(const sim::ScriptedAction& a) { return {a.person, a.with, a.after_person}; }

// "script.actions[3].start_s" with actions renumbered (old index -> new, -1: dropped); nullopt when dropped.
std::optional<std::string> RenumberedKey(const std::string& key, const std::vector<int>& kept) {
  const std::string prefix = "script.actions[";
  if (key.rfind(prefix, 0) != 0) return key;
  const size_t close = key.find(']', prefix.size());
  const int old_index = std::stoi(key.substr(prefix.size(), close - prefix.size()));
  if (old_index >= static_cast<int>(kept.size()) || kept[static_cast<size_t>(old_index)] < 0) return std::nullopt;
  return prefix + std::to_string(kept[static_cast<size_t>(old_index)]) + key.substr(close);
}

}  // namespace

int ActorCount(const harness::Scenario& scenario) {
  return scenario.world.group_size + static_cast<int>(scenario.world.script.strangers.size());
}

ShrinkOutcome Shrink(const SearchSpace& space, const harness::Scenario& failing, const RunRecord& failure, int max_runs,
                     const std::function<RunRecord(const harness::Scenario&)>& evaluate) {
  ShrinkOutcome out{failing, failure, {}, 0};
  const double fps = failing.world.frame_rate_hz;
  std::vector<int> kept(failing.world.script.actions.size());
  for (size_t k = 0; k < kept.size(); ++k) kept[k] = static_cast<int>(k);

  // Runs a candidate; keeps it when it fails the same way and is no bigger.
  auto attempt = [&](harness::Scenario candidate, const std::string& step) {
    if (out.runs >= max_runs) return false;
    try {
      candidate.ValidateOrThrow();
    } catch (const InputError&) {
      return false;  // a move that makes no valid scenario is not tried
    }
    ++out.runs;
    const RunRecord record = evaluate(candidate);
    const bool same = record.verdict == RunVerdict::kFail && record.failure.SameAs(failure.failure) &&
                      record.frames <= out.record.frames && ActorCount(candidate) <= ActorCount(out.scenario);
    if (!same) return false;
    out.scenario = std::move(candidate);
    out.record = record;
    out.steps.push_back(step);
    return true;
  };

  // 1. the tour ends a second after the failing window
  if (failure.failure.last_frame > 0) {
    const double end_s = std::ceil((failure.failure.last_frame / fps + 1.0) * 2.0) / 2.0;
    const double length_s = out.record.frames / fps;
    if (end_s < length_s - 0.5 / fps) {
      harness::Scenario candidate = out.scenario;
      candidate.duration_s = end_s;
      attempt(candidate, "duration_s " + ShortestText(out.scenario.duration_s) + " -> " + ShortestText(end_s));
    }
  }
  // 2. only the actions the failing event needs: its own, and those it waits for (after_person's)
  {
    const auto& actions = out.scenario.world.script.actions;
    std::vector<bool> keep(actions.size(), false);
    bool any_dropped = false;
    for (size_t k = 0; k < actions.size(); ++k) {
      keep[k] = failure.failure.event.empty() ? !actions[k].event.empty() : actions[k].event == failure.failure.event;
    }
    for (size_t k = 0; k < actions.size(); ++k) any_dropped = any_dropped || !keep[k];
    if (any_dropped && std::find(keep.begin(), keep.end(), true) != keep.end()) {
      harness::Scenario candidate = out.scenario;
      candidate.world.script.actions.clear();
      std::vector<int> renumber(actions.size(), -1);
      for (size_t k = 0; k < actions.size(); ++k) {
        if (!keep[k]) continue;
        renumber[k] = static_cast<int>(candidate.world.script.actions.size());
        candidate.world.script.actions.push_back(actions[k]);
      }
      const size_t before = actions.size();
      if (attempt(candidate,
                  "actions " + std::to_string(before) + " -> " + std::to_string(candidate.world.script.actions.size()))) {
        kept = renumber;
      }
    }
  }
  // 3. fewer people: the sixth member when nobody names them, trailing strangers nobody names
  {
    int highest = std::max(out.scenario.head.Vip(), 1);
    int highest_stranger = 0;
    auto named = [&](int id) {
      if (id > sim::kStrangerIdBase)
        highest_stranger = std::max(highest_stranger, id - sim::kStrangerIdBase);
      else
        highest = std::max(highest, id);
    };
    for (const sim::ScriptedAction& a : out.scenario.world.script.actions) {
      for (int id : PeopleOf(a)) named(id);
    }
    for (int id : failure.failure.people) named(id);
    harness::Scenario candidate = out.scenario;
    if (candidate.world.group_size > 5 && highest <= 5) candidate.world.group_size = 5;
    if (static_cast<int>(candidate.world.script.strangers.size()) > highest_stranger) {
      candidate.world.script.strangers.resize(static_cast<size_t>(highest_stranger));
    }
    if (ActorCount(candidate) < ActorCount(out.scenario)) {
      attempt(candidate, "actors " + std::to_string(ActorCount(out.scenario)) + " -> " + std::to_string(ActorCount(candidate)));
    }
  }
  // 4. each parameter halfway back toward the base, while the budget lasts and a move holds
  const YAML::Node base_spelled = YAML::Load(harness::FormatScenarioYaml(space.base_scenario));
  bool moved = true;
  while (moved && out.runs < max_runs) {
    moved = false;
    for (const Parameter& p : space.parameters) {
      const std::optional<std::string> key = RenumberedKey(p.key, kept);
      if (!key) continue;
      const YAML::Node tree = YAML::Load(harness::FormatScenarioYaml(out.scenario));
      const YAML::Node current = FindKeyPath(tree, *key);
      const YAML::Node base = FindKeyPath(base_spelled, p.key);
      if (!current.IsDefined() || !base.IsDefined()) continue;
      YAML::Node target;
      std::string step;
      if (p.kind == Parameter::Kind::kChoice || !current.IsScalar() || !base.IsScalar()) {
        if (YAML::Dump(current) == YAML::Dump(base)) continue;
        target = YAML::Clone(base);
        step = *key + " " + YAML::Dump(current) + " -> " + YAML::Dump(base);
      } else {
        double now = 0.0;
        double home = 0.0;
        try {
          now = current.as<double>();
          home = base.as<double>();
        } catch (const YAML::Exception&) {
          continue;
        }
        double next = p.Rounded(now + (home - now) / 2.0);
        if (p.kind == Parameter::Kind::kInteger)
          next = home > now ? std::floor(now + (home - now) / 2.0) : std::ceil(now + (home - now) / 2.0);
        if (p.kind == Parameter::Kind::kInteger && next == now) next = home;
        if (std::abs(next - now) < 1e-9 * std::max(1.0, std::abs(now))) continue;
        const std::string text =
            p.kind == Parameter::Kind::kInteger ? std::to_string(static_cast<long long>(next)) : ShortestText(next);
        target = YAML::Node(text);
        step = *key + " " + ShortestText(now) + " -> " + text;
      }
      YAML::Node edited = YAML::Clone(tree);
      SetKeyPath(edited, *key, target);
      harness::Scenario candidate;
      try {
        YAML::Emitter emitter;
        emitter << edited;
        candidate = harness::ParseScenarioYaml(emitter.c_str(), "a shrunk scenario");
      } catch (const InputError&) {
        continue;
      }
      candidate.world.script.file = out.scenario.world.script.file;
      if (attempt(candidate, step)) moved = true;
      if (out.runs >= max_runs) break;
    }
  }
  return out;
}

}  // namespace tgrsim::search
