#pragma once

// The table of tgrsim's subcommands: which program runs each and its one line of help. The
// `tgrsim` front reads it to print help and start the program; each program's subcommand takes its
// help line from here, so both say the same.

#include <string_view>

namespace tgrsim::apps {

// One subcommand.
struct CommandInfo {
  std::string_view name;     // what users type: tgrsim NAME ...
  std::string_view program;  // the executable beside `tgrsim` that runs it
  std::string_view summary;  // one line of help
};

// Programs: tgrsim-eval needs no OpenCV, tgrsim-track no MuJoCo, Mesa or video I/O; only
// tgrsim-sim loads the simulator and renderer.
inline constexpr CommandInfo kCommands[] = {
    {"eval", "tgrsim-eval", "Score MOTChallenge tracker output with HOTA, CLEAR, Identity and TGRHOTA, as TrackEval does"},
    {"track", "tgrsim-track", "Track a sequence folder with TGRMPT or a baseline"},
    {"draw", "tgrsim-track", "Draw one frame of a sequence with its ground-truth (and tracker) boxes"},
    {"reid-eval", "tgrsim-track", "Re-identification figures of an embedder on reid-data's test split"},
    {"det-eval", "tgrsim-track",
     "COCO AP50 and AP50:95 per class, recall by visibility and box height, of a detector on det-data's test split"},
    {"run", "tgrsim-sim",
     "Run a scenario: generate the sequence, track it, score it, judge its pass criteria, write a report "
     "(exit 0: passed, 1: a criterion failed, 2: bad input)"},
    {"generate", "tgrsim-sim", "Generate one synthetic tour sequence (MOTChallenge / TGRDB layout)"},
    {"dataset", "tgrsim-sim", "Generate a TGRDB-like dataset: groups x 5 rounds, train/test split"},
    {"reid-data", "tgrsim-sim",
     "Re-identification crops of a TGRDB-like dataset (Market-1501 layout, wb/ and hs/), from the simulated detector's boxes"},
    {"det-data", "tgrsim-sim",
     "Detector training frames of a TGRDB-like dataset in COCO json: whole-body and head-shoulder boxes, "
     "visibility and truncation kept"},
    {"experiment", "tgrsim-sim",
     "The paper's tables (II-V, Fig. 4) on a synthetic TGRDB test split: render once, embed once, every tracker variant "
     "on the cache (exit 1: an ordering fails)"},
    {"search", "tgrsim-sim",
     "Falsification: sample a scenario space, climb toward failures by their margins, keep each failure as a scenario "
     "file (and a shrunk one)"},
    {"render", "tgrsim-sim", "Render fisheye RGB, range and instance images of a MuJoCo scene"},
    {"scene", "tgrsim-sim",
     "Export a scenario's tour world as one standalone MJCF file with a keyframe every S seconds (for MuJoCo's viewer)"},
};

// The help line of a subcommand (empty for an unknown name).
constexpr std::string_view CommandSummary(std::string_view name) {
  for (const CommandInfo& c : kCommands) {
    if (c.name == name) return c.summary;
  }
  return {};
}

}  // namespace tgrsim::apps
