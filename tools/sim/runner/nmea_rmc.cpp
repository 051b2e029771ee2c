#include "tools/sim/runner/nmea_rmc.hpp"

#include <cmath>
#include <cstdio>
#include <ctime>
#include <numbers>

namespace lrodom::sim {
namespace {

constexpr double kEarthRadiusM = 6'378'137.0;  // WGS 84 semi-major axis
constexpr double kKnotsPerMps = 3600.0 / 1852.0;

// Degrees as NMEA's d..dmm.mmmm with a hemisphere letter.
std::string degrees_minutes(double deg, int degree_digits, char positive, char negative) {
  const char hemisphere = deg >= 0.0 ? positive : negative;
  const double a = std::abs(deg);
  int whole = static_cast<int>(a);
  double minutes = (a - whole) * 60.0;
  // Round to the printed 4 decimals here so that 59.99995 becomes the next whole degree.
  minutes = std::round(minutes * 1e4) / 1e4;
  if (minutes >= 60.0) {
    minutes -= 60.0;
    ++whole;
  }
  char text[32];
  std::snprintf(text, sizeof text, "%0*d%07.4f,%c", degree_digits, whole, minutes, hemisphere);
  return text;
}

}  // namespace

std::string nmea_rmc(core::TimeNs utc_ns, const Eigen::Vector3d& position,
                     const Eigen::Vector3d& velocity, const GeoReference& reference) {
  const double lat0 = reference.latitude_deg * std::numbers::pi / 180.0;
  const double lat =
      reference.latitude_deg + position.y() / kEarthRadiusM * 180.0 / std::numbers::pi;
  const double lon = reference.longitude_deg +
                     position.x() / (kEarthRadiusM * std::cos(lat0)) * 180.0 / std::numbers::pi;
  const double speed_knots = std::hypot(velocity.x(), velocity.y()) * kKnotsPerMps;
  double course = std::atan2(velocity.x(), velocity.y()) * 180.0 / std::numbers::pi;
  if (course < 0.0) course += 360.0;

  const std::time_t seconds = static_cast<std::time_t>(utc_ns / core::kNsPerSec);
  std::tm utc{};
  gmtime_r(&seconds, &utc);
  char body[128];
  std::snprintf(body, sizeof body, "GPRMC,%02d%02d%02d,A,%s,%s,%05.1f,%05.1f,%02d%02d%02d,,,A",
                utc.tm_hour, utc.tm_min, utc.tm_sec, degrees_minutes(lat, 2, 'N', 'S').c_str(),
                degrees_minutes(lon, 3, 'E', 'W').c_str(), speed_knots, course, utc.tm_mday,
                utc.tm_mon + 1, utc.tm_year % 100);
  unsigned checksum = 0;
  for (const char* c = body; *c != '\0'; ++c) checksum ^= static_cast<unsigned char>(*c);
  char sentence[160];
  std::snprintf(sentence, sizeof sentence, "$%s*%02X\r\n", body, checksum);
  return sentence;
}

}  // namespace lrodom::sim
