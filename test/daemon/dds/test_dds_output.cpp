// lrodomd's DDS writers, in process on loopback: a reader with ROS 2's QoS matches them under
// ROS 2's names and types and receives a valid output's odometry and transform with the
// configured frames, and nothing for an output without a pose; the domain follows the config,
// then ROS_DOMAIN_ID, then 0; a Cyclone XML that is missing or broken is a clear error.

#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>
#include <fstream>
#include <thread>

#include "daemon/dds/dds_output.hpp"
#include "daemon/dds/ros_messages.hpp"
#include "daemon/dds/ros_qos.hpp"
#include "daemon/dds/ros_topics.hpp"
#include "test/support/has_text.hpp"
#include "test/support/loopback_dds.hpp"
#include "test/support/wait_for.hpp"

namespace lrodom::daemon {
namespace {

using lrodom::test::has;
using namespace std::chrono_literals;

// A reader of one topic on a participant of its own, as another program would have.
template <typename T>
class Reader {
 public:
  Reader(const DdsConfig& config, const dds_topic_descriptor_t& type, const char* name,
         const Qos& qos)
      : participant_(config) {
    const dds_entity_t topic =
        check_dds(dds_create_topic(participant_.handle(), &type, name, qos.get(), nullptr), name);
    reader_ = check_dds(dds_create_reader(participant_.handle(), topic, qos.get(), nullptr), name);
  }

  // Hands each sample that arrives to `use` (while Cyclone lends it), until `n` have, at most
  // for `limit`; returns how many did.
  template <typename Use>
  std::size_t take(std::size_t n, std::chrono::seconds limit, Use use) {
    std::size_t got = 0;
    lrodom::test::wait_for(
        [&] {
          void* samples[8] = {};
          dds_sample_info_t infos[8];
          const dds_return_t k = dds_take(reader_, samples, infos, 8, 8);
          for (dds_return_t i = 0; i < k; ++i) {
            if (!infos[i].valid_data) continue;
            use(*static_cast<const T*>(samples[i]));
            ++got;
          }
          if (k > 0) dds_return_loan(reader_, samples, k);
          return got >= n;
        },
        limit);
    return got;
  }

 private:
  DdsParticipant participant_;
  dds_entity_t reader_ = 0;
};

core::LioOutput output(core::TimeNs t, double x) {
  core::LioOutput out;
  out.valid = true;
  out.time_ns = t;
  out.position = {x, 0.0, 0.0};
  return out;
}

TEST(DdsOutput, RosReadersReceiveEachPosesOdometryAndTransform) {
  lrodom::test::use_loopback_dds();
  DdsConfig config;
  config.odom_frame = "odom_test";
  config.base_frame = "body_test";
  DdsOutput writer(config);
  Reader<nav_msgs_msg_dds__Odometry_> odometry(config, nav_msgs_msg_dds__Odometry__desc,
                                               kOdometryTopic, ros_default_qos());
  Reader<tf2_msgs_msg_dds__TFMessage_> tf(config, tf2_msgs_msg_dds__TFMessage__desc, kTfTopic,
                                          ros_tf_qos());
  ASSERT_TRUE(lrodom::test::wait_for([&] { return writer.matched_readers() == 2; }, 10s));

  DdsOutputStats stats;
  core::LioOutput initialising = output(1'000'000'000, 9.0);
  initialising.valid = false;
  writer.publish(initialising, stats);  // no pose: nothing goes out
  writer.publish(output(2'000'000'000, 1.5), stats);
  writer.publish(output(2'100'000'000, 1.75), stats);
  EXPECT_EQ(stats.odometry_written, 2u);
  EXPECT_EQ(stats.transforms_written, 2u);
  EXPECT_EQ(stats.write_errors, 0u);
  EXPECT_TRUE(writer.wait_for_acknowledgements(DDS_SECS(5)));

  std::vector<eval::StampedPose> poses;
  std::vector<std::string> frames;
  EXPECT_EQ(odometry.take(2, 10s,
                          [&](const nav_msgs_msg_dds__Odometry_& m) {
                            poses.push_back(pose_of(m));
                            frames.emplace_back(m.header_.frame_id_);
                            frames.emplace_back(m.child_frame_id_);
                          }),
            2u);
  ASSERT_EQ(poses.size(), 2u);
  EXPECT_EQ(frames[0], "odom_test");
  EXPECT_EQ(frames[1], "body_test");
  EXPECT_EQ(poses[0].time_ns, 2'000'000'000);
  EXPECT_EQ(poses[0].position.x(), 1.5);
  EXPECT_EQ(poses[1].position.x(), 1.75);

  std::vector<std::string> transforms;
  EXPECT_EQ(tf.take(2, 10s,
                    [&](const tf2_msgs_msg_dds__TFMessage_& m) {
                      ASSERT_EQ(m.transforms_._length, 1u);
                      const auto& t = m.transforms_._buffer[0];
                      transforms.push_back(std::string(t.header_.frame_id_) + "->" +
                                           t.child_frame_id_ + " x " +
                                           std::to_string(t.transform_.translation_.x_));
                    }),
            2u);
  EXPECT_EQ(transforms, (std::vector<std::string>{"odom_test->body_test x 1.500000",
                                                  "odom_test->body_test x 1.750000"}));
}

TEST(DdsParticipant, DomainFromTheConfigThenRosDomainIdThenZero) {
  EXPECT_EQ(resolve_domain_id(7u, "12"), 7u);
  EXPECT_EQ(resolve_domain_id(std::nullopt, "12"), 12u);
  EXPECT_EQ(resolve_domain_id(std::nullopt, nullptr), 0u);
  EXPECT_EQ(resolve_domain_id(std::nullopt, ""), 0u);
  try {
    resolve_domain_id(std::nullopt, "233");
    ADD_FAILURE() << "accepted";
  } catch (const DdsError& e) {
    EXPECT_TRUE(has(e.what(), "ROS_DOMAIN_ID=233 is not a domain id (0..232)")) << e.what();
  }
  EXPECT_THROW(resolve_domain_id(std::nullopt, "one"), DdsError);
}

TEST(DdsParticipant, MissingOrBrokenXmlIsNamed) {
  lrodom::test::use_loopback_dds();
  DdsConfig config;
  config.cyclone_xml = ::testing::TempDir() + "absent-cyclonedds.xml";
  try {
    DdsParticipant p(config);
    ADD_FAILURE() << "accepted";
  } catch (const DdsError& e) {
    EXPECT_TRUE(has(e.what(), "dds.cyclone_xml: " + config.cyclone_xml + " cannot be read"))
        << e.what();
  }
  config.cyclone_xml = ::testing::TempDir() + "broken-cyclonedds.xml";
  std::ofstream(config.cyclone_xml) << "<CycloneDDS><Domain><General><Bogus/></General>";
  config.domain_id = 3;
  try {
    DdsParticipant p(config);
    ADD_FAILURE() << "accepted";
  } catch (const DdsError& e) {
    EXPECT_TRUE(has(e.what(), "DDS domain 3 from " + config.cyclone_xml)) << e.what();
  }
  std::remove(config.cyclone_xml.c_str());
}

}  // namespace
}  // namespace lrodom::daemon
