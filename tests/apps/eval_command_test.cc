// Runs the tgrsim binary as users do and checks exit codes, messages and written files.
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <sys/wait.h>

namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using ::testing::MatchesRegex;

struct RunResult {
  int exit_code{-1};
  std::string out;
  std::string err;
};

std::string Slurp(const fs::path& path) {
  std::ifstream stream(path);
  std::stringstream buffer;
  buffer << stream.rdbuf();
  return buffer.str();
}

class EvalCommandTest : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = fs::temp_directory_path() /
            ("tgrsim_eval_cli_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(root_);
    fs::create_directories(root_);
    fs::copy(fs::path(TGRSIM_TEST_DATA_DIR) / "mot" / "tud", root_ / "tud", fs::copy_options::recursive);
  }
  void TearDown() override { fs::remove_all(root_); }

  RunResult Run(const std::string& args) const {
    const fs::path out = root_ / "stdout.txt";
    const fs::path err = root_ / "stderr.txt";
    const std::string command = std::string(TGRSIM_BINARY) + " " + args + " >" + out.string() + " 2>" + err.string();
    const int status = std::system(command.c_str());
    RunResult result;
    result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    result.out = Slurp(out);
    result.err = Slurp(err);
    return result;
  }

  // Evaluates the (possibly broken) TUD copy, asking for a JSON report.
  RunResult RunTud() const {
    return Run("eval --gt-folder " + (root_ / "tud" / "gt").string() + " --trackers-folder " +
               (root_ / "tud" / "trackers").string() + " --benchmark TUD --json " + Json().string());
  }

  fs::path Json() const { return root_ / "report.json"; }
  fs::path Campus() const { return root_ / "tud" / "gt" / "TUD-train" / "TUD-Campus"; }
  fs::path CampusTracker() const { return root_ / "tud" / "trackers" / "TUD-train" / "pymot_test" / "data" / "TUD-Campus.txt"; }

  // Replaces line `line` (1-based) of a file.
  static void ReplaceLine(const fs::path& path, int line, const std::string& text) {
    std::istringstream stream(Slurp(path));
    std::string result;
    std::string current;
    for (int k = 1; std::getline(stream, current); ++k) result += (k == line ? text : current) + "\n";
    std::ofstream(path) << result;
  }

  // Checks the contract for bad input: exit code 2, one line naming the problem, no report written.
  void ExpectBadInput(const RunResult& result, const std::string& message_regex) const {
    EXPECT_EQ(result.exit_code, 2) << result.err;
    EXPECT_THAT(result.err, MatchesRegex("tgrsim: " + message_regex + "\n"));
    EXPECT_FALSE(fs::exists(Json())) << "a report was written despite bad input";
    for (const auto& entry : fs::directory_iterator(root_)) {
      EXPECT_EQ(entry.path().string().find(".tmp-tgrsim"), std::string::npos) << entry.path();
    }
  }

  fs::path root_;
};

TEST_F(EvalCommandTest, TudPrintsTablesAndWritesJson) {
  const RunResult result = RunTud();
  ASSERT_EQ(result.exit_code, 0) << result.err;
  EXPECT_THAT(result.out, HasSubstr("HOTA: pymot_test-pedestrian"));
  EXPECT_THAT(result.out, HasSubstr("39.996"));  // combined HOTA x100
  const nlohmann::json json = nlohmann::json::parse(Slurp(Json()));
  EXPECT_NEAR(json.at("pymot_test").at("COMBINED").at("HOTA").get<double>(), 0.3999570912884786, 1e-9);
  EXPECT_EQ(json.at("pymot_test").at("COMBINED").at("IDSW").get<int>(), 14);
}

TEST_F(EvalCommandTest, OneSequenceFormReadsSeqinfoBesideTheGt) {
  const RunResult result = Run("eval --gt " + (Campus() / "gt" / "gt.txt").string() + " --pred " + CampusTracker().string() +
                               " --metrics CLEAR --json " + Json().string());
  ASSERT_EQ(result.exit_code, 0) << result.err;
  const nlohmann::json json = nlohmann::json::parse(Slurp(Json()));
  EXPECT_NEAR(json.at("TUD-Campus").at("TUD-Campus").at("MOTA").get<double>(), 0.5264623955431755, 1e-9);
  EXPECT_FALSE(json.at("TUD-Campus").at("COMBINED").contains("HOTA"));
}

TEST_F(EvalCommandTest, NonNumericField) {
  ReplaceLine(CampusTracker(), 5, "2,3,116.37,abc,62.858,142.64,-1,-1,-1,-1");
  ExpectBadInput(RunTud(), ".*TUD-Campus\\.txt:5: column 4 \\(y\\) value 'abc' is not a number");
}

TEST_F(EvalCommandTest, MissingField) {
  ReplaceLine(CampusTracker(), 2, "1,6,,203.83,77.366,175.56,-1,-1,-1,-1");
  ExpectBadInput(RunTud(), ".*TUD-Campus\\.txt:2: column 3 \\(x\\) is missing \\(empty field\\)");
}

TEST_F(EvalCommandTest, TooFewTrackerColumns) {
  ReplaceLine(CampusTracker(), 3, "1,10,416.68,205.54,91.04");
  ExpectBadInput(RunTud(), ".*TUD-Campus\\.txt:3: has 5 columns, expected at least 6 for a tracker");
}

TEST_F(EvalCommandTest, TooFewGroundTruthColumns) {
  ReplaceLine(Campus() / "gt" / "gt.txt", 4, "1,4,192,206,62,137,1");
  ExpectBadInput(RunTud(), ".*TUD-Campus/gt/gt\\.txt:4: has 7 columns, expected at least 8 for ground truth");
}

TEST_F(EvalCommandTest, NanValue) {
  ReplaceLine(CampusTracker(), 1, "1,3,nan,274.5,57.307,130.05,-1,-1,-1,-1");
  ExpectBadInput(RunTud(), ".*TUD-Campus\\.txt:1: column 3 \\(x\\) value 'nan' is not finite");
}

TEST_F(EvalCommandTest, InfiniteValue) {
  ReplaceLine(Campus() / "gt" / "gt.txt", 2, "1,2,282,201,inf,184,1,-1,-1,-1");
  ExpectBadInput(RunTud(), ".*gt\\.txt:2: column 5 \\(width\\) value 'inf' is not finite");
}

TEST_F(EvalCommandTest, NegativeWidth) {
  ReplaceLine(CampusTracker(), 1, "1,3,113.84,274.5,-57.3,130.05,-1,-1,-1,-1");
  ExpectBadInput(RunTud(), ".*TUD-Campus\\.txt:1: width -57.3 is negative");
}

TEST_F(EvalCommandTest, NegativeHeight) {
  ReplaceLine(CampusTracker(), 1, "1,3,113.84,274.5,57.3,-1,-1,-1,-1,-1");
  ExpectBadInput(RunTud(), ".*TUD-Campus\\.txt:1: height -1 is negative");
}

TEST_F(EvalCommandTest, FrameOutsideSequence) {
  ReplaceLine(CampusTracker(), 1, "72,3,113.84,274.5,57.307,130.05,-1,-1,-1,-1");
  ExpectBadInput(RunTud(), ".*TUD-Campus\\.txt:1: frame 72 is outside 1\\.\\.71 \\(seqLength\\)");
}

TEST_F(EvalCommandTest, IdTwiceInOneFrame) {
  ReplaceLine(CampusTracker(), 2, "1,3,273.05,203.83,77.366,175.56,-1,-1,-1,-1");
  ExpectBadInput(RunTud(), ".*TUD-Campus\\.txt:2: id 3 appears twice in frame 1 \\(also on line 1\\)");
}

TEST_F(EvalCommandTest, MissingSeqinfo) {
  fs::remove(Campus() / "seqinfo.ini");
  ExpectBadInput(RunTud(), ".*TUD-Campus/seqinfo\\.ini: seqinfo\\.ini of sequence 'TUD-Campus' does not exist");
}

TEST_F(EvalCommandTest, MissingSeqLength) {
  std::ofstream(Campus() / "seqinfo.ini") << "[Sequence]\nname=TUD-Campus\n";
  ExpectBadInput(RunTud(), ".*TUD-Campus/seqinfo\\.ini: \\[Sequence\\] has no seqLength");
}

TEST_F(EvalCommandTest, SeqmapSequenceWithoutTrackerFile) {
  fs::remove(CampusTracker());
  ExpectBadInput(RunTud(),
                 ".*TUD-Campus\\.txt: result of tracker 'pymot_test' for sequence 'TUD-Campus' "
                 "\\(listed in the seqmap\\) does not exist");
}

TEST_F(EvalCommandTest, UnreadablePath) {
  const RunResult missing =
      Run("eval --gt " + (root_ / "nowhere.txt").string() + " --pred " + CampusTracker().string() + " --json " + Json().string());
  ExpectBadInput(missing, ".*nowhere\\.txt: no such file");
  const RunResult directory =
      Run("eval --gt " + Campus().string() + " --pred " + CampusTracker().string() + " --json " + Json().string());
  ExpectBadInput(directory, ".*TUD-Campus: is a directory, expected a file");
}

TEST_F(EvalCommandTest, UnwritableJsonIsBadInput) {
  const RunResult result =
      Run("eval --gt-folder " + (root_ / "tud" / "gt").string() + " --trackers-folder " + (root_ / "tud" / "trackers").string() +
          " --benchmark TUD --json " + (root_ / "no" / "such" / "dir.json").string());
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_THAT(result.err, MatchesRegex("tgrsim: .*dir\\.json: cannot be written.*\n"));
}

TEST_F(EvalCommandTest, HugeSequenceLengthCostsNothing) {
  // only frames with boxes are stored: a two-row sequence declared 2e9 frames long scores at once
  std::ofstream(root_ / "gt.txt") << "1,1,0,0,10,10,1,1,1\n2000000000,1,0,0,10,10,1,1,1\n";
  std::ofstream(root_ / "pred.txt") << "1,7,0,0,10,10,1,-1,-1,-1\n2000000000,7,0,0,10,10,1,-1,-1,-1\n";
  const RunResult result = Run("eval --gt " + (root_ / "gt.txt").string() + " --pred " + (root_ / "pred.txt").string() +
                               " --seq-length 2000000000 --json " + Json().string());
  ASSERT_EQ(result.exit_code, 0) << result.err;
  const nlohmann::json json = nlohmann::json::parse(Slurp(Json()));
  EXPECT_EQ(json.at("pred").at("COMBINED").at("CLR_Frames").get<long long>(), 2000000000LL);
  EXPECT_DOUBLE_EQ(json.at("pred").at("COMBINED").at("HOTA").get<double>(), 1.0);
}

TEST_F(EvalCommandTest, UsageErrorsExitWithTwo) {
  EXPECT_EQ(Run("eval --bogus").exit_code, 2);
  EXPECT_EQ(Run("eval").exit_code, 2);
  EXPECT_EQ(Run("eval --gt a --pred b --gt-folder c").exit_code, 2);
  ExpectBadInput(Run("eval --gt-folder " + (root_ / "tud" / "gt").string() + " --trackers-folder " +
                     (root_ / "tud" / "trackers").string() + " --benchmark TUD --metrics HOTA,Nope --json " + Json().string()),
                 "--metrics: unknown metric 'Nope'.*");
  EXPECT_EQ(Run("eval --help").exit_code, 0);
}

}  // namespace
