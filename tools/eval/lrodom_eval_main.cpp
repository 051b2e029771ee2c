// lrodom-eval: an estimated trajectory graded against its ground truth, both TUM files.
//
//   lrodom-eval [--max-dt S] [--interpolate] [--align se3|sim3|posyaw|none] [--segment-m M]
//               [--json]
//               GROUNDTRUTH.tum ESTIMATE.tum
//
// Exit status: 0 done, 1 a file could not be read or evaluated, 2 bad usage.

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <iostream>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "tools/eval/eval_report.hpp"
#include "tools/eval/evaluate.hpp"
#include "tools/eval/tum_trajectory.hpp"

namespace {

constexpr const char* kUsage =
    "usage: lrodom-eval [options] GROUNDTRUTH.tum ESTIMATE.tum\n"
    "Grades an estimated trajectory against its ground truth. Both files are TUM trajectories,\n"
    "one pose per line 't x y z qx qy qz qw' (t in seconds, '#' comments allowed).\n"
    "  --max-dt S      match each estimate pose to the ground-truth pose nearest in time, if at\n"
    "                  most S seconds away (default 0.01); estimate poses without one are counted\n"
    "  --interpolate   interpolate the ground truth at each estimate pose's time instead, between\n"
    "                  poses at most 1 s apart (position linear, orientation slerp); nearest\n"
    "                  within --max-dt where no such pair brackets it\n"
    "  --align MODE    se3 (default): rotate and translate the estimate onto the ground truth\n"
    "                  (Umeyama, least squares over positions); sim3: scale it too; posyaw:\n"
    "                  a translation and a rotation about z only, for a gravity-levelled\n"
    "                  odometry (a straight drive determines it); none\n"
    "  --segment-m M   length of the RPE segments and drift, ground-truth metres (default 10)\n"
    "  --json          print one JSON object instead of text (undefined figures are null)\n"
    "Figures, over the matched poses of the aligned estimate:\n"
    "  APE: position error (RMSE, mean, median, max, m) and rotation error (RMSE, deg)\n"
    "  RPE: error of the relative pose, T_i^-1 T_j of the estimate against that of the ground\n"
    "       truth (translation m, rotation deg), for consecutive poses (1 frame) and for "
    "segments:\n"
    "       from every pose i to the first j whose ground truth travelled M metres from i\n"
    "  drift: mean over those segments of RPE translation / ground-truth distance travelled over\n"
    "       the segment, in percent (KITTI's translational error, for one segment length)\n"
    "Exit status: 0 done, 1 a file could not be read or evaluated, 2 bad usage.\n";

int usage_error(const std::string& why) {
  std::fprintf(stderr, "lrodom-eval: %s\n%s", why.c_str(), kUsage);
  return 2;
}

std::optional<double> parse_number(const char* text) {
  char* end = nullptr;
  const double value = std::strtod(text, &end);
  if (end == text || *end != '\0' || !std::isfinite(value)) return std::nullopt;
  return value;
}

}  // namespace

int main(int argc, char** argv) {
  lrodom::eval::EvalOptions options;
  bool json = false;
  std::vector<std::string> files;
  for (int i = 1; i < argc; ++i) {
    const std::string_view arg = argv[i];
    const bool has_value = i + 1 < argc;
    if (arg == "--help" || arg == "-h") {
      std::fputs(kUsage, stdout);
      return 0;
    } else if (arg == "--max-dt" && has_value) {
      const std::optional<double> seconds = parse_number(argv[++i]);
      if (!seconds || *seconds < 0.0 || *seconds > 1e6) {
        return usage_error(std::string("--max-dt needs seconds (0 to 1e6), got '") + argv[i] + "'");
      }
      options.association.max_dt_ns = std::llround(*seconds * 1e9);
    } else if (arg == "--interpolate") {
      options.association.interpolate = true;
    } else if (arg == "--align" && has_value) {
      const std::string_view mode = argv[++i];
      if (mode == "se3") {
        options.alignment = lrodom::eval::AlignmentMode::kSe3;
      } else if (mode == "sim3") {
        options.alignment = lrodom::eval::AlignmentMode::kSim3;
      } else if (mode == "posyaw") {
        options.alignment = lrodom::eval::AlignmentMode::kPositionYaw;
      } else if (mode == "none") {
        options.alignment = lrodom::eval::AlignmentMode::kNone;
      } else {
        return usage_error("--align is se3, sim3, posyaw or none, got '" + std::string(mode) + "'");
      }
    } else if (arg == "--segment-m" && has_value) {
      const std::optional<double> metres = parse_number(argv[++i]);
      if (!metres || *metres <= 0.0) {
        return usage_error(std::string("--segment-m needs a positive length, got '") + argv[i] +
                           "'");
      }
      options.segment_m = *metres;
    } else if (arg == "--json") {
      json = true;
    } else if (arg.starts_with("-")) {
      return usage_error("unknown or incomplete option '" + std::string(arg) + "'");
    } else {
      files.emplace_back(arg);
    }
  }
  if (files.size() != 2) {
    return usage_error("expected GROUNDTRUTH.tum and ESTIMATE.tum, got " +
                       std::to_string(files.size()) + " files");
  }
  try {
    const lrodom::eval::Trajectory truth = lrodom::eval::read_tum_file(files[0]);
    const lrodom::eval::Trajectory estimate = lrodom::eval::read_tum_file(files[1]);
    const lrodom::eval::EvalFigures figures = lrodom::eval::evaluate(truth, estimate, options);
    if (json) {
      lrodom::eval::print_json(std::cout, figures);
    } else {
      lrodom::eval::print_text(std::cout, figures);
    }
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "lrodom-eval: %s\n", e.what());
    return 1;
  }
}
