#include <gtest/gtest.h>

#include "tools/sim/runner/nmea_rmc.hpp"

namespace lrodom::sim {
namespace {

// The VLP-16 manual's example fix position, 40 deg 42.4087' N, 111 deg 53.8263' W.
const GeoReference kReference{40.0 + 42.4087 / 60.0, -(111.0 + 53.8263 / 60.0)};

TEST(NmeaRmc, StandingAtTheReference) {
  // 2026-06-01 10:00:00 UTC = 1780308000 s; checksum 0x61 worked out by hand (XOR of the body).
  const core::TimeNs t = 1'780'308'000LL * core::kNsPerSec + 400'000'000;  // fraction dropped
  EXPECT_EQ(nmea_rmc(t, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), kReference),
            "$GPRMC,100000,A,4042.4087,N,11153.8263,W,000.0,000.0,010626,,,A*61\r\n");
}

TEST(NmeaRmc, OffsetsSpeedAndCourse) {
  // One arc minute of latitude north (6378137 m * pi / 10800 = 1855.3248 m), 1000 m east, which
  // at this latitude is 0.6887 arc minutes of longitude (1000 / (R cos(lat0)) rad); 10 knots due
  // east (5.1444 m/s) is course 090. 2026-12-31 23:59:59 UTC = 1798761599 s.
  const core::TimeNs t = 1'798'761'599LL * core::kNsPerSec;
  const Eigen::Vector3d position(1000.0, 1855.3248465545596, 3.0);
  const Eigen::Vector3d velocity(10.0 * 1852.0 / 3600.0, 0.0, 0.0);
  EXPECT_EQ(nmea_rmc(t, position, velocity, kReference),
            "$GPRMC,235959,A,4043.4087,N,11153.1153,W,010.0,090.0,311226,,,A*67\r\n");
}

TEST(NmeaRmc, CourseCountsClockwiseFromNorth) {
  const Eigen::Vector3d west(-1.0, 0.0, 0.0);
  const Eigen::Vector3d south(0.0, -1.0, 0.0);
  const std::string w = nmea_rmc(0, Eigen::Vector3d::Zero(), west, kReference);
  const std::string s = nmea_rmc(0, Eigen::Vector3d::Zero(), south, kReference);
  EXPECT_NE(w.find(",270.0,"), std::string::npos) << w;
  EXPECT_NE(s.find(",180.0,"), std::string::npos) << s;
}

}  // namespace
}  // namespace lrodom::sim
