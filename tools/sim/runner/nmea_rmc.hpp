#pragma once
// The GPRMC sentence a GNSS receiver feeds the VLP-16, which copies it into its position packets:
//
//   $GPRMC,hhmmss,A,ddmm.mmmm,N,dddmm.mmmm,E,sss.s,ccc.c,ddmmyy,,,A*hh\r\n
//
// UTC time and date, status A (valid), latitude and longitude in degrees and decimal minutes,
// speed over ground in knots, course over ground in degrees clockwise from true north, no
// magnetic variation, mode A (autonomous), and the checksum: the XOR of the characters between
// '$' and '*', in two upper-case hex digits (NMEA 0183).
//
// The world frame is taken as east-north-up about a reference point (x east, y north), and
// positions are converted on a local tangent plane: at the few hundred metres of a scenario the
// error is far below a receiver's own.

#include <Eigen/Core>
#include <string>

#include "core/common/time.hpp"

namespace lrodom::sim {

struct GeoReference {
  double latitude_deg = 0.0;
  double longitude_deg = 0.0;
};

// `utc_ns`: the fix time (whole seconds are printed); `position` and `velocity` in the world
// frame.
std::string nmea_rmc(core::TimeNs utc_ns, const Eigen::Vector3d& position,
                     const Eigen::Vector3d& velocity, const GeoReference& reference);

}  // namespace lrodom::sim
