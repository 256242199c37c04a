// A whole default tour generated frame by frame (at 512 x 512, ground truth only) and checked
// against independent computations; sequence folders written twice for determinism.
#include "harness/generate.h"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include <gtest/gtest.h>

#include "camera_model/camera_model.h"
#include "common/input_error.h"

namespace tgrsim::harness {
namespace {

namespace fs = std::filesystem;

Scenario SmallTour() {
  Scenario s;
  s.name = "small_tour";
  s.world.seed = 17;
  s.world.group_seed = 5;
  s.world.group_size = 6;
  s.camera = camera_model::DefaultFisheye(512, 512);
  s.renderer.face_size_px = 256;
  return s;
}

// Per dwell: the first and last frame times; per person: in view with visibility >= 0.1.
struct TourFigures {
  std::vector<std::string> phase_order;
  std::map<std::string, std::pair<double, double>> phase_span_s;
  long transit_person_frames{0};
  long transit_in_view{0};
  std::map<std::string, std::vector<bool>> seen_in_dwell;
  int checked_people{0};
  int head_outside_hs{0};
  int hs_not_at_top{0};
  int hs_outside_wb{0};
  double worst_tight_excess_px{0.0};
  double worst_border_excess_px{0.0};
  double duration_s{0.0};
  // the field-of-view border: the head centre beyond it (projected through the camera model)
  int head_beyond_fov{0};
  double worst_hs_visibility_head_beyond_fov{0.0};
  int considered_narrower_than_10px{0};
  int considered{0};
};

class TourGroundTruthTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    figures_ = new TourFigures();
    Scenario scenario = SmallTour();
    scenario.ground_truth.amodal_includes_tight = false;  // geometry alone against the pixels
    SequenceGenerator generator(scenario, /*colour=*/false);
    const camera_model::CameraModel camera(scenario.camera);
    TourFigures& t = *figures_;
    while (generator.Next()) {
      const FrameRecord& frame = generator.frame();
      if (t.phase_order.empty() || t.phase_order.back() != frame.phase) t.phase_order.push_back(frame.phase);
      auto [span, inserted] = t.phase_span_s.try_emplace(frame.phase, frame.time_s, frame.time_s);
      span->second.second = frame.time_s;
      const bool transit = frame.phase.rfind("transit", 0) == 0;
      const bool dwell = frame.phase.rfind("dwell", 0) == 0;
      if (dwell) t.seen_in_dwell.try_emplace(frame.phase, frame.people.size(), false);
      for (size_t k = 0; k < frame.people.size(); ++k) {
        const sim::PersonTruth& p = frame.people[k];
        if (transit) {
          ++t.transit_person_frames;
          t.transit_in_view += p.in_view ? 1 : 0;
        }
        if (dwell && p.in_view && p.visibility >= 0.1) t.seen_in_dwell[frame.phase][k] = true;
        if (p.in_view && p.visibility >= 0.1) {
          ++t.considered;
          if (p.wb_amodal.Width() < 10.0) ++t.considered_narrower_than_10px;
        }
        // a head whose centre lies 2 degrees or more beyond the border shows less than half of
        // itself, and the shoulders below it are no nearer the axis: the head-shoulder part is
        // mostly cut off
        const double head_angle = camera_model::AngleFromAxis(frame.X_WC.inverse() * p.head_W);
        if (p.in_view && head_angle > camera.intrinsics().MaxTheta() + 2.0 * 3.14159265358979323846 / 180.0) {
          ++t.head_beyond_fov;
          t.worst_hs_visibility_head_beyond_fov = std::max(t.worst_hs_visibility_head_beyond_fov, p.hs_visibility);
        }
        if (!p.in_view || p.wb_pixels == 0) continue;
        ++t.checked_people;
        // tight boxes inside the projected geometry's box
        const sim::PixelBox& a = p.wb_amodal;
        const sim::PixelBox& b = p.wb_tight;
        const double excess =
            std::max({a.left_px - b.left_px, a.top_px - b.top_px, b.right_px - a.right_px, b.bottom_px - a.bottom_px});
        // well inside the field of view (the root within 70 degrees of the axis, so the body within
        // about 80): geometry and pixels agree to the pixel; at the border of the image circle
        // slivers of a body between surface samples can be missed (the written boxes include the
        // tight box, so this never shows in the files)
        const bool central = camera_model::AngleFromAxis(p.p_C) < 70.0 * 3.14159265358979323846 / 180.0;
        double& worst = central ? t.worst_tight_excess_px : t.worst_border_excess_px;
        worst = std::max(worst, excess);
        // the projected head centre inside the head-shoulder box, which sits at the top of the body
        const camera_model::Projection head = camera.Project(frame.X_WC.inverse() * p.head_W);
        if (!head.valid || !camera.InImage(head.uv_px)) continue;
        if (!p.hs_amodal.Contains(Eigen::Vector2d(head.uv_px.x() + 0.5, head.uv_px.y() + 0.5))) ++t.head_outside_hs;
        if (!p.wb_amodal.Contains(p.hs_amodal, 1e-9)) ++t.hs_outside_wb;
        if (std::abs(p.hs_amodal.top_px - p.wb_amodal.top_px) > 1.0) ++t.hs_not_at_top;
      }
      t.duration_s = frame.time_s;
    }
  }
  static void TearDownTestSuite() {
    delete figures_;
    figures_ = nullptr;
  }
  static TourFigures* figures_;
};

TourFigures* TourGroundTruthTest::figures_ = nullptr;

void CheckRobotVisitsTheFourExhibitsInOrderAndStopsAbout22s(const TourFigures& t_in) {
  const TourFigures& t = t_in;
  const std::vector<std::string> expected = {"greeting",   "transit_E1", "dwell_E1",   "transit_E2", "dwell_E2",
                                             "transit_E3", "dwell_E3",   "transit_E4", "dwell_E4",   "transit_start"};
  EXPECT_EQ(t.phase_order, expected);
  for (const char* dwell : {"dwell_E1", "dwell_E2", "dwell_E3", "dwell_E4"}) {
    const auto [first, last] = t.phase_span_s.at(dwell);
    // 22 s +- 3 s of jitter, plus the turn away and the wait for the group (leave timeout 12 s)
    EXPECT_GE(last - first, 19.0 - 0.1) << dwell;
    EXPECT_LE(last - first, 25.0 + 15.0) << dwell;
  }
  ::testing::Test::RecordProperty("tour_s", std::to_string(t.duration_s));
}

void CheckFewPersonFramesInViewDuringTransitsEveryoneComesBack(const TourFigures& t_in) {
  const TourFigures& t = t_in;
  const double share = static_cast<double>(t.transit_in_view) / static_cast<double>(t.transit_person_frames);
  ::testing::Test::RecordProperty("transit_in_view_share", std::to_string(share));
  EXPECT_LT(share, 0.05);
  ASSERT_EQ(t.seen_in_dwell.size(), 4u);
  for (const auto& [dwell, seen] : t.seen_in_dwell) {
    for (size_t k = 0; k < seen.size(); ++k) EXPECT_TRUE(seen[k]) << "person " << k + 1 << " never seen in " << dwell;
  }
}

void CheckHeadShoulderBoxHoldsTheHeadAndSitsAtTheTopOfTheBody(const TourFigures& t_in) {
  const TourFigures& t = t_in;
  ASSERT_GT(t.checked_people, 3000);
  EXPECT_EQ(t.head_outside_hs, 0);
  EXPECT_EQ(t.hs_outside_wb, 0);
  EXPECT_EQ(t.hs_not_at_top, 0);
}

void CheckTightBoxesLieInsideTheProjectedGeometry(const TourFigures& t_in) {
  // up to a pixel and a half: rasterised tessellated surfaces against sampled exact ones
  ::testing::Test::RecordProperty("worst_tight_excess_px", std::to_string(t_in.worst_tight_excess_px));
  ::testing::Test::RecordProperty("worst_border_excess_px", std::to_string(t_in.worst_border_excess_px));
  std::printf("tight box beyond the projected geometry: at most %.2f px (central), %.2f px (near the fov border)\n",
              t_in.worst_tight_excess_px, t_in.worst_border_excess_px);
  EXPECT_LE(t_in.worst_tight_excess_px, 1.5);
}

void CheckPeopleCutOffByTheFieldOfViewReadLowVisibility(const TourFigures& t) {
  std::printf(
      "heads beyond the fov border: %d, their largest hs visibility %.3f; considered rows narrower than 10 px: %d of %d\n",
      t.head_beyond_fov, t.worst_hs_visibility_head_beyond_fov, t.considered_narrower_than_10px, t.considered);
  ::testing::Test::RecordProperty("head_beyond_fov", std::to_string(t.head_beyond_fov));
  ::testing::Test::RecordProperty("considered_narrower_than_10px", std::to_string(t.considered_narrower_than_10px));
  EXPECT_GT(t.head_beyond_fov, 20);  // the tour does bring people to the border
  EXPECT_LT(t.worst_hs_visibility_head_beyond_fov, 0.5);
  EXPECT_LT(t.considered_narrower_than_10px, t.considered / 500 + 1);
}

// One test, one pass over the world: each gtest case runs in its own process under ctest.
TEST_F(TourGroundTruthTest, WholeDefaultTour) {
  {
    SCOPED_TRACE("RobotVisitsTheFourExhibitsInOrderAndStopsAbout22s");
    CheckRobotVisitsTheFourExhibitsInOrderAndStopsAbout22s(*figures_);
  }
  {
    SCOPED_TRACE("FewPersonFramesInViewDuringTransitsEveryoneComesBack");
    CheckFewPersonFramesInViewDuringTransitsEveryoneComesBack(*figures_);
  }
  {
    SCOPED_TRACE("HeadShoulderBoxHoldsTheHeadAndSitsAtTheTopOfTheBody");
    CheckHeadShoulderBoxHoldsTheHeadAndSitsAtTheTopOfTheBody(*figures_);
  }
  {
    SCOPED_TRACE("TightBoxesLieInsideTheProjectedGeometry");
    CheckTightBoxesLieInsideTheProjectedGeometry(*figures_);
  }
  {
    SCOPED_TRACE("PeopleCutOffByTheFieldOfViewReadLowVisibility");
    CheckPeopleCutOffByTheFieldOfViewReadLowVisibility(*figures_);
  }
}

std::string Slurp(const fs::path& path) {
  std::ifstream stream(path, std::ios::binary);
  std::stringstream buffer;
  buffer << stream.rdbuf();
  return buffer.str();
}

class SequenceFolderTest : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = fs::temp_directory_path() /
            ("tgrsim_sequence_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(root_);
    fs::create_directories(root_);
  }
  void TearDown() override { fs::remove_all(root_); }
  fs::path root_;
};

TEST_F(SequenceFolderTest, SameSeedSameFilesOtherSeedOtherTour) {
  Scenario scenario = SmallTour();
  scenario.duration_s = 3.0;
  WriteOptions options;
  WriteSequence(scenario, root_ / "a" / "seq", options);
  WriteSequence(scenario, root_ / "b" / "seq", options);
  scenario.world.seed = 18;
  scenario.duration_s = 4.0;
  WriteSequence(scenario, root_ / "c" / "seq", options);
  Scenario same = scenario;
  same.world.seed = 17;
  WriteSequence(same, root_ / "d" / "seq", options);
  for (const char* file : {"gt/gt.txt", "gt/gt_hs.txt", "gt/gt_body.txt", "gt/ground_truth.csv", "gt/frames.csv", "seqinfo.ini",
                           "camera.yaml", "img1/000001.jpg", "img1/000075.jpg"}) {
    ASSERT_TRUE(fs::exists(root_ / "a" / "seq" / file)) << file;
    EXPECT_EQ(Slurp(root_ / "a" / "seq" / file), Slurp(root_ / "b" / "seq" / file)) << file;
  }
  EXPECT_EQ(Slurp(root_ / "a" / "seq" / "scenario.yaml"), Slurp(root_ / "b" / "seq" / "scenario.yaml"));
  EXPECT_FALSE(fs::exists(root_ / "a" / "seq" / "img1" / "000076.jpg"));  // 3 s at 25 fps
  EXPECT_NE(Slurp(root_ / "c" / "seq" / "gt" / "ground_truth.csv"), Slurp(root_ / "d" / "seq" / "gt" / "ground_truth.csv"));
  // the folder holds nothing but the sequence (no staging leftovers beside it)
  int entries = 0;
  for ([[maybe_unused]] const auto& entry : fs::directory_iterator(root_ / "a")) ++entries;
  EXPECT_EQ(entries, 1);
  // the scenario as run reads back to the same scenario
  const Scenario back = ReadScenarioFile(root_ / "c" / "seq" / "scenario.yaml");
  EXPECT_EQ(FormatScenarioYaml(back), FormatScenarioYaml(scenario));
}

TEST_F(SequenceFolderTest, RefusesToReplaceAFolderThatIsNotASequence) {
  fs::create_directories(root_ / "mine");
  std::ofstream(root_ / "mine" / "notes.txt") << "keep me";
  Scenario scenario = SmallTour();
  scenario.duration_s = 0.2;
  EXPECT_THROW(WriteSequence(scenario, root_ / "mine", {}), InputError);
  EXPECT_EQ(Slurp(root_ / "mine" / "notes.txt"), "keep me");
}

}  // namespace
}  // namespace tgrsim::harness
