#include "test_sequences.h"

#include <algorithm>
#include <random>

namespace tgrsim::metrics::testing {

dataset::MotRow Box(int frame_index, int id, double x, double y, double w, double h) {
  dataset::MotRow row;
  row.frame_index = frame_index;
  row.id = id;
  row.x = x;
  row.y = y;
  row.width = w;
  row.height = h;
  return row;
}

RandomCase MakeRandomCase(uint64_t seed, int num_people, int seq_length) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::normal_distribution<double> noise(0.0, 1.0);
  RandomCase c;
  c.seq_length = seq_length;
  struct Person {
    double x, y, vx, w, h;
    int tracker_id;
  };
  std::vector<Person> people;
  int next_tracker_id = 100;
  for (int p = 0; p < num_people; ++p) {
    people.push_back({unit(rng) * 600.0, 100.0 + unit(rng) * 100.0, noise(rng) * 3.0, 40.0 + unit(rng) * 30.0,
                      100.0 + unit(rng) * 80.0, next_tracker_id++});
  }
  for (int t = 1; t <= seq_length; ++t) {
    for (int p = 0; p < num_people; ++p) {
      Person& person = people[static_cast<size_t>(p)];
      person.x += person.vx;
      if (person.x < 0.0 || person.x > 600.0) person.vx = -person.vx;
      if (unit(rng) < 0.08) continue;  // not in view this frame
      c.gt.push_back(Box(t, p + 1, person.x, person.y, person.w, person.h));
      if (unit(rng) < 0.12) continue;                               // missed by the tracker
      if (unit(rng) < 0.03) person.tracker_id = next_tracker_id++;  // id switch
      const double jitter = 0.08 * person.w;
      c.tracker.push_back(Box(t, person.tracker_id, person.x + noise(rng) * jitter, person.y + noise(rng) * jitter,
                              person.w * (1.0 + 0.1 * noise(rng)) + 1.0, person.h * (1.0 + 0.05 * noise(rng)) + 1.0));
    }
    if (unit(rng) < 0.2) {  // a false positive
      c.tracker.push_back(Box(t, next_tracker_id++, unit(rng) * 600.0, unit(rng) * 300.0, 40.0, 100.0));
    }
  }
  for (auto& row : c.tracker) {
    row.width = std::max(row.width, 1.0);
    row.height = std::max(row.height, 1.0);
  }
  return c;
}

EvalSequence Prepare(const std::vector<dataset::MotRow>& gt, const std::vector<dataset::MotRow>& tracker, int seq_length) {
  return PrepareSequence(gt, tracker, seq_length, PreprocConfig{}, "gt.txt", "tracker.txt");
}

}  // namespace tgrsim::metrics::testing
