#include "daemon/dds/dds_participant.hpp"

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "daemon/config/yaml_map.hpp"

namespace lrodom::daemon {

dds_return_t check_dds(dds_return_t rc, const std::string& what) {
  if (rc < 0) throw DdsError(what + ": " + dds_strretcode(rc));
  return rc;
}

std::uint32_t resolve_domain_id(const std::optional<std::uint32_t>& configured,
                                const char* ros_domain_id_env) {
  if (configured) return *configured;
  if (ros_domain_id_env == nullptr || *ros_domain_id_env == '\0') return 0;
  const std::optional<std::uint64_t> id = parse_unsigned(ros_domain_id_env);
  if (!id || *id > kMaxDomainId) {
    throw DdsError(std::string("ROS_DOMAIN_ID=") + ros_domain_id_env +
                   " is not a domain id (0.." + std::to_string(kMaxDomainId) + ")");
  }
  return static_cast<std::uint32_t>(*id);
}

DdsParticipant::DdsParticipant(const DdsConfig& config)
    : domain_id_(resolve_domain_id(config.domain_id, std::getenv("ROS_DOMAIN_ID"))) {
  const char* uri = std::getenv("CYCLONEDDS_URI");
  if (!config.cyclone_xml.empty()) {
    // Cyclone says only that the configuration failed; a missing file deserves its own words.
    if (!std::ifstream(config.cyclone_xml)) {
      throw DdsError("dds.cyclone_xml: " + config.cyclone_xml + " cannot be read");
    }
    configuration_ = config.cyclone_xml;
    // An explicit domain configuration takes the place of CYCLONEDDS_URI for this domain.
    const std::string file_uri =
        "file://" + std::filesystem::absolute(config.cyclone_xml).string();
    domain_ = check_dds(dds_create_domain(domain_id_, file_uri.c_str()),
                        "DDS domain " + std::to_string(domain_id_) + " from " + configuration_);
  } else {
    configuration_ = uri != nullptr && *uri != '\0' ? std::string("CYCLONEDDS_URI=") + uri
                                                    : std::string("Cyclone DDS's defaults");
  }
  const dds_entity_t p = dds_create_participant(domain_id_, nullptr, nullptr);
  if (p < 0) {
    if (domain_ > 0) dds_delete(domain_);
    check_dds(p, "DDS participant on domain " + std::to_string(domain_id_) + " (" +
                     configuration_ + ")");
  }
  participant_ = p;
}

DdsParticipant::~DdsParticipant() {
  // Deleting the domain deletes its participant; without one, the participant goes alone.
  dds_delete(domain_ > 0 ? domain_ : participant_);
}

}  // namespace lrodom::daemon
