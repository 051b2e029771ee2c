// The JSON object carries every figure by its documented key, undefined ones as null; the text
// says n/a for them.

#include <gtest/gtest.h>

#include <sstream>
#include <string>

#include "test/tools/eval/trajectory_builders.hpp"
#include "tools/eval/eval_report.hpp"

namespace lrodom::eval {
namespace {

// Five poses 1 m apart: too short for a 10 m segment.
EvalFigures short_run() {
  const Trajectory truth = test::straight_line(5, 1.0, 100 * test::kMs);
  return evaluate(truth, truth, EvalOptions{});
}

TEST(EvalReport, JsonHasEveryKeyAndNullForUndefined) {
  std::ostringstream out;
  print_json(out, short_run());
  const std::string json = out.str();
  EXPECT_EQ(json.front(), '{');
  EXPECT_EQ(json.substr(json.size() - 2), "}\n");
  for (const char* key : {"alignment",
                          "scale",
                          "truth_poses",
                          "estimate_poses",
                          "matched_poses",
                          "unmatched_poses",
                          "max_dt_s",
                          "interpolate",
                          "distance_m",
                          "ape_rmse",
                          "ape_mean",
                          "ape_median",
                          "ape_max",
                          "ape_rotation_rmse_deg",
                          "rpe_pairs_1frame",
                          "rpe_rmse_1frame",
                          "rpe_rotation_rmse_deg_1frame",
                          "segment_m",
                          "rpe_pairs_10m",
                          "rpe_rmse_10m",
                          "rpe_rotation_rmse_deg_10m",
                          "drift_percent"}) {
    EXPECT_NE(json.find("\"" + std::string(key) + "\": "), std::string::npos) << key;
  }
  EXPECT_NE(json.find("\"alignment\": \"se3\""), std::string::npos) << json;
  EXPECT_NE(json.find("\"matched_poses\": 5,"), std::string::npos) << json;
  EXPECT_NE(json.find("\"distance_m\": 4,"), std::string::npos) << json;
  EXPECT_NE(json.find("\"rpe_pairs_10m\": 0,"), std::string::npos) << json;
  EXPECT_NE(json.find("\"rpe_rmse_10m\": null,"), std::string::npos) << json;
  EXPECT_NE(json.find("\"drift_percent\": null}"), std::string::npos) << json;
  EXPECT_EQ(json.find("nan"), std::string::npos) << json;
}

TEST(EvalReport, TextNamesTheSegmentAndSaysNaForUndefined) {
  std::ostringstream out;
  print_text(out, short_run());
  const std::string text = out.str();
  EXPECT_NE(text.find("matched 5 of 5 estimate poses (0 unmatched)"), std::string::npos) << text;
  EXPECT_NE(text.find("RPE over 1 frame (4 pairs)"), std::string::npos) << text;
  EXPECT_NE(text.find("RPE over 10.0 m segments (0 pairs): translation RMSE n/a m"),
            std::string::npos)
      << text;
  EXPECT_NE(text.find("drift: n/a %"), std::string::npos) << text;
}

}  // namespace
}  // namespace lrodom::eval
