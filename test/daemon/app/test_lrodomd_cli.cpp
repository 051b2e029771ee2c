// lrodomd as its users run it, a child process: --check-config, the exit codes of bad usage, a
// bad configuration, a missing capture and an output that cannot be created; two replays giving
// the same bytes; SIGTERM in the middle of a paced replay (exit 0, a whole TUM file); a capture
// cut short (replayed to its end, the loss counted).

#include <gtest/gtest.h>
#include <sysexits.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <unistd.h>

#include "test/daemon/app/child_process.hpp"
#include "test/daemon/app/fake_notify_socket.hpp"
#include "test/support/has_text.hpp"
#include "test/support/loopback_dds.hpp"
#include "test/tools/sim/runner/check_scenario.hpp"
#include "tools/sim/scenario/scenario_loader.hpp"

namespace lrodom::daemon {
namespace {

// lrodomd publishes on DDS: loopback only, this process's own Discovery Tag, from the start.
[[maybe_unused]] const std::string& kDdsTag = lrodom::test::use_loopback_dds();

using std::chrono::seconds;
using test::ChildProcess;

std::string temp(const std::string& name) {
  return ::testing::TempDir() + "lrodomd-" + name + "-" + std::to_string(::getpid());
}

std::string read_file(const std::string& path) {
  std::ifstream in(path);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

void write_file(const std::string& path, const std::string& text) { std::ofstream(path) << text; }

// 12 s of `carpark`.
const sim::test::RunDir& run() {
  static const auto scenario = sim::load_scenario("carpark", {.seed = 2, .duration_s = 12.0});
  static const sim::test::RunDir dir(*scenario);
  return dir;
}

struct Result {
  int code;
  std::string output;
};

Result lrodomd(const std::vector<std::string>& args) {
  ChildProcess p(LRODOMD_PATH, args, temp("output"));
  EXPECT_TRUE(p.spawned());
  const std::optional<int> code = p.wait_for(seconds(120));
  EXPECT_TRUE(code.has_value()) << "still running";
  return {code.value_or(-1000), p.output()};
}

std::vector<std::string> replay_args(const std::string& tum) {
  return {"--config", run().file("lrodomd.yaml"), "--replay-pcap", run().file("lidar.pcap"),
          "--replay-candump", run().file("can.log"), "--tum-out", tum};
}

using lrodom::test::has;

// Every line a TUM pose: eight numbers, the last line ended.
bool whole_tum(const std::string& text) {
  if (text.empty() || text.back() != '\n') return false;
  std::istringstream lines(text);
  std::string line;
  while (std::getline(lines, line)) {
    std::istringstream fields(line);
    double v = 0.0;
    int n = 0;
    while (fields >> v) ++n;
    if (n != 8 || !fields.eof()) return false;
  }
  return true;
}

TEST(LrodomdCli, CheckConfigSaysOkOrNamesTheKeyWithExit78) {
  const Result ok = lrodomd({"--check-config", run().file("lrodomd.yaml")});
  EXPECT_EQ(ok.code, 0);
  EXPECT_TRUE(has(ok.output, "ok")) << ok.output;

  const Result documented = lrodomd({"--check-config", LRODOM_CONFIG_DIR "/lrodomd.yaml"});
  EXPECT_EQ(documented.code, 0) << documented.output;

  const std::string bad = temp("bad.yaml");
  write_file(bad, read_file(run().file("lrodomd.yaml")) + "runtime: {scan_budget_ms: -3}\n");
  const Result refused = lrodomd({"--check-config", bad});
  EXPECT_EQ(refused.code, EX_CONFIG);
  EXPECT_TRUE(has(refused.output, "runtime.scan_budget_ms: -3 is not allowed")) << refused.output;

  write_file(bad, read_file(run().file("lrodomd.yaml")) + "runtime: {rings: {imu_samples: 8}}\n");
  const Result small = lrodomd({"--check-config", bad});
  EXPECT_EQ(small.code, EX_CONFIG);
  EXPECT_TRUE(has(small.output, bad + ": runtime.rings.imu_samples: 8 is not allowed (at least 25"))
      << small.output;

  write_file(bad, read_file(run().file("lrodomd.yaml")) + "odometry: {metod: lidar}\n");
  const Result unknown = lrodomd({"--config", bad});
  EXPECT_EQ(unknown.code, EX_CONFIG);
  EXPECT_TRUE(has(unknown.output, "odometry.metod")) << unknown.output;
  std::filesystem::remove(bad);

  const Result missing = lrodomd({"--check-config", temp("absent.yaml")});
  EXPECT_EQ(missing.code, EX_CONFIG);
  EXPECT_TRUE(has(missing.output, "cannot be read")) << missing.output;
}

TEST(LrodomdCli, BadUsageMissingCapturesAndUnwritableOutputsHaveTheirExitCodes) {
  EXPECT_EQ(lrodomd({}).code, EX_USAGE);
  EXPECT_EQ(lrodomd({"--config"}).code, EX_USAGE);
  EXPECT_EQ(lrodomd({"--config", run().file("lrodomd.yaml"), "--replay-pcap", "x"}).code,
            EX_USAGE);
  EXPECT_EQ(lrodomd({"--config", run().file("lrodomd.yaml"), "--rate", "fast"}).code, EX_USAGE);
  const Result help = lrodomd({"--help"});
  EXPECT_EQ(help.code, 0);
  EXPECT_TRUE(has(help.output, "usage: lrodomd"));

  std::vector<std::string> args = replay_args(temp("x.tum"));
  args[3] = temp("absent.pcap");
  const Result no_pcap = lrodomd(args);
  EXPECT_EQ(no_pcap.code, EX_NOINPUT);
  EXPECT_TRUE(has(no_pcap.output, temp("absent.pcap"))) << no_pcap.output;

  const Result no_dir = lrodomd(replay_args(temp("no-such-dir") + "/out.tum"));
  EXPECT_EQ(no_dir.code, EX_CANTCREAT);
  EXPECT_TRUE(has(no_dir.output, "cannot be written")) << no_dir.output;
}

TEST(LrodomdCli, TwoReplaysGiveTheSameBytes) {
  const std::string a = temp("a.tum");
  const std::string b = temp("b.tum");
  const Result first = lrodomd(replay_args(a));
  const Result second = lrodomd(replay_args(b));
  EXPECT_EQ(first.code, 0) << first.output;
  EXPECT_EQ(second.code, 0) << second.output;
  const std::string text = read_file(a);
  EXPECT_TRUE(whole_tum(text));
  EXPECT_GT(std::count(text.begin(), text.end(), '\n'), 80);
  EXPECT_EQ(read_file(b), text);
  EXPECT_TRUE(has(first.output, "x real time")) << first.output;
  std::filesystem::remove(a);
  std::filesystem::remove(b);
}

// Whether any of `messages` contains `text`.
bool any_has(const std::vector<std::string>& messages, const std::string& text) {
  return std::any_of(messages.begin(), messages.end(),
                     [&](const std::string& m) { return has(m, text); });
}

// Started as systemd starts a Type=notify service with WatchdogSec=1s.
struct NotifiedDaemon {
  explicit NotifiedDaemon(const std::vector<std::string>& args, const std::string& name)
      : manager(temp(name + ".notify")),
        daemon((::setenv("WATCHDOG_USEC", "1000000", 1), LRODOMD_PATH), args,
               temp(name + "-output")) {
    ::unsetenv("WATCHDOG_USEC");
  }
  lrodom::test::FakeNotifySocket manager;
  ChildProcess daemon;
};

TEST(LrodomdCli, SigtermMidReplayExitsZeroWithAWholeFileTellingSystemdEachStep) {
  const std::string tum = temp("sigterm.tum");
  // A budget no build misses (a sanitizer's can take the core past the default's 50 ms): the
  // watchdog here is petted for the threads' progress alone.
  const std::string config = temp("sigterm.yaml");
  write_file(config, read_file(run().file("lrodomd.yaml")) + "runtime: {scan_budget_ms: 5000}\n");
  std::vector<std::string> args = replay_args(tum);
  args[1] = config;
  args.insert(args.end(), {"--rate", "1.0"});
  NotifiedDaemon n(args, "sigterm");
  ChildProcess& p = n.daemon;
  ASSERT_TRUE(p.spawned());
  const std::vector<std::string> start = n.manager.until("READY=1", seconds(30));
  ASSERT_TRUE(any_has(start, "READY=1\nSTATUS=odometry: initialising")) << p.output();
  // 12 s of data at the recorded pace: stop it after 7 s, once it has initialised and driven.
  // Meanwhile the watchdog is petted at half its 1 s timeout and the status follows the mode.
  std::vector<std::string> running;
  const auto until = std::chrono::steady_clock::now() + seconds(7);
  while (std::chrono::steady_clock::now() < until) {
    if (auto m = n.manager.next(std::chrono::milliseconds(100))) running.push_back(*m);
  }
  const auto pets = std::count(running.begin(), running.end(), "WATCHDOG=1");
  // The supervisor checks every 200 ms and pets once half the 1 s timeout has passed: a pet
  // every 0.6 s, 11 or 12 in 7 s; a loaded host's slower checks give fewer.
  EXPECT_GE(pets, 8) << p.output();
  EXPECT_TRUE(any_has(running, "STATUS=odometry: lidar;")) << p.output();
  ASSERT_FALSE(p.wait_for(std::chrono::milliseconds(0)).has_value()) << p.output();
  p.signal(SIGTERM);
  EXPECT_TRUE(any_has(n.manager.until("STOPPING=1", seconds(2)),
                      "STOPPING=1\nSTATUS=stopping on SIGTERM"));
  const std::optional<int> code = p.wait_for(seconds(2));
  ASSERT_TRUE(code.has_value()) << "not stopped within 2 s";
  EXPECT_EQ(*code, 0) << p.output();
  EXPECT_TRUE(has(p.output(), "stopping on SIGTERM")) << p.output();
  const std::string text = read_file(tum);
  EXPECT_TRUE(whole_tum(text));
  const auto lines = std::count(text.begin(), text.end(), '\n');
  EXPECT_GT(lines, 10);   // 5 s of poses after the 2 s of initialisation, less a margin
  EXPECT_LT(lines, 100);  // not the whole 12 s
  std::filesystem::remove(tum);
  std::filesystem::remove(config);
}

TEST(LrodomdCli, ACoreOverItsBudgetStopsPettingTheWatchdog) {
  // Every scan takes the core longer than 1 us: each supervisor check sees a new overrun.
  const std::string config = temp("overrun.yaml");
  write_file(config, read_file(run().file("lrodomd.yaml")) + "runtime: {scan_budget_ms: 0.001}\n");
  std::vector<std::string> args = replay_args(temp("overrun.tum"));
  args[1] = config;
  args.insert(args.end(), {"--rate", "1.0"});
  NotifiedDaemon n(args, "overrun");
  ASSERT_TRUE(n.daemon.spawned());
  ASSERT_TRUE(any_has(n.manager.until("READY=1", seconds(30)), "READY=1")) << n.daemon.output();
  // Once scans flow, the status counts the overruns; from then on no WATCHDOG=1 for 3 s.
  bool overran = false;
  const auto give_up = std::chrono::steady_clock::now() + seconds(10);
  while (!overran && std::chrono::steady_clock::now() < give_up) {
    const std::optional<std::string> m = n.manager.next(std::chrono::milliseconds(100));
    overran = m && has(*m, " over budget") && !has(*m, "; 0 over budget");
  }
  ASSERT_TRUE(overran) << n.daemon.output();
  std::vector<std::string> later;
  const auto until = std::chrono::steady_clock::now() + seconds(3);
  while (std::chrono::steady_clock::now() < until) {
    if (auto m = n.manager.next(std::chrono::milliseconds(100))) later.push_back(*m);
  }
  EXPECT_FALSE(any_has(later, "WATCHDOG=1")) << n.daemon.output();
  EXPECT_TRUE(any_has(later, "STATUS=")) << "the status goes on";
  n.daemon.signal(SIGTERM);
  EXPECT_EQ(n.daemon.wait_for(seconds(2)), 0) << n.daemon.output();
  std::filesystem::remove(config);
  std::filesystem::remove(temp("overrun.tum"));
}

TEST(LrodomdCli, ACaptureCutShortIsReplayedToItsEndAndTheLossCounted) {
  const std::string cut = temp("cut.pcap");
  std::filesystem::copy_file(run().file("lidar.pcap"), cut,
                             std::filesystem::copy_options::overwrite_existing);
  // Half the file, ending in the middle of a record.
  std::filesystem::resize_file(cut, std::filesystem::file_size(cut) / 2 + 37);
  const std::string tum = temp("cut.tum");
  std::vector<std::string> args = replay_args(tum);
  args[3] = cut;
  const Result r = lrodomd(args);
  EXPECT_EQ(r.code, 0) << r.output;
  EXPECT_TRUE(whole_tum(read_file(tum)));
  EXPECT_TRUE(has(r.output, "lidar capture: the file ends inside a record: 1 more (1 in all)"))
      << r.output;
  // The LiDAR ends half-way; the IMU (200 Hz) and the radar go on to the log's end.
  EXPECT_TRUE(has(r.output, "2400 IMU samples")) << r.output;
  std::filesystem::remove(cut);
  std::filesystem::remove(tum);
}

// The simulated run's configuration, its LiDAR on loopback ports of its own (no sensor sends
// there; tests running side by side each have theirs).
std::string live_config(const std::string& name) {
  const std::string path = temp(name + ".yaml");
  std::string text = read_file(run().file("lrodomd.yaml"));
  const int port = 20000 + 2 * (::getpid() % 10000);
  const auto replace = [&](const std::string& from, const std::string& to) {
    text.replace(text.find(from), from.size(), to);
  };
  replace("data_port: 2368", "data_port: " + std::to_string(port));
  replace("position_port: 8308", "position_port: " + std::to_string(port + 1));
  replace("  lidar:\n", "  lidar:\n    bind_address: 127.0.0.1\n");
  write_file(path, text);
  return path;
}

TEST(LrodomdCli, ASilentLidarHoldsNothingBackAndTheDaemonStaysUp) {
  const std::string config = live_config("silent");
  ChildProcess p(LRODOMD_PATH, {"--config", config, "--can-from-candump", run().file("can.log")},
                 temp("silent-output"));
  ASSERT_TRUE(p.spawned());
  std::this_thread::sleep_for(seconds(3));
  ASSERT_FALSE(p.wait_for(std::chrono::milliseconds(0)).has_value()) << p.output();
  p.signal(SIGINT);
  const std::optional<int> code = p.wait_for(seconds(2));
  ASSERT_TRUE(code.has_value());
  EXPECT_EQ(*code, 0) << p.output();
  const std::string out = p.output();
  EXPECT_TRUE(has(out, "stopping on SIGINT")) << out;
  EXPECT_TRUE(has(out, "0 scans")) << out;
  // Said once, with what it costs; the radar and the IMU (the log, played as a live bus) are not.
  EXPECT_TRUE(has(out, "lidar: nothing for 0.")) << out;
  EXPECT_TRUE(has(out, "no scans, so no poses until it is back")) << out;
  EXPECT_FALSE(has(out, "radar: nothing for")) << out;
  EXPECT_FALSE(has(out, "imu: nothing for")) << out;
  // 3 s of the 200 Hz IMU went through the core although no LiDAR scan ever came.
  const auto at = out.find(" IMU samples");
  ASSERT_NE(at, std::string::npos) << out;
  const std::size_t begin = out.rfind(' ', at - 1) + 1;
  EXPECT_GT(std::stoi(out.substr(begin, at - begin)), 400) << out;
  std::filesystem::remove(config);
}

TEST(LrodomdCli, AMissingCanInterfaceIsRetriedAndReportedWithoutAnExit) {
  const std::string config = live_config("nocan");
  ChildProcess p(LRODOMD_PATH, {"--config", config}, temp("nocan-output"));
  ASSERT_TRUE(p.spawned());
  std::this_thread::sleep_for(seconds(3));
  ASSERT_FALSE(p.wait_for(std::chrono::milliseconds(0)).has_value()) << p.output();
  p.signal(SIGTERM);
  const std::optional<int> code = p.wait_for(seconds(2));
  ASSERT_TRUE(code.has_value());
  EXPECT_EQ(*code, 0) << p.output();
  // can0 is not there (and on this kernel SocketCAN itself is missing): the bus is down.
  EXPECT_TRUE(has(p.output(), "can: bus down, attempts to reopen it (with backoff)")) << p.output();
  std::filesystem::remove(config);
}

}  // namespace
}  // namespace lrodom::daemon
