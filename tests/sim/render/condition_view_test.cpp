#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "sim/experiment/study.h"
#include "sim/render/palette.h"
#include "sim/render/top_view.h"
#include "sim/render/trial_views.h"

namespace corridor::sim::render {
namespace {

const std::string kSource = CORRIDOR_SOURCE_DIR;

experiment::TrialRecord straightTrial(const std::string& condition, int index, double y_m,
                                      experiment::TrialOutcome outcome) {
  experiment::TrialRecord r;
  r.condition = condition;
  r.trial = index;
  r.outcome = outcome;
  for (int i = 0; i <= 40; ++i) r.trajectory.push_back({0.1 * i, 2.0 + 0.2 * i, y_m, 0.0});
  return r;
}

// The paper's study spreads trials over three corridors: one band each, trial i in world i % 3.
TEST(ConditionTopView, DrawsEachWorldsTrialsInItsOwnBand) {
  const spec::StudySpec study = spec::loadStudySpec(kSource + "/scenarios/table1.yaml");
  ASSERT_EQ(study.worlds.size(), 3u);
  const spec::StudyCondition& condition = study.conditions.front();
  const std::vector<experiment::TrialRecord> records = {
      straightTrial(condition.name, 0, 0.3, experiment::TrialOutcome::kSuccess),
      straightTrial(condition.name, 1, -0.2, experiment::TrialOutcome::kCollision),
      straightTrial(condition.name, 2, 0.0, experiment::TrialOutcome::kTimeout),
      straightTrial(condition.name, 3, -0.5, experiment::TrialOutcome::kSuccess),
      straightTrial("some_other_condition", 2, 0.5, experiment::TrialOutcome::kCollision),
  };
  TopViewOptions options;
  options.width_px = 480;
  options.height_px = 300;
  options.footprint_period_s = 0.0;
  GlCanvas canvas;
  const RgbImage image = conditionTopView(canvas, study, condition, records, options);
  ASSERT_EQ(image.width(), 480);
  ASSERT_EQ(image.height(), 300);
  struct Expect {
    int band;
    double y_m;
    Rgb colour;
  };
  const Expect expected[] = {{0, 0.3, palette::kSuccess},
                             {0, -0.5, palette::kSuccess},
                             {1, -0.2, palette::kCollision},
                             {2, 0.0, palette::kTimeout},
                             {2, 0.5, palette::kFloor}};  // the other condition's: not drawn
  for (const Expect& e : expected) {
    const int top = 300 * e.band / 3;
    const TopViewFraming f =
        TopViewFraming::fit(study.worlds[e.band], 480, 300 * (e.band + 1) / 3 - top);
    const Eigen::Vector2d p = f.toPixel(4.0, e.y_m);
    EXPECT_EQ(image.pixel(static_cast<int>(p.x()), top + static_cast<int>(p.y())), e.colour)
        << "band " << e.band << " y " << e.y_m;
  }
}

}  // namespace
}  // namespace corridor::sim::render
