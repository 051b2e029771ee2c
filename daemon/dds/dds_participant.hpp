#pragma once
// lrodomd's DDS participant (Cyclone DDS, C API). The domain and the configuration follow what
// ROS 2 users expect: the config's domain id, else ROS_DOMAIN_ID, else 0; the config's Cyclone
// XML file, else CYCLONEDDS_URI (Cyclone reads it itself), else Cyclone's defaults.

#include <dds/dds.h>

#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>

#include "daemon/config/dds_config.hpp"

namespace lrodom::daemon {

// A DDS call that failed: what was asked and Cyclone's reason.
class DdsError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Returns `rc` when it is not an error, else throws DdsError "WHAT: REASON".
dds_return_t check_dds(dds_return_t rc, const std::string& what);

// The domain id to join: `configured`, else ROS_DOMAIN_ID's value, else 0. Throws DdsError for an
// ROS_DOMAIN_ID that is not a number in 0..kMaxDomainId.
std::uint32_t resolve_domain_id(const std::optional<std::uint32_t>& configured,
                                const char* ros_domain_id_env);

class DdsParticipant {
 public:
  // Throws DdsError naming the domain and the configuration when Cyclone refuses them (a bad
  // XML, a file that cannot be read, no usable network interface).
  explicit DdsParticipant(const DdsConfig& config);
  ~DdsParticipant();
  DdsParticipant(const DdsParticipant&) = delete;
  DdsParticipant& operator=(const DdsParticipant&) = delete;

  dds_entity_t handle() const noexcept { return participant_; }
  std::uint32_t domain_id() const noexcept { return domain_id_; }
  // What configured it, for the start-up log: the file, CYCLONEDDS_URI, or Cyclone's defaults.
  const std::string& configuration() const noexcept { return configuration_; }

 private:
  std::uint32_t domain_id_ = 0;
  std::string configuration_;
  dds_entity_t domain_ = 0;  // only when the config names an XML file
  dds_entity_t participant_ = 0;
};

}  // namespace lrodom::daemon
