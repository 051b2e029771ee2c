#pragma once
// Trajectories in the TUM RGB-D format: one pose per line, "t x y z qx qy qz qw", whitespace
// separated, t in seconds, the orientation body to world; lines whose first non-blank character
// is '#' and blank lines are skipped.
//
// Reading is strict, since a trajectory misread or silently cut short would grade the wrong run:
// a line with other than 8 fields, a field that is not a finite number, a quaternion whose norm
// is off 1 by more than kQuaternionNormTolerance, or a time not after the previous pose's is an
// error naming the source, the line and what is wrong. Quaternions within the tolerance are
// normalised, as files print them to a few decimals.
//
// The time must be decimal seconds, [-]digits[.digits]. It is read digit by digit straight into
// nanoseconds, never through a double, which would lose the simulator's nanoseconds
// (12.345678901) at epoch-sized times; digits past the ninth decimal round to the nearest
// nanosecond.

#include <istream>
#include <ostream>
#include <string>

#include "tools/eval/trajectory.hpp"

namespace lrodom::eval {

inline constexpr double kQuaternionNormTolerance = 1e-3;

// Throws std::runtime_error "SOURCE:LINE: what is wrong" for a bad line.
Trajectory read_tum(std::istream& in, const std::string& source_name);

// Throws std::runtime_error naming the path if the file cannot be read, else as read_tum.
Trajectory read_tum_file(const std::string& path);

// Times with all nine decimals and numbers to 17 significant digits, so reading the output gives
// the same nanoseconds and doubles back.
void write_tum(std::ostream& out, const Trajectory& trajectory);
// One line of it, for writers that stream poses as they come (lrodomd's --tum-out).
void write_tum_pose(std::ostream& out, const StampedPose& pose);

}  // namespace lrodom::eval
