// `leeway live` end to end, with real consumers on 127.0.0.1: gpsd reading the TCP stream and
// gpspipe reporting its fixes, gpsdecode taking every sentence, an external helm over UDP, ten TCP
// clients at once, and SIGINT leaving complete files. Every port is chosen free at run time, every
// wait is bounded; the runs go at 20 x real time so that the whole file takes about 30 s.

#include <arpa/inet.h>
#include <fcntl.h>
#include <netinet/in.h>
#include <poll.h>
#include <signal.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <cmath>
#include <filesystem>
#include <map>
#include <optional>
#include <regex>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "leeway/geo/local_frame.hpp"
#include "leeway/live/nmea.hpp"
#include "support/files.hpp"
#include "support/temp_dir.hpp"

namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;
using leeway::testing::slurp;
using namespace std::chrono_literals;

constexpr double kStartEpoch = 1782036000.0;  // 2026-06-21T10:00:00Z, as in the scenario below
constexpr double kLat0 = 54.38, kLon0 = 10.19;

// A steady beam reach (no gusts: nothing random), the PD autopilot on 045 until told otherwise.
std::string scenario(double watchdog_s = 60.0) {
  return R"(
[run]
duration_s = 3600.0
dt_s = 0.01
control_dt_s = 0.1
record_dt_s = 0.5
seed = 3

[initial]
heading_deg = 45.0
surge_mps = 2.5

[wind]
speed_10m_mps = 5.0
from_deg = 310.0
gusts = false

[controller]
type = "pd_heading"
heading_deg = 45.0

[geo]
origin_lat_deg = 54.38
origin_lon_deg = 10.19
start_utc = "2026-06-21T10:00:00Z"

[live]
tcp_port = 0
command_udp_port = 0
depth_m = 8.5
magnetic_variation_deg = 2.0
watchdog_s = )" + std::to_string(watchdog_s) + "\n";
}

// The program's path: on PATH, or in /usr/sbin or /sbin (gpsd's home, not on every user's PATH);
// empty when absent.
std::string find_program(const std::string& name) {
  if (const char* path = std::getenv("PATH")) {
    std::stringstream dirs(path);
    for (std::string d; std::getline(dirs, d, ':');)
      if (!d.empty() && ::access((d + "/" + name).c_str(), X_OK) == 0) return d + "/" + name;
  }
  for (const char* d : {"/usr/sbin/", "/sbin/", "/usr/bin/"})
    if (::access((d + name).c_str(), X_OK) == 0) return d + name;
  return {};
}
bool have(const char* program) { return !find_program(program).empty(); }

// .ci/run sets LEEWAY_REQUIRE_GPSD=1: there a missing gpsd fails the test instead of skipping it.
bool gpsd_required() {
  const char* v = std::getenv("LEEWAY_REQUIRE_GPSD");
  return v && std::string(v) == "1";
}

// A TCP port that was free a moment ago (for gpsd, which is told its port).
int free_port() {
  const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  ::bind(fd, reinterpret_cast<sockaddr*>(&a), sizeof a);
  socklen_t len = sizeof a;
  ::getsockname(fd, reinterpret_cast<sockaddr*>(&a), &len);
  ::close(fd);
  return ntohs(a.sin_port);
}

// A child process, its stdout and stderr in files; killed (SIGKILL) if still running at the end.
class Child {
 public:
  Child(const std::vector<std::string>& argv, const fs::path& dir, const std::string& name)
      : out_(dir / (name + ".out")), err_(dir / (name + ".err")) {
    pid_ = ::fork();
    if (pid_ == 0) {
      if (::chdir(dir.c_str()) != 0) ::_exit(127);
      const int o = ::open(out_.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
      const int e = ::open(err_.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
      ::dup2(o, 1);
      ::dup2(e, 2);
      std::vector<char*> args;
      for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
      args.push_back(nullptr);
      ::execvp(args[0], args.data());
      ::_exit(127);
    }
  }
  ~Child() {
    if (pid_ > 0 && !done_) {
      ::kill(pid_, SIGKILL);
      ::waitpid(pid_, nullptr, 0);
    }
  }
  // Signals the child and waits at most `limit` for it (then SIGKILL); its exit code, or
  // 1000 + the signal that ended it.
  int stop(int sig, std::chrono::seconds limit = 60s) {
    ::kill(pid_, sig);
    const auto give_up = Clock::now() + limit;
    int status = 0;
    while (::waitpid(pid_, &status, WNOHANG) == 0) {
      if (Clock::now() > give_up) {
        ::kill(pid_, SIGKILL);
        ::waitpid(pid_, &status, 0);
        break;
      }
      std::this_thread::sleep_for(20ms);
    }
    done_ = true;
    return WIFEXITED(status) ? WEXITSTATUS(status) : 1000 + WTERMSIG(status);
  }
  std::string out() const { return slurp(out_); }
  std::string err() const { return slurp(err_); }

 private:
  pid_t pid_ = -1;
  bool done_ = false;
  fs::path out_, err_;
};

// `leeway live` on the scenario above at `speed`, and the ports it printed.
struct Live {
  std::unique_ptr<Child> child;
  int tcp_port = 0, udp_port = 0;
};

Live start_live(const leeway::testing::TempDir& dir, double speed, double watchdog_s = 60.0) {
  const std::string path = dir.write("live.toml", scenario(watchdog_s));
  Live l;
  l.child = std::make_unique<Child>(
      std::vector<std::string>{LEEWAY_BINARY, "live", path, "--out", (dir.path() / "out").string(), "--speed",
                               std::to_string(speed)},
      dir.path(), "leeway");
  const std::regex tcp(R"(tcp://127\.0\.0\.1:(\d+))"), udp(R"(udp://127\.0\.0\.1:(\d+))");
  // The serving line; a minute at most (a loaded machine, a sanitizer build).
  const auto give_up = Clock::now() + 60s;
  while (Clock::now() < give_up) {
    const std::string out = l.child->out();
    std::smatch m, u;
    if (std::regex_search(out, m, tcp) && std::regex_search(out, u, udp)) {
      l.tcp_port = std::stoi(m[1]);
      l.udp_port = std::stoi(u[1]);
      break;
    }
    std::this_thread::sleep_for(20ms);
  }
  return l;
}

int connect_tcp(int port) {
  const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_port = htons(static_cast<std::uint16_t>(port));
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  if (::connect(fd, reinterpret_cast<sockaddr*>(&a), sizeof a) != 0) {
    ::close(fd);
    return -1;
  }
  return fd;
}

void send_udp(int port, const std::string& text) {
  const int fd = ::socket(AF_INET, SOCK_DGRAM, 0);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_port = htons(static_cast<std::uint16_t>(port));
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  ::sendto(fd, text.data(), text.size(), 0, reinterpret_cast<sockaddr*>(&a), sizeof a);
  ::close(fd);
}

// Reads the sockets for `how_long` (or until each has `enough` bytes).
std::vector<std::string> read_all(const std::vector<int>& fds, std::chrono::milliseconds how_long,
                                  std::size_t enough = SIZE_MAX) {
  std::vector<std::string> got(fds.size());
  const auto until = Clock::now() + how_long;
  while (Clock::now() < until) {
    std::vector<pollfd> p;
    for (int fd : fds) p.push_back({fd, POLLIN, 0});
    if (::poll(p.data(), p.size(), 50) <= 0) continue;
    bool all = true;
    for (std::size_t i = 0; i < fds.size(); ++i) {
      if (p[i].revents & POLLIN) {
        char buf[8192];
        const ssize_t n = ::recv(fds[i], buf, sizeof buf, 0);
        if (n > 0) got[i].append(buf, static_cast<std::size_t>(n));
      }
      all = all && got[i].size() >= enough;
    }
    if (all) break;
  }
  return got;
}

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);) {
    if (!l.empty() && l.back() == '\r') l.pop_back();
    if (!l.empty()) out.push_back(l);
  }
  return out;
}

// trajectory.csv as rows of named columns.
std::vector<std::map<std::string, double>> read_csv(const fs::path& p) {
  const auto lines = lines_of(slurp(p));
  std::vector<std::map<std::string, double>> rows;
  if (lines.empty()) return rows;
  std::vector<std::string> names;
  std::stringstream h(lines[0]);
  for (std::string c; std::getline(h, c, ',');) names.push_back(c);
  for (std::size_t i = 1; i < lines.size(); ++i) {
    std::map<std::string, double> row;
    std::stringstream s(lines[i]);
    std::size_t k = 0;
    for (std::string c; std::getline(s, c, ',') && k < names.size(); ++k) row[names[k]] = std::stod(c);
    EXPECT_EQ(k, names.size()) << "row " << i << " is cut short: " << lines[i];
    rows.push_back(row);
  }
  return rows;
}

// Parses gpsd's "2026-06-21T10:00:12.000Z" into seconds since the start of the run.
double run_time(const std::string& iso) {
  const int h = std::stoi(iso.substr(11, 2)), m = std::stoi(iso.substr(14, 2));
  const double s = std::stod(iso.substr(17, iso.size() - 18));
  return (h - 10) * 3600.0 + m * 60.0 + s;
}

// Ends the run with SIGINT and checks that its files are complete: exit 130, summary.json saying
// "interrupted" beside a trajectory whose every row is whole.
std::vector<std::map<std::string, double>> stop_and_check(Live& l, const leeway::testing::TempDir& dir) {
  const int code = l.child->stop(SIGINT);
  EXPECT_EQ(code, 130) << l.child->out() << l.child->err();
  const fs::path out = dir.path() / "out";
  EXPECT_TRUE(fs::exists(out / "summary.json")) << l.child->err();
  EXPECT_TRUE(fs::exists(out / "trajectory.csv"));
  if (!fs::exists(out / "summary.json")) return {};
  const auto j = nlohmann::json::parse(slurp(out / "summary.json"));
  EXPECT_EQ(j.value("status", ""), "interrupted");
  EXPECT_TRUE(j.contains("live"));
  const auto rows = read_csv(out / "trajectory.csv");
  EXPECT_FALSE(rows.empty());
  if (!rows.empty()) {
    EXPECT_NEAR(rows.back().at("t_s"), j["interrupted"]["t_s"].get<double>(), 1e-9);
    EXPECT_NEAR(rows.back().at("north_m"), j["final"]["north_m"].get<double>(), 1e-3);
  }
  for (const auto& f : fs::directory_iterator(out))  // no temporaries left behind
    EXPECT_TRUE(f.path().filename() == "summary.json" || f.path().filename() == "trajectory.csv" ||
                f.path().filename().string().starts_with(".leeway"))
        << f.path();
  return rows;
}

TEST(LiveCli, GpsdReportsFixesMatchingTheTrajectory) {
  if (!have("gpsd") || !have("gpspipe")) {
    if (gpsd_required()) FAIL() << "gpsd or gpspipe not installed and LEEWAY_REQUIRE_GPSD=1";
    GTEST_SKIP() << "gpsd or gpspipe not installed (Debian gpsd, gpsd-clients)";
  }
  leeway::testing::TempDir dir;
  Live l = start_live(dir, 20.0);
  ASSERT_GT(l.tcp_port, 0) << l.child->out() << l.child->err();
  // gpsd reads Leeway's stream as a TCP device; gpspipe reads gpsd.
  const int gpsd_port = free_port();
  Child gpsd({find_program("gpsd"), "-N", "-n", "-S", std::to_string(gpsd_port), "-F", (dir.path() / "gpsd.sock").string(),
              "tcp://127.0.0.1:" + std::to_string(l.tcp_port)},
             dir.path(), "gpsd");
  std::this_thread::sleep_for(500ms);
  Child pipe({"timeout", "60", find_program("gpspipe"), "-w", "-n", "400", "127.0.0.1:" + std::to_string(gpsd_port)}, dir.path(),
             "gpspipe");
  // gpspipe ends by itself after 400 reports (about 3 s at 20 x: 20 fixes and 100 headings a second).
  const auto give_up = Clock::now() + 70s;
  std::size_t tpv = 0;
  while (Clock::now() < give_up) {
    tpv = 0;
    for (const auto& line : lines_of(pipe.out())) tpv += line.find("\"class\":\"TPV\"") != std::string::npos;
    if (tpv >= 30) break;
    std::this_thread::sleep_for(100ms);
  }
  pipe.stop(SIGTERM);
  gpsd.stop(SIGTERM);
  const auto rows = stop_and_check(l, dir);
  std::map<long, const std::map<std::string, double>*> at;  // by time in ms
  for (const auto& r : rows) at[std::lround(r.at("t_s") * 1000.0)] = &r;

  const leeway::geo::LocalFrame frame(kLat0, kLon0);
  int matched = 0;
  for (const auto& line : lines_of(pipe.out())) {
    if (line.find("\"class\":\"TPV\"") == std::string::npos) continue;
    const auto j = nlohmann::json::parse(line);
    if (!j.contains("lat") || !j.contains("time")) continue;
    const double t = run_time(j["time"]);
    const auto it = at.find(std::lround(t * 1000.0));
    if (it == at.end()) continue;  // a fix after the last row written
    const auto& row = *it->second;
    const auto p = frame.to_geodetic(row.at("north_m"), row.at("east_m"));
    // NMEA rounding: 1e-5 minute (half of it either way), then the CSV's 0.1 mm.
    const double pos_tol_deg = 0.5e-5 / 60.0 + 1e-8;
    EXPECT_NEAR(j["lat"].get<double>(), p.lat_deg, pos_tol_deg) << line;
    EXPECT_NEAR(j["lon"].get<double>(), p.lon_deg, pos_tol_deg) << line;
    // Speed: 0.005 kn in RMC/VTG, gpsd's 1 mm/s; track: 0.05 deg, the CSV's 1e-4 deg.
    EXPECT_NEAR(j["speed"].get<double>(), row.at("speed_mps"), 0.005 / leeway::live::kKnotsPerMps + 1e-3) << line;
    EXPECT_NEAR(j["track"].get<double>(), row.at("course_deg"), 0.05 + 2e-4) << line;
    ++matched;
  }
  EXPECT_GE(matched, 10) << "TPV reports: " << tpv << "\n" << pipe.out().substr(0, 2000) << gpsd.err();
}

TEST(LiveCli, GpsdecodeAcceptsEverySentenceType) {
  if (!have("gpsdecode")) {
    if (gpsd_required()) FAIL() << "gpsdecode not installed and LEEWAY_REQUIRE_GPSD=1";
    GTEST_SKIP() << "gpsdecode not installed (Debian gpsd-clients)";
  }
  leeway::testing::TempDir dir;
  Live l = start_live(dir, 20.0);
  ASSERT_GT(l.tcp_port, 0) << l.child->out() << l.child->err();
  const int fd = connect_tcp(l.tcp_port);
  ASSERT_GE(fd, 0);
  // 1.5 s at 20 x: 30 s of sentences, every kind many times.
  const std::string stream = read_all({fd}, 1500ms)[0];
  ::close(fd);
  stop_and_check(l, dir);
  // Whole sentences only (the read may stop mid-line).
  const auto last = stream.rfind("\r\n");
  ASSERT_NE(last, std::string::npos);
  const std::string whole = stream.substr(0, last + 2);
  const std::string input = dir.write("stream.nmea", whole);
  const std::string log = (dir.path() / "gpsdecode.log").string();
  ASSERT_EQ(std::system((find_program("gpsdecode") + " -D 6 < " + input + " > /dev/null 2> " + log).c_str()), 0);
  const std::string decoded = slurp(log);
  std::map<std::string, int> sent, taken;
  for (const auto& s : lines_of(whole)) ++sent[s.substr(3, 3)];
  for (const auto& l2 : lines_of(decoded))
    if (const auto k = l2.find("IO: <= GPS: $"); k != std::string::npos) ++taken[l2.substr(k + 15, 3)];
  // Every kind Leeway sends: GGA RMC VTG GLL HDT HDG MWV MWD VHW XDR RSA DPT.
  EXPECT_EQ(sent.size(), 12u);
  for (const auto& [type, n] : sent) EXPECT_EQ(taken[type], n) << type << ": gpsdecode took fewer than were sent";
  EXPECT_EQ(decoded.find("bad checksum"), std::string::npos);
  EXPECT_EQ(decoded.find("Unknown sentence"), std::string::npos);
}

TEST(LiveCli, AnExternalHelmOverUdpTurnsTheBoat) {
  leeway::testing::TempDir dir;
  Live l = start_live(dir, 20.0);
  ASSERT_GT(l.udp_port, 0) << l.child->out() << l.child->err();
  std::this_thread::sleep_for(500ms);  // 10 s on 045 first
  // Refused lines change nothing and do not stop the run.
  send_udp(l.udp_port, "{\"rudder_deg\": NaN}\n{\"rudder_deg\": 80}\n$GPAPB,garbage*00\n");
  // To starboard for about 10 s (bearing away from the wind on the port beam), then the heading
  // hold on 100, still a reach: neither tack nor gybe on the way.
  send_udp(l.udp_port, R"({"rudder_deg": -10, "sail_deg": 40})");
  std::this_thread::sleep_for(500ms);
  send_udp(l.udp_port, R"({"heading_deg": 100})");
  // Until the log says the heading is held, then 60 s of simulated time to settle.
  const auto give_up = Clock::now() + 60s;
  while (Clock::now() < give_up && l.child->out().find("heading hold to 100.0") == std::string::npos)
    std::this_thread::sleep_for(50ms);
  std::this_thread::sleep_for(3000ms);
  const std::string out = l.child->out();
  const auto rows = stop_and_check(l, dir);
  EXPECT_NE(out.find("rudder -10.0 deg, sail 40.0 deg"), std::string::npos) << out;
  EXPECT_EQ(std::count(out.begin(), out.end(), '\n') > 3, true);
  std::size_t refusals = 0;
  for (std::size_t k = out.find("refused"); k != std::string::npos; k = out.find("refused", k + 1)) ++refusals;
  EXPECT_EQ(refusals, 3u) << out;
  ASSERT_GT(rows.size(), 20u);
  // Before any command: on 045. Under the rudder: the heading swings to starboard. At the end:
  // held on 100.
  EXPECT_NEAR(rows[10].at("heading_deg"), 45.0, 3.0);
  double most_starboard = 0.0;
  bool rudder_seen = false;
  for (const auto& r : rows) {
    if (std::abs(r.at("rudder_cmd_deg") + 10.0) < 1e-6) {
      rudder_seen = true;
      most_starboard = std::max(most_starboard, r.at("heading_deg"));
    }
  }
  EXPECT_TRUE(rudder_seen);
  EXPECT_GT(most_starboard, 55.0);
  EXPECT_NEAR(rows.back().at("heading_deg"), 100.0, 3.0) << "t = " << rows.back().at("t_s");
}

TEST(LiveCli, AChartPlotterSteersOverTcpWithApb) {
  leeway::testing::TempDir dir;
  Live l = start_live(dir, 20.0);
  ASSERT_GT(l.tcp_port, 0) << l.child->out() << l.child->err();
  // As OpenCPN does: one TCP connection, NMEA in, the autopilot's APB out on it. Heading to
  // steer 090 magnetic, variation 2 E: 092 true.
  const int fd = connect_tcp(l.tcp_port);
  ASSERT_GE(fd, 0);
  const std::string apb = leeway::live::frame("ECAPB,A,A,0.00,R,N,V,V,090,M,WP1,090,M,090,M");
  ASSERT_EQ(::send(fd, apb.data(), apb.size(), MSG_NOSIGNAL), static_cast<ssize_t>(apb.size()));
  const auto give_up = Clock::now() + 60s;
  while (Clock::now() < give_up && l.child->out().find("APB: heading hold to 92.0 deg") == std::string::npos)
    std::this_thread::sleep_for(50ms);
  std::this_thread::sleep_for(2000ms);  // 40 s to turn 47 deg
  ::close(fd);
  const auto rows = stop_and_check(l, dir);
  ASSERT_FALSE(rows.empty());
  EXPECT_NEAR(rows.back().at("heading_deg"), 92.0, 3.0) << l.child->out();
}

TEST(LiveCli, SendsNmeaOverUdpToTheGivenAddress) {
  leeway::testing::TempDir dir;
  // A UDP socket of the test's, on a free port, as the destination.
  const int rx = ::socket(AF_INET, SOCK_DGRAM, 0);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  ASSERT_EQ(::bind(rx, reinterpret_cast<sockaddr*>(&a), sizeof a), 0);
  socklen_t len = sizeof a;
  ::getsockname(rx, reinterpret_cast<sockaddr*>(&a), &len);
  const std::string path = dir.write("live.toml", scenario() + "udp_host = \"127.0.0.1\"\nudp_port = " +
                                                      std::to_string(ntohs(a.sin_port)) + "\n");
  Child child({LEEWAY_BINARY, "live", path, "--out", (dir.path() / "out").string(), "--speed", "20"}, dir.path(),
              "leeway");
  std::string got;
  int datagrams = 0;
  for (auto until = Clock::now() + 60s; Clock::now() < until && datagrams < 100;) {
    pollfd p{rx, POLLIN, 0};
    if (::poll(&p, 1, 100) <= 0) continue;
    char buf[2048];
    const ssize_t n = ::recv(rx, buf, sizeof buf, 0);
    if (n <= 0) continue;
    ++datagrams;
    const std::string d(buf, static_cast<std::size_t>(n));
    // One sentence per datagram, whole, with its checksum.
    std::string why;
    EXPECT_TRUE(d.ends_with("\r\n") && std::count(d.begin(), d.end(), '$') == 1) << d;
    EXPECT_TRUE(leeway::live::parse_sentence(d, why)) << d << ": " << why;
    got += d;
  }
  ::close(rx);
  EXPECT_EQ(child.stop(SIGINT), 130);
  EXPECT_EQ(datagrams, 100) << child.out() << child.err();
  EXPECT_NE(got.find("$GPRMC,"), std::string::npos);
  EXPECT_NE(child.out().find("NMEA 0183 by udp to 127.0.0.1:" + std::to_string(ntohs(a.sin_port))), std::string::npos)
      << child.out();
}

TEST(LiveCli, BadSettingsAndABusyPortAreBadInput) {
  leeway::testing::TempDir dir;
  const std::string path = dir.write("live.toml", scenario());
  {
    Child c({LEEWAY_BINARY, "live", path, "--set", "live.rates.gga_hz=50"}, dir.path(), "bad");
    EXPECT_EQ(c.stop(0), 2);  // signal 0: only waits
    EXPECT_NE(c.err().find("live.rates.gga_hz = 50 is outside the allowed range [0, 10] Hz"), std::string::npos)
        << c.err();
  }
  {
    // An address that is not one, named by the --set that gave it
    Child c({LEEWAY_BINARY, "live", path, "--set", "live.bind=\"999.1.1.1\""}, dir.path(), "bind");
    EXPECT_EQ(c.stop(0), 2);
    EXPECT_NE(c.err().find("leeway: --set live.bind=\"999.1.1.1\": live.bind: 999.1.1.1 is not an IPv4 address"),
              std::string::npos)
        << c.err();
  }
  // A port another program holds: refused before the run starts, naming it.
  const int busy = ::socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  ASSERT_EQ(::bind(busy, reinterpret_cast<sockaddr*>(&a), sizeof a), 0);
  ASSERT_EQ(::listen(busy, 1), 0);
  socklen_t len = sizeof a;
  ::getsockname(busy, reinterpret_cast<sockaddr*>(&a), &len);
  const std::string port = std::to_string(ntohs(a.sin_port));
  Child c({LEEWAY_BINARY, "live", path, "--set", "live.tcp_port=" + port, "--out", (dir.path() / "o").string()},
          dir.path(), "busy");
  EXPECT_EQ(c.stop(0), 2);
  ::close(busy);
  EXPECT_NE(c.err().find("cannot listen on tcp 127.0.0.1:" + port), std::string::npos) << c.err();
  EXPECT_FALSE(std::filesystem::exists(dir.path() / "o"));  // refused before the folder is made
}

// A scenario's [mission] is judged live as `leeway run` judges it: the same score, bit for bit
// (the same boat, controller and wind), while the live run goes on to its end.
TEST(LiveCli, AMissionIsScoredAsLeewayRunScoresIt) {
  leeway::testing::TempDir dir;
  Child run({LEEWAY_BINARY, "run", "fleet_race", "--out", (dir.path() / "run").string()}, dir.path(), "run");
  ASSERT_EQ(run.stop(0), 0) << run.err();
  Child live({LEEWAY_BINARY, "live", "fleet_race", "--speed", "0", "--set", "live.tcp_port=0", "--set",
              "live.command_udp_port=-1", "--out", (dir.path() / "live").string()},
             dir.path(), "live");
  ASSERT_EQ(live.stop(0), 0) << live.err();
  const auto want = nlohmann::json::parse(slurp(dir.path() / "run" / "summary.json"))["mission"];
  const auto got = nlohmann::json::parse(slurp(dir.path() / "live" / "summary.json"));
  ASSERT_TRUE(got.contains("mission")) << got.dump();
  EXPECT_TRUE(got["mission"]["completed"].get<bool>());
  EXPECT_EQ(got["mission"]["elapsed_s"], want["elapsed_s"]);
  EXPECT_EQ(got["mission"]["leg_times_s"], want["leg_times_s"]);
  EXPECT_GT(got["final"]["t_s"].get<double>(), want["elapsed_s"].get<double>());  // sailed on
  EXPECT_NE(live.out().find("mission fleet_race: "), std::string::npos) << live.out();
}

TEST(LiveCli, SigintEndsALiveRunWithCompleteFiles) {
  leeway::testing::TempDir dir;
  Live l = start_live(dir, 20.0);
  ASSERT_GT(l.tcp_port, 0) << l.child->out() << l.child->err();
  std::this_thread::sleep_for(1000ms);
  const auto rows = stop_and_check(l, dir);
  EXPECT_GT(rows.size(), 10u);  // 20 s at least, at 0.5 s a row
  const auto j = nlohmann::json::parse(slurp(dir.path() / "out" / "summary.json"));
  EXPECT_GT(j["live"]["sentences_sent"]["gga"].get<long>(), 5);
  EXPECT_NE(l.child->err().find("stopped at t ="), std::string::npos) << l.child->err();
}

TEST(LiveCli, TenTcpClientsEachGetEverySentence) {
  leeway::testing::TempDir dir;
  Live l = start_live(dir, 20.0);
  ASSERT_GT(l.tcp_port, 0) << l.child->out() << l.child->err();
  std::vector<int> fds;
  for (int i = 0; i < 10; ++i) {
    fds.push_back(connect_tcp(l.tcp_port));
    ASSERT_GE(fds.back(), 0);
  }
  const auto got = read_all(fds, 2500ms);
  for (int fd : fds) ::close(fd);
  stop_and_check(l, dir);
  const std::regex gga(R"(^\$GPGGA,(\d\d)(\d\d)(\d\d\.\d\d),)");
  for (std::size_t c = 0; c < got.size(); ++c) {
    // From its first GGA on, every second of simulated time has its GGA, and 5 HDT between two.
    std::vector<double> times;
    std::vector<int> hdt_between;
    for (const auto& s : lines_of(got[c])) {
      std::smatch m;
      if (std::regex_search(s, m, gga)) {
        times.push_back(std::stod(m[1]) * 3600 + std::stod(m[2]) * 60 + std::stod(m[3]));
        hdt_between.push_back(0);
      } else if (s.starts_with("$IIHDT") && !hdt_between.empty()) {
        ++hdt_between.back();
      }
    }
    ASSERT_GE(times.size(), 10u) << "client " << c << " got " << got[c].size() << " bytes";
    for (std::size_t i = 1; i < times.size(); ++i) EXPECT_NEAR(times[i] - times[i - 1], 1.0, 1e-9) << "client " << c;
    for (std::size_t i = 0; i + 1 < hdt_between.size(); ++i) EXPECT_EQ(hdt_between[i], 5) << "client " << c;
  }
}

TEST(LiveCli, WatchdogGoesToTheSafeStateAndSaysSo) {
  leeway::testing::TempDir dir;
  const std::string path = dir.write("live.toml", scenario(2.0) + "watchdog_action = \"safe\"\n");
  Child child({LEEWAY_BINARY, "live", path, "--out", (dir.path() / "out").string(), "--speed", "20"}, dir.path(),
              "leeway");
  const std::regex udp(R"(udp://127\.0\.0\.1:(\d+))");
  int port = 0;
  for (auto give_up = Clock::now() + 60s; Clock::now() < give_up && !port; std::this_thread::sleep_for(20ms)) {
    std::smatch m;
    const std::string out = child.out();
    if (std::regex_search(out, m, udp)) port = std::stoi(m[1]);
  }
  ASSERT_GT(port, 0) << child.out() << child.err();
  send_udp(port, R"({"rudder_deg": 10, "sail_deg": 20})");
  for (auto give_up = Clock::now() + 60s;
       Clock::now() < give_up && child.out().find("watchdog") == std::string::npos;)
    std::this_thread::sleep_for(50ms);
  std::this_thread::sleep_for(300ms);
  EXPECT_EQ(child.stop(SIGTERM), 130);
  EXPECT_NE(child.out().find("watchdog: no command for 2 s: safe state"), std::string::npos) << child.out();
  const auto rows = read_csv(dir.path() / "out" / "trajectory.csv");
  ASSERT_FALSE(rows.empty());
  EXPECT_EQ(rows.back().at("rudder_cmd_deg"), 0.0);
  EXPECT_NEAR(std::abs(rows.back().at("sail_cmd_deg")), 80.0, 1e-9);
}

}  // namespace
