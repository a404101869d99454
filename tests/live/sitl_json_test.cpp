// ArduPilot SITL's JSON physics interface, against a client written from ArduPilot's protocol
// document (libraries/SITL/examples/JSON/readme.md): binary servo frames in, JSON state lines out.
// Not ArduPilot itself.

#include <arpa/inet.h>
#include <fcntl.h>
#include <netinet/in.h>
#include <poll.h>
#include <signal.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <regex>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "leeway/core/angles.hpp"
#include "leeway/live/sitl_json.hpp"
#include "support/files.hpp"
#include "support/temp_dir.hpp"

namespace {

using namespace leeway::live;
using leeway::core::deg2rad;
using leeway::core::rad2deg;
using Clock = std::chrono::steady_clock;
using namespace std::chrono_literals;

// A servo frame as ArduPilot packs it: little-endian magic, frame rate, frame count, PWM.
std::vector<unsigned char> frame_bytes(std::uint16_t magic, std::uint16_t rate, std::uint32_t count,
                                       const std::vector<std::uint16_t>& pwm) {
  std::vector<unsigned char> b;
  const auto put16 = [&](std::uint16_t v) {
    b.push_back(static_cast<unsigned char>(v & 0xFF));
    b.push_back(static_cast<unsigned char>(v >> 8));
  };
  put16(magic);
  put16(rate);
  for (int i = 0; i < 4; ++i) b.push_back(static_cast<unsigned char>((count >> (8 * i)) & 0xFF));
  for (auto p : pwm) put16(p);
  return b;
}

std::vector<std::uint16_t> servos(std::uint16_t steering, std::uint16_t sail, std::size_t n = 16) {
  std::vector<std::uint16_t> p(n, 1500);
  p[0] = steering;
  p[3] = sail;
  return p;
}

TEST(SitlJson, ParsesSixteenAndThirtyTwoChannelFrames) {
  std::string why;
  auto b = frame_bytes(kSitlMagic16, 50, 123456, servos(1900, 1100));
  ASSERT_EQ(b.size(), 40u);
  auto f = parse_servo_frame(b.data(), b.size(), why);
  ASSERT_TRUE(f) << why;
  EXPECT_EQ(f->frame_rate_hz, 50);
  EXPECT_EQ(f->frame_count, 123456u);
  EXPECT_EQ(f->pwm_us[0], 1900);
  EXPECT_EQ(f->pwm_us[3], 1100);
  b = frame_bytes(kSitlMagic32, 400, 7, servos(1500, 1500, 32));
  f = parse_servo_frame(b.data(), b.size(), why);
  ASSERT_TRUE(f) << why;
  EXPECT_EQ(f->pwm_us.size(), 32u);
  // Wrong magic, wrong size.
  b = frame_bytes(1234, 50, 1, servos(1500, 1500));
  EXPECT_FALSE(parse_servo_frame(b.data(), b.size(), why));
  b = frame_bytes(kSitlMagic16, 50, 1, servos(1500, 1500, 15));
  EXPECT_FALSE(parse_servo_frame(b.data(), b.size(), why));
  EXPECT_FALSE(parse_servo_frame(b.data(), 3, why));
}

TEST(SitlJson, ServosToLeewaysCommand) {
  std::string why;
  leeway::boat::Observation from_starboard;
  from_starboard.apparent_wind_angle_rad = deg2rad(50.0);
  const SitlMapping m;
  // Full right steering: the rudder turns the boat to starboard, Leeway's -35 deg.
  auto b = frame_bytes(kSitlMagic16, 50, 1, servos(2000, 1000));
  auto c = command_from_servos(*parse_servo_frame(b.data(), b.size(), why), m, from_starboard, why);
  ASSERT_TRUE(c) << why;
  EXPECT_NEAR(rad2deg(c->rudder_rad), -35.0, 1e-9);
  EXPECT_NEAR(rad2deg(c->sail_rad), 0.0, 1e-9);  // sheeted in
  // Half out, the wind from port: the boom 45 deg to starboard (negative).
  leeway::boat::Observation from_port;
  from_port.apparent_wind_angle_rad = deg2rad(-50.0);
  b = frame_bytes(kSitlMagic16, 50, 2, servos(1250, 1500));
  c = command_from_servos(*parse_servo_frame(b.data(), b.size(), why), m, from_port, why);
  ASSERT_TRUE(c) << why;
  EXPECT_NEAR(rad2deg(c->rudder_rad), 17.5, 1e-9);
  EXPECT_NEAR(rad2deg(c->sail_rad), -45.0, 1e-9);
  // A channel out of range, or not in the frame.
  b = frame_bytes(kSitlMagic16, 50, 3, servos(0, 1500));
  EXPECT_FALSE(command_from_servos(*parse_servo_frame(b.data(), b.size(), why), m, from_port, why));
  SitlMapping far = m;
  far.sail_channel = 20;
  b = frame_bytes(kSitlMagic16, 50, 3, servos(1500, 1500));
  EXPECT_FALSE(command_from_servos(*parse_servo_frame(b.data(), b.size(), why), far, from_port, why));
}

TEST(SitlJson, StateHasTheMandatoryFields) {
  leeway::boat::Observation o;
  o.t_s = 12.5;
  o.north_m = 3.0;
  o.east_m = -4.0;
  o.heading_rad = deg2rad(90.0);
  o.course_rad = deg2rad(90.0);
  o.speed_over_ground_mps = 2.0;
  o.surge_mps = 2.0;
  o.yaw_rate_rps = 0.1;
  o.apparent_wind_angle_rad = deg2rad(-40.0);
  o.apparent_wind_speed_mps = 6.0;
  const std::string line = sitl_state_json(o);
  ASSERT_TRUE(line.ends_with("\n"));
  const auto j = nlohmann::json::parse(line);
  EXPECT_DOUBLE_EQ(j["timestamp"].get<double>(), 12.5);
  EXPECT_EQ(j["position"], (nlohmann::json{3.0, -4.0, 0}));
  EXPECT_NEAR(j["velocity"][0].get<double>(), 0.0, 1e-9);
  EXPECT_NEAR(j["velocity"][1].get<double>(), 2.0, 1e-9);
  EXPECT_NEAR(j["attitude"][2].get<double>(), deg2rad(90.0), 1e-9);
  EXPECT_NEAR(j["imu"]["gyro"][2].get<double>(), 0.1, 1e-12);
  // Upright: gravity on -z; turning to starboard at 2 m/s: u r = 0.2 m/s^2 to the right.
  EXPECT_NEAR(j["imu"]["accel_body"][1].get<double>(), 0.2, 1e-9);
  EXPECT_NEAR(j["imu"]["accel_body"][2].get<double>(), -9.80665, 1e-9);
  EXPECT_NEAR(j["windvane"]["direction"].get<double>(), deg2rad(-40.0), 1e-9);
  EXPECT_DOUBLE_EQ(j["windvane"]["speed"].get<double>(), 6.0);
}

// The lockstep end to end: `leeway live` with live.sitl_port, a client that sends frames as
// ArduPilot would and reads the JSON replies, with the steering held full right.
TEST(SitlJson, LockstepClientSteersTheBoat) {
  leeway::testing::TempDir dir;
  const std::string path = dir.write("sitl.toml", R"(
[run]
duration_s = 3600.0
control_dt_s = 0.02
record_dt_s = 0.1
[initial]
heading_deg = 45.0
surge_mps = 2.0
[wind]
speed_10m_mps = 5.0
from_deg = 310.0
gusts = false
[controller]
type = "open_loop"
[live]
tcp_port = 0
command_udp_port = -1
sitl_port = 0
)");
  const std::string out = (dir.path() / "out").string();
  const pid_t pid = ::fork();
  if (pid == 0) {
    const int o = ::open((dir.path() / "stdout.txt").c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    ::dup2(o, 1);
    ::dup2(o, 2);
    ::execl(LEEWAY_BINARY, LEEWAY_BINARY, "live", path.c_str(), "--out", out.c_str(), nullptr);
    ::_exit(127);
  }
  const std::regex re(R"(SITL JSON physics on udp://127\.0\.0\.1:(\d+))");
  int port = 0;
  for (auto until = Clock::now() + 60s; Clock::now() < until && !port; std::this_thread::sleep_for(20ms)) {
    int status = 0;
    if (::waitpid(pid, &status, WNOHANG) == pid) FAIL() << leeway::testing::slurp(dir.path() / "stdout.txt");
    std::smatch m;
    const std::string text = leeway::testing::slurp(dir.path() / "stdout.txt");
    if (std::regex_search(text, m, re)) port = std::stoi(m[1]);
  }
  ASSERT_GT(port, 0) << leeway::testing::slurp(dir.path() / "stdout.txt");
  const int fd = ::socket(AF_INET, SOCK_DGRAM, 0);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_port = htons(static_cast<std::uint16_t>(port));
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  std::vector<nlohmann::json> states;
  for (std::uint32_t k = 1; k <= 1000; ++k) {  // 20 s at 50 Hz
    const auto b = frame_bytes(kSitlMagic16, 50, k, servos(2000, 1400));
    ::sendto(fd, b.data(), b.size(), 0, reinterpret_cast<sockaddr*>(&a), sizeof a);
    pollfd p{fd, POLLIN, 0};
    if (::poll(&p, 1, 10000) <= 0) break;  // a reply per frame; 10 s at most for a loaded machine
    char buf[4096];
    const ssize_t n = ::recv(fd, buf, sizeof buf, 0);
    if (n <= 0) break;
    states.push_back(nlohmann::json::parse(std::string(buf, static_cast<std::size_t>(n))));
  }
  ::close(fd);
  ::kill(pid, SIGINT);
  int status = 0;
  ::waitpid(pid, &status, 0);
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 130);
  ASSERT_EQ(states.size(), 1000u) << leeway::testing::slurp(dir.path() / "stdout.txt");
  // One control period per frame: the physics clock advances 0.02 s a reply.
  EXPECT_NEAR(states[0]["timestamp"].get<double>(), 0.02, 1e-9);
  EXPECT_NEAR(states.back()["timestamp"].get<double>(), 20.0, 1e-9);
  // Full right steering turns the boat to starboard: yaw rate positive, the heading past 090.
  EXPECT_GT(states.back()["imu"]["gyro"][2].get<double>(), 0.0);
  double turned = 0.0;
  for (std::size_t i = 1; i < states.size(); ++i)
    turned += leeway::core::wrap_pi(states[i]["attitude"][2].get<double>() - states[i - 1]["attitude"][2].get<double>());
  EXPECT_GT(rad2deg(turned), 45.0);
  EXPECT_NE(leeway::testing::slurp(dir.path() / "stdout.txt").find("SITL connected"), std::string::npos);
}

}  // namespace
