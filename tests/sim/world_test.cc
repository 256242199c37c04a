#include "sim/world.h"

#include <limits>

#include <gtest/gtest.h>

#include "camera_model/camera_model.h"
#include "common/input_error.h"

namespace tgrsim::sim {
namespace {

// Whether a person's head centre is inside the fisheye's field of view and image.
bool InView(const camera_model::CameraModel& camera, const Eigen::Isometry3d& X_WC, const Person& person) {
  const Eigen::Vector3d p_WH(person.walker.p_W.x(), person.walker.p_W.y(), HeadCentreHeight(person.look));
  const camera_model::Projection p = camera.Project(X_WC.inverse() * p_WH);
  return p.valid && camera.InImage(p.uv_px);
}

// Runs a whole round and collects what the checks need.
struct RoundStats {
  double duration_s{0.0};
  double min_clearance_m{std::numeric_limits<double>::infinity()};
  long transit_person_frames{0};
  long transit_in_view{0};
  std::vector<std::vector<bool>> seen_after_transit;  // per dwell, per person: in view at some frame
  std::vector<Eigen::Vector2d> final_positions;
};

RoundStats RunRound(const WorldConfig& config) {
  World world(config);
  const camera_model::CameraModel camera(camera_model::DefaultFisheye());
  RoundStats stats;
  TourPhase previous = TourPhase::kGreeting;
  std::vector<Obstacle> obstacles = HallObstacles(config.hall);
  while (!world.Finished() && world.tour().time_s < 600.0) {
    world.StepFrame();
    const TourState& tour = world.tour();
    const Eigen::Isometry3d X_WC = world.CameraPose();
    if (tour.phase == TourPhase::kDwell && previous != TourPhase::kDwell) {
      stats.seen_after_transit.emplace_back(world.people().size(), false);
    }
    const auto& people = world.people();
    for (size_t i = 0; i < people.size(); ++i) {
      const Walker& wi = people[i].walker;
      for (size_t j = i + 1; j < people.size(); ++j) {
        stats.min_clearance_m =
            std::min(stats.min_clearance_m, (wi.p_W - people[j].walker.p_W).norm() - wi.radius_m - people[j].walker.radius_m);
      }
      for (const Obstacle& o : obstacles) {
        stats.min_clearance_m = std::min(stats.min_clearance_m, (ClosestPoint(o, wi.p_W) - wi.p_W).norm() - wi.radius_m);
      }
      stats.min_clearance_m =
          std::min(stats.min_clearance_m, (tour.p_W - wi.p_W).norm() - wi.radius_m - config.robot.base_radius_m);
      const bool in_view = InView(camera, X_WC, people[i]);
      if (tour.phase == TourPhase::kTransit) {
        ++stats.transit_person_frames;
        stats.transit_in_view += in_view;
      }
      if (tour.phase == TourPhase::kDwell && in_view) stats.seen_after_transit.back()[i] = true;
    }
    previous = tour.phase;
  }
  stats.duration_s = world.tour().time_s;
  for (const Person& p : world.people()) stats.final_positions.push_back(p.walker.p_W);
  return stats;
}

TEST(WorldTest, WholeRoundKeepsEveryoneApartFollowsOutOfViewAndComesBack) {
  WorldConfig config;
  config.seed = 17;
  config.group_size = 6;
  const RoundStats stats = RunRound(config);
  std::printf("round %.1f s, min clearance %.3f m, transit person-frames in view %.2f%%\n", stats.duration_s,
              stats.min_clearance_m, 100.0 * stats.transit_in_view / std::max(1L, stats.transit_person_frames));
  EXPECT_GE(stats.min_clearance_m, 0.0);  // nobody interpenetrates anybody or anything
  // fewer than 5% of transit person-frames in view (head centres here; the rendered ground truth is
  // checked the same way in tests/harness/generate_test.cc)
  EXPECT_LT(static_cast<double>(stats.transit_in_view), 0.05 * static_cast<double>(stats.transit_person_frames));
  ASSERT_EQ(stats.seen_after_transit.size(), 4u);
  for (size_t stop = 0; stop < 4; ++stop) {
    for (size_t person = 0; person < stats.seen_after_transit[stop].size(); ++person) {
      EXPECT_TRUE(stats.seen_after_transit[stop][person]) << "person " << person + 1 << " at stop " << stop + 1;
    }
  }
}

TEST(WorldTest, SameSeedSameRoundOtherSeedOtherRound) {
  WorldConfig config;
  config.tour.dwell_s = 6.0;
  config.tour.dwell_jitter_s = 1.0;
  config.seed = 3;
  const RoundStats a = RunRound(config);
  const RoundStats b = RunRound(config);
  config.seed = 4;
  const RoundStats c = RunRound(config);
  ASSERT_EQ(a.final_positions.size(), b.final_positions.size());
  for (size_t k = 0; k < a.final_positions.size(); ++k) EXPECT_EQ(a.final_positions[k], b.final_positions[k]);
  EXPECT_NE(a.final_positions[0], c.final_positions[0]);
}

TEST(WorldTest, SameClothRoundDressesEveryoneAlike) {
  WorldConfig config;
  config.same_cloth = true;
  config.shared_outfit = 3;
  const World world(config);
  for (const Person& p : world.people()) EXPECT_EQ(p.outfit.name, SharedOutfits()[3].name);
  // the same group keeps its people (looks) in every round, whatever they wear
  WorldConfig casual = config;
  casual.same_cloth = false;
  casual.seed = 99;  // another round
  const World other(casual);
  for (size_t k = 0; k < world.people().size(); ++k) {
    EXPECT_EQ(world.people()[k].look.height_m, other.people()[k].look.height_m);
  }
}

TEST(WorldTest, BadGroupSizeIsNamed) {
  WorldConfig config;
  config.group_size = 9;
  try {
    World world(config);
    FAIL() << "no error";
  } catch (const InputError& error) {
    EXPECT_STREQ(error.what(), "group.size must be 5 or 6, got 9");
  }
}

}  // namespace
}  // namespace tgrsim::sim
