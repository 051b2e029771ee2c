#include "tools/eval/eval_report.hpp"

#include <cmath>
#include <cstdio>
#include <string>

namespace lrodom::eval {
namespace {

const char* alignment_key(AlignmentMode mode) {
  switch (mode) {
    case AlignmentMode::kNone:
      return "none";
    case AlignmentMode::kSe3:
      return "se3";
    case AlignmentMode::kSim3:
      return "sim3";
    case AlignmentMode::kPositionYaw:
      return "posyaw";
  }
  return "?";
}

std::string text_number(double v, int decimals) {
  if (!std::isfinite(v)) return "n/a";
  char text[512];  // room for any double in fixed notation
  std::snprintf(text, sizeof text, "%.*f", decimals, v);
  return text;
}

// Nine significant digits: enough to tell an exact alignment (1e-12 m) from a good one.
std::string json_number(double v) {
  if (!std::isfinite(v)) return "null";
  char text[32];
  std::snprintf(text, sizeof text, "%.9g", v);
  return text;
}

double max_dt_s(const EvalFigures& f) {
  return static_cast<double>(f.options.association.max_dt_ns) * 1e-9;
}

}  // namespace

void print_text(std::ostream& out, const EvalFigures& f) {
  const std::string segment = text_number(f.options.segment_m, 1) + " m";
  out << "matched " << f.matched_poses << " of " << f.estimate_poses << " estimate poses ("
      << f.unmatched_poses << " unmatched) to " << f.truth_poses << " ground-truth poses, "
      << (f.options.association.interpolate ? "interpolated, else " : "") << "nearest within "
      << text_number(max_dt_s(f), 3) << " s\n";
  out << "ground truth travelled " << text_number(f.distance_m, 3) << " m over the matched poses\n";
  switch (f.options.alignment) {
    case AlignmentMode::kNone:
      out << "alignment: none\n";
      break;
    case AlignmentMode::kSe3:
      out << "alignment: SE(3)\n";
      break;
    case AlignmentMode::kSim3:
      out << "alignment: Sim(3), scale " << text_number(f.alignment.scale, 6) << "\n";
      break;
    case AlignmentMode::kPositionYaw:
      out << "alignment: position and yaw\n";
      break;
  }
  const ErrorStatistics& ape = f.ape_translation_m;
  out << "APE translation: RMSE " << text_number(ape.rmse, 4) << " m, mean "
      << text_number(ape.mean, 4) << " m, median " << text_number(ape.median, 4) << " m, max "
      << text_number(ape.max, 4) << " m\n";
  out << "APE rotation: RMSE " << text_number(f.ape_rotation_deg.rmse, 4) << " deg\n";
  out << "RPE over 1 frame (" << f.rpe_1frame_translation_m.count << " pairs): translation RMSE "
      << text_number(f.rpe_1frame_translation_m.rmse, 4) << " m, rotation RMSE "
      << text_number(f.rpe_1frame_rotation_deg.rmse, 4) << " deg\n";
  out << "RPE over " << segment << " segments (" << f.rpe_segment_translation_m.count
      << " pairs): translation RMSE " << text_number(f.rpe_segment_translation_m.rmse, 4)
      << " m, rotation RMSE " << text_number(f.rpe_segment_rotation_deg.rmse, 4) << " deg\n";
  out << "drift: " << text_number(f.drift_percent, 3) << " % of distance travelled (mean over the "
      << segment << " segments)\n";
}

void print_json(std::ostream& out, const EvalFigures& f) {
  out << "{\"alignment\": \"" << alignment_key(f.options.alignment) << "\""
      << ", \"scale\": " << json_number(f.alignment.scale) << ", \"truth_poses\": " << f.truth_poses
      << ", \"estimate_poses\": " << f.estimate_poses << ", \"matched_poses\": " << f.matched_poses
      << ", \"unmatched_poses\": " << f.unmatched_poses
      << ", \"max_dt_s\": " << json_number(max_dt_s(f))
      << ", \"interpolate\": " << (f.options.association.interpolate ? "true" : "false")
      << ", \"distance_m\": " << json_number(f.distance_m)
      << ", \"ape_rmse\": " << json_number(f.ape_translation_m.rmse)
      << ", \"ape_mean\": " << json_number(f.ape_translation_m.mean)
      << ", \"ape_median\": " << json_number(f.ape_translation_m.median)
      << ", \"ape_max\": " << json_number(f.ape_translation_m.max)
      << ", \"ape_rotation_rmse_deg\": " << json_number(f.ape_rotation_deg.rmse)
      << ", \"rpe_pairs_1frame\": " << f.rpe_1frame_translation_m.count
      << ", \"rpe_rmse_1frame\": " << json_number(f.rpe_1frame_translation_m.rmse)
      << ", \"rpe_rotation_rmse_deg_1frame\": " << json_number(f.rpe_1frame_rotation_deg.rmse)
      << ", \"segment_m\": " << json_number(f.options.segment_m)
      << ", \"rpe_pairs_10m\": " << f.rpe_segment_translation_m.count
      << ", \"rpe_rmse_10m\": " << json_number(f.rpe_segment_translation_m.rmse)
      << ", \"rpe_rotation_rmse_deg_10m\": " << json_number(f.rpe_segment_rotation_deg.rmse)
      << ", \"drift_percent\": " << json_number(f.drift_percent) << "}\n";
}

}  // namespace lrodom::eval
