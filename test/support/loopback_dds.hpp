#pragma once
// Tests that join DDS, in process or through a child they start, call use_loopback_dds() first:
// Cyclone then runs on the project's loopback-only configuration (config/cyclonedds.xml, which
// this sets as CYCLONEDDS_URI, so that discovery never leaves through a real interface), with a
// Discovery Tag of this process's own (LRODOM_DDS_TAG), so that tests running in parallel never
// see each other's samples. Children inherit both.

#include <unistd.h>

#include <cstdlib>
#include <string>

namespace lrodom::test {

// Returns the tag. Call it before the process's first DDS entity: Cyclone reads the environment
// when it creates a domain.
inline const std::string& use_loopback_dds() {
  static const std::string tag = [] {
    std::string t = "lrodom-test-" + std::to_string(::getpid());
    ::setenv("CYCLONEDDS_URI", "file://" LRODOM_CYCLONE_XML, 1);
    ::setenv("LRODOM_DDS_TAG", t.c_str(), 1);
    return t;
  }();
  return tag;
}

}  // namespace lrodom::test
