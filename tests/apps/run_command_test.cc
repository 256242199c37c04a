// Runs `tgrsim run` as users do on a tiny scenario: the verdict is the exit code, the report is a
// folder whose TrackEval layout `tgrsim eval` re-scores to the same figures; external trackers
// (an output file, a command) plug in; bad input leaves no report.
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>

#include "tests/apps/cli_test_support.h"

namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using tgrsim::testing::Slurp;

class RunCommandTest : public ::testing::Test {
 protected:
  void SetUp() override {
    // ctest runs each case in its own process, possibly at the same time: one folder per process
    root_ = fs::temp_directory_path() / ("tgrsim_run_cli_" + std::to_string(getpid()));
    fs::remove_all(root_);
    fs::create_directories(root_);
  }
  void TearDown() override { fs::remove_all(root_); }

  // A 4-second round at 256 x 256 with the given pass criteria (YAML list lines).
  fs::path Scenario(const std::string& name, const std::string& pass) const {
    const fs::path path = root_ / (name + ".yaml");
    std::ofstream(path) << "name: " << name << "\nseed: 3\nduration_s: 4\ngroup: {seed: 2, size: 5}\n"
                        << "camera: {width_px: 256, height_px: 256}\nrenderer: {face_size_px: 128}\n"
                        << "pass:\n"
                        << pass;
    return path;
  }

  int Run(const std::string& args, std::string* err) const { return tgrsim::testing::RunTgrsim(args, root_, err); }

  static nlohmann::json Json(const fs::path& path) { return nlohmann::json::parse(Slurp(path)); }

  fs::path root_;
};

TEST_F(RunCommandTest, APassingRunWritesAReportThatTrackEvalsLayoutRescoresTheSame) {
  std::string err;
  const fs::path report = root_ / "report";
  ASSERT_EQ(Run("run " + Scenario("tiny", "  - HOTA >= 0.2\n  - IDSW <= 1000\n").string() + " --out " + report.string(), &err), 0)
      << err;
  for (const char* file : {"metrics.json", "summary.txt", "events.csv", "id_timeline.png", "overlay.mp4", "scenario.yaml",
                           "gt/seqmaps/TGRSIM-test.txt", "gt/TGRSIM-test/tiny/gt/gt.txt", "gt/TGRSIM-test/tiny/gt/gt_hs.txt",
                           "gt/TGRSIM-test/tiny/seqinfo.ini", "trackers/TGRSIM-test/tgrmpt/data/tiny.txt"}) {
    EXPECT_TRUE(fs::exists(report / file)) << file;
  }
  EXPECT_THAT(Slurp(root_ / "out.txt"), HasSubstr("tiny: PASSED"));
  const nlohmann::json metrics = Json(report / "metrics.json");
  EXPECT_TRUE(metrics["passed"].get<bool>());
  EXPECT_EQ(metrics["frames"].get<int>(), 100);
  ASSERT_EQ(metrics["criteria"].size(), 2u);
  EXPECT_EQ(metrics["criteria"][0]["criterion"], "HOTA >= 0.2");
  // an independent re-score of the report's files through TrackEval's layout
  ASSERT_EQ(Run("eval --gt-folder " + (report / "gt").string() + " --trackers-folder " + (report / "trackers").string() +
                    " --benchmark TGRSIM --split test --json " + (root_ / "rescore.json").string(),
                &err),
            0)
      << err;
  const nlohmann::json rescore = Json(root_ / "rescore.json");
  for (const char* field : {"HOTA", "MOTA", "IDF1", "IDSW", "TGR_HOTA"}) {
    EXPECT_EQ(rescore["tgrmpt"]["tiny"][field].get<double>(), metrics["metrics"][field].get<double>()) << field;
  }
  EXPECT_EQ(metrics["metrics"]["EVENT_IDSW"].get<double>(), metrics["metrics"]["IDSW"].get<double>());
  // the id events again, from the files (the one-sequence form of eval)
  ASSERT_EQ(Run("eval --gt " + (report / "gt/TGRSIM-test/tiny/gt/gt.txt").string() + " --pred " +
                    (report / "trackers/TGRSIM-test/tgrmpt/data/tiny.txt").string() + " --events --json " +
                    (root_ / "events.json").string(),
                &err),
            0)
      << err;
  const nlohmann::json events = Json(root_ / "events.json")["events"];
  for (const char* field : {"REAPPEARANCES", "LOST_TRACKS", "EVENT_IDSW", "ENTRY_EXIT_IDSW", "SETTLED_IDSW"}) {
    EXPECT_EQ(events[field].get<double>(), metrics["metrics"][field].get<double>()) << field;
  }
  EXPECT_THAT(Slurp(root_ / "out.txt"), HasSubstr("Id events: REAPPEARANCES"));
  // without seqinfo.ini beside the files: the sequence ends at their last frame, 25 fps
  fs::create_directories(root_ / "loose");
  fs::copy_file(report / "gt/TGRSIM-test/tiny/gt/gt.txt", root_ / "loose" / "gt.txt");
  fs::copy_file(report / "trackers/TGRSIM-test/tgrmpt/data/tiny.txt", root_ / "loose" / "tiny.txt");
  ASSERT_EQ(Run("eval --gt " + (root_ / "loose" / "gt.txt").string() + " --pred " + (root_ / "loose" / "tiny.txt").string() +
                    " --events --json " + (root_ / "loose.json").string(),
                &err),
            0)
      << err;
  EXPECT_EQ(Json(root_ / "loose.json")["events"]["EVENT_IDSW"].get<double>(), metrics["metrics"]["EVENT_IDSW"].get<double>());
  const cv::Mat timeline = cv::imread((report / "id_timeline.png").string());
  EXPECT_GT(timeline.rows, 5 * 26);  // a row per person at least
  EXPECT_THAT(Slurp(report / "events.csv"), HasSubstr("frame,time_s,phase,event,gt_id"));
}

TEST_F(RunCommandTest, AFailingCriterionExitsWithOneAndStillReports) {
  std::string err;
  const fs::path report = root_ / "report";
  EXPECT_EQ(Run("run " + Scenario("strict", "  - HOTA >= 0.999\n").string() + " --out " + report.string() + " --no-video", &err),
            1)
      << err;
  const nlohmann::json metrics = Json(report / "metrics.json");
  EXPECT_FALSE(metrics["passed"].get<bool>());
  EXPECT_FALSE(metrics["criteria"][0]["passed"].get<bool>());
  EXPECT_FALSE(fs::exists(report / "overlay.mp4"));
  EXPECT_THAT(Slurp(root_ / "out.txt"), HasSubstr("FAIL  HOTA >= 0.999"));
}

// The same detections through the external-command protocol give the built-in SORT's tracks.
TEST_F(RunCommandTest, ExternalTrackersPlugInByOutputFileAndByCommand) {
  std::string err;
  const fs::path scenario = Scenario("ext", "  - HOTA >= 0.05\n");
  ASSERT_EQ(Run("run " + scenario.string() + " --out " + (root_ / "builtin").string() + " --tracker sort --no-video", &err), 0)
      << err;
  const fs::path sort_tracks = root_ / "builtin" / "trackers" / "TGRSIM-test" / "sort" / "data" / "ext.txt";
  ASSERT_EQ(Run("run " + scenario.string() + " --out " + (root_ / "file").string() + " --tracker-output " + sort_tracks.string() +
                    " --no-video",
                &err),
            0)
      << err;
  const std::string example = std::string(TGRSIM_EXAMPLES_DIR) + "/trackers/sort_tracker.sh";
  setenv("TGRSIM", TGRSIM_BINARY, 1);  // the example calls tgrsim by this name
  ASSERT_EQ(Run("run " + scenario.string() + " --out " + (root_ / "command").string() + " --tracker-command " + example, &err), 0)
      << err;
  const double builtin = Json(root_ / "builtin" / "metrics.json")["metrics"]["HOTA"].get<double>();
  EXPECT_EQ(Json(root_ / "file" / "metrics.json")["metrics"]["HOTA"].get<double>(), builtin);
  EXPECT_EQ(Json(root_ / "command" / "metrics.json")["metrics"]["HOTA"].get<double>(), builtin);
  EXPECT_EQ(Slurp(root_ / "command" / "trackers" / "TGRSIM-test" / "external" / "data" / "ext.txt"), Slurp(sort_tracks));
  EXPECT_TRUE(fs::exists(root_ / "command" / "overlay.mp4"));
  EXPECT_FALSE(fs::exists(root_ / "command" / "tracker_input"));
}

TEST_F(RunCommandTest, BadInputExitsWithTwoAndLeavesNoReport) {
  std::string err;
  const fs::path report = root_ / "report";
  const fs::path good = Scenario("bad", "  - HOTA >= 0.05\n");
  // the cases that generate before they fail do so for 1 s of the tour (enough to reach the failure)
  EXPECT_EQ(Run("run " + Scenario("typo", "  - HOTTA >= 0.5\n").string() + " --out " + report.string(), &err), 2);
  EXPECT_THAT(err, HasSubstr("typo.yaml:8: pass[0]: criterion 'HOTTA >= 0.5': unknown metric 'HOTTA'"));
  EXPECT_EQ(Run("run " + Scenario("op", "  - HOTA => 0.5\n").string() + " --out " + report.string(), &err), 2);
  EXPECT_THAT(err, HasSubstr("op.yaml:8: pass[0]: criterion 'HOTA => 0.5'"));
  // a script: an action that starts while another of its person still runs, found during the run
  const fs::path busy = root_ / "busy.yaml";
  std::ofstream(busy) << "name: busy\nseed: 3\nduration_s: 3\ngroup: {seed: 2, size: 5}\n"
                      << "camera: {width_px: 128, height_px: 128}\nrenderer: {face_size_px: 64}\nscript:\n  actions:\n"
                      << "    - {do: hold, person: 2, start_s: 0.2, for_s: 2}\n"
                      << "    - {do: hold, person: 2, after_phase: greeting, offset_s: 0.5, for_s: 1}\n";
  EXPECT_EQ(Run("run " + busy.string() + " --out " + report.string() + " --no-video", &err), 2);
  EXPECT_THAT(err, HasSubstr("busy.yaml:10: script action hold (line 10) starts at 0.56 s"));
  EXPECT_THAT(err, HasSubstr("while script action hold (line 9) of person 2 still runs"));
  EXPECT_FALSE(fs::exists(report));
  EXPECT_EQ(Run("run " + Scenario("noevent", "  - \"event nope: ids_kept\"\n").string() + " --out " + report.string(), &err), 2);
  EXPECT_THAT(err, HasSubstr("noevent.yaml:8: pass[0]: criterion 'event nope: ids_kept' names an unknown event 'nope'"));
  EXPECT_EQ(
      Run("run " + good.string() + " --out " + report.string() + " --tracker-output " + (root_ / "none.txt").string(), &err), 2);
  EXPECT_THAT(err, HasSubstr("none.txt: no such tracker output file"));
  EXPECT_EQ(Run("run " + good.string() + " --out " + report.string() + " --detections files", &err), 2);
  EXPECT_THAT(err, HasSubstr("reads a sequence's files; a generated tour has none"));
  EXPECT_EQ(Run("run " + good.string() + " --out " + report.string() + " --boxes feet", &err), 2);
  EXPECT_THAT(err, HasSubstr("--boxes must be wb or hs, got 'feet'"));
  EXPECT_EQ(Run("run " + good.string() + " --out " + report.string() + " --boxes hs", &err), 2);
  EXPECT_THAT(err, HasSubstr("tracker.boxes hs: a scenario's criteria score whole-body tracks"));
  std::ofstream(root_ / "garbage.txt") << "1,1,10,10,20,40,1,-1,-1,-1\n2,1,ten,10,20,40,1,-1,-1,-1\n";
  EXPECT_EQ(Run("run " + good.string() + " --out " + report.string() + " --no-video --duration 1 --tracker-output " +
                    (root_ / "garbage.txt").string(),
                &err),
            2);
  EXPECT_THAT(err, HasSubstr("garbage.txt:2:"));
  EXPECT_EQ(Run("run " + good.string() + " --out " + report.string() + " --no-video --duration 1 --tracker-command false", &err),
            2);
  EXPECT_THAT(err, HasSubstr("tracker command 'false' exited with status 1"));
  std::ofstream(root_ / "writes_garbage.sh") << "#!/bin/sh\necho 'frame id x' > \"$2\"\n";
  fs::permissions(root_ / "writes_garbage.sh", fs::perms::owner_all);
  EXPECT_EQ(Run("run " + good.string() + " --out " + report.string() + " --no-video --duration 1 --tracker-command " +
                    (root_ / "writes_garbage.sh").string(),
                &err),
            2);
  EXPECT_THAT(err, HasSubstr("bad.txt:1:"));
  std::ofstream(root_ / "crashes.sh") << "#!/bin/sh\nkill -SEGV $$\n";
  fs::permissions(root_ / "crashes.sh", fs::perms::owner_all);
  EXPECT_EQ(Run("run " + good.string() + " --out " + report.string() + " --no-video --duration 1 --tracker-command " +
                    (root_ / "crashes.sh").string(),
                &err),
            2);
  EXPECT_THAT(err, HasSubstr("tracker command"));
  EXPECT_FALSE(fs::exists(report));
  for (const auto& entry : fs::directory_iterator(root_))
    EXPECT_THAT(entry.path().filename().string(), ::testing::Not(HasSubstr("report")));
}

}  // namespace

namespace {

// A scripted 6-second round (a hide behind a pillar ahead, a stranger walking through) at 256 px.
fs::path ScriptedRunScenario(const fs::path& root) {
  const fs::path path = root / "scripted.yaml";
  std::ofstream(path) << "name: scripted\nseed: 4\nduration_s: 6\ngroup: {seed: 3, size: 5}\n"
                      << "camera: {width_px: 256, height_px: 256}\nrenderer: {face_size_px: 128}\n"
                      << "tour: {greeting_s: 60}\ncrowd: {greet_distance_m: 2.3}\n"
                      << "hall:\n  pillars: [{position: [6.5, 7.5], radius_m: 0.4}, {position: [10.5, 10]}]\n"
                      << "script:\n  strangers: [{start: [7.5, 13.5], outfit: group}]\n  actions:\n"
                      << "    - {do: hide_behind, person: 3, place: pillar 1, start_s: 1, for_s: 2, event: hide_p3}\n"
                      << "    - {do: walk_to, person: 101, point: [7.5, 9.5], start_s: 1, event: stranger_in}\n"
                      << "pass:\n  - \"event hide_p3: ids_kept\"\n  - \"event stranger_in: no_group_id\"\n";
  return path;
}

TEST_F(RunCommandTest, AScriptedRunIsByteIdenticalTwiceAndReportsItsEvents) {
  std::string err;
  const fs::path scenario = ScriptedRunScenario(root_);
  for (const char* name : {"a", "b"}) {
    const int code = Run("run " + scenario.string() + " --no-video --out " + (root_ / name).string(), &err);
    // a short run may leave a criterion inconclusive (exit 4); it never fails on bad input
    ASSERT_TRUE(code == 0 || code == 1 || code == 4) << code << err;
  }
  for (const char* file : {"trackers/TGRSIM-test/tgrmpt/data/scripted.txt", "gt/TGRSIM-test/scripted/gt/gt.txt",
                           "gt/TGRSIM-test/scripted/gt/gt_hs.txt", "events.csv"}) {
    EXPECT_EQ(Slurp(root_ / "a" / file), Slurp(root_ / "b" / file)) << file;
  }
  nlohmann::json a = Json(root_ / "a" / "metrics.json");
  nlohmann::json b = Json(root_ / "b" / "metrics.json");
  EXPECT_EQ(a["events"], b["events"]);
  EXPECT_EQ(a["criteria"], b["criteria"]);
  // the stranger is in the ground truth with an id of its own, and the events are in the report
  EXPECT_THAT(Slurp(root_ / "a" / "gt/TGRSIM-test/scripted/gt/gt.txt"), HasSubstr(",101,"));
  ASSERT_EQ(a["events"].size(), 2u);
  EXPECT_EQ(a["events"][0]["event"], "hide_p3");
  EXPECT_EQ(a["events"][0]["action"], "hide_behind");
  EXPECT_THAT(Slurp(root_ / "a" / "events.csv"), HasSubstr("scripted_start"));
  EXPECT_THAT(Slurp(root_ / "a" / "summary.txt"), HasSubstr("EVENT hide_p3 (hide_behind P3"));
  EXPECT_TRUE(fs::exists(root_ / "a" / "paths.png"));
}

}  // namespace

namespace {

// A 3-second round standing in front of the robot at 256 px with the given head section.
fs::path ClosedLoopScenario(const fs::path& root, const std::string& name, const std::string& head) {
  const fs::path path = root / (name + ".yaml");
  std::ofstream(path) << "name: " << name << "\nseed: 5\nduration_s: 3\ngroup: {seed: 4, size: 5}\n"
                      << "camera: {width_px: 256, height_px: 256}\nrenderer: {face_size_px: 128}\n"
                      << "tour: {greeting_s: 60}\n"
                      << "head: " << head << "\n";
  return path;
}

TEST_F(RunCommandTest, AClosedLoopRunIsByteIdenticalTwiceAndReportsWhatTheRobotSaw) {
  std::string err;
  const fs::path scenario = ClosedLoopScenario(root_, "vip", "{controller: follow_person, vip: 3}");
  for (const char* name : {"a", "b"}) {
    ASSERT_EQ(Run("run " + scenario.string() + " --no-video --out " + (root_ / name).string(), &err), 0) << err;
  }
  for (const char* file : {"trackers/TGRSIM-test/tgrmpt/data/vip.txt", "gt/TGRSIM-test/vip/gt/gt.txt", "events.csv",
                           "summary.txt", "id_timeline.png"}) {
    EXPECT_EQ(Slurp(root_ / "a" / file), Slurp(root_ / "b" / file)) << file;
  }
  nlohmann::json a = Json(root_ / "a" / "metrics.json");
  EXPECT_EQ(a["metrics"], Json(root_ / "b" / "metrics.json")["metrics"]);
  EXPECT_EQ(a["head"]["controller"], "follow_person");
  EXPECT_EQ(a["head"]["vip"], 3);
  EXPECT_GT(a["head"]["vip_track_id"].get<int>(), 0);
  for (const char* figure : {"GROUP_IN_VIEW", "GROUP_MEMBERS_IN_VIEW", "VIP_IN_VIEW", "VIP_CENTRED", "VIP_ID_KEPT"}) {
    EXPECT_TRUE(a["metrics"].contains(figure)) << figure;
  }
  EXPECT_THAT(Slurp(root_ / "a" / "summary.txt"), HasSubstr("VIP P3: VIP_ID_KEPT"));
  // the closed-loop head moved: the ground truth differs from the scripted head's
  const fs::path open = ClosedLoopScenario(root_, "vip", "{controller: scripted}");
  ASSERT_EQ(Run("run " + open.string() + " --no-video --out " + (root_ / "open").string(), &err), 0) << err;
  EXPECT_TRUE(Slurp(root_ / "a" / "gt/TGRSIM-test/vip/gt/gt.txt") != Slurp(root_ / "open" / "gt/TGRSIM-test/vip/gt/gt.txt"))
      << "the closed-loop head did not move";
  EXPECT_FALSE(Json(root_ / "open" / "metrics.json")["metrics"].contains("VIP_ID_KEPT"));
}

TEST_F(RunCommandTest, TheExampleHeadControllerSteersTheHead) {
  std::string err;
  const fs::path scenario = ClosedLoopScenario(root_, "ext",
                                               "{controller: command, command: /usr/bin/python3 " TGRSIM_EXAMPLES_DIR
                                               "/head_controllers/follow_nearest.py}");
  ASSERT_EQ(Run("run " + scenario.string() + " --no-video --out " + (root_ / "ext").string(), &err), 0) << err;
  EXPECT_EQ(Json(root_ / "ext" / "metrics.json")["head"]["controller"], "command");
}

TEST_F(RunCommandTest, ABadHeadControllerExitsWithTwoAndLeavesNoReport) {
  std::string err;
  const fs::path report = root_ / "report";
  struct Case {
    std::string head;
    std::string message;
  };
  const Case cases[] = {
      {"{controller: command, command: 'exit 3'}", "head controller command 'exit 3' exited with status 3"},
      {"{controller: command, command: 'sleep 30', timeout_s: 0.5}",
       "head controller command 'sleep 30' did not answer within 0.5 s"},
      {"{controller: command, command: 'while read l; do echo hello; done'}", "at frame 1: the answer 'hello' is not JSON"},
      {"{controller: command, command: 'while read l; do echo \"{}\"; done'}", "has no finite number pan_deg"},
  };
  for (const Case& c : cases) {
    const fs::path scenario = ClosedLoopScenario(root_, "bad", c.head);
    EXPECT_EQ(Run("run " + scenario.string() + " --no-video --out " + report.string(), &err), 2) << c.head;
    EXPECT_THAT(err, HasSubstr(c.message));
    EXPECT_FALSE(fs::exists(report)) << c.head;
  }
  // a closed loop needs the tracker in the loop: an external tracker runs after the sequence
  const fs::path follow = ClosedLoopScenario(root_, "ext", "{controller: follow_group}");
  EXPECT_EQ(Run("run " + follow.string() + " --no-video --out " + report.string() + " --tracker-command false", &err), 2);
  EXPECT_THAT(err, HasSubstr("an external tracker runs after the sequence is generated"));
  EXPECT_EQ(Run("run " + follow.string() + " --no-video --out " + report.string() + " --head wobble", &err), 2);
  EXPECT_THAT(err, HasSubstr("head.controller must be scripted, follow_group, follow_person, scan or command, got 'wobble'"));
  EXPECT_FALSE(fs::exists(report));
}

}  // namespace
