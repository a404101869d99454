#pragma once
// The network ends of `leeway live`: plain POSIX sockets, non-blocking, serviced from one poll()
// loop (no threads). A TCP server that sends every NMEA sentence to every client and reads lines
// (commands) from any of them; a UDP sender; a UDP receiver of command lines.

#include <poll.h>

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace leeway::live {

// A line received, and who sent it ("tcp 127.0.0.1:53412", "udp 127.0.0.1:40100").
struct IncomingLine {
  std::string from;
  std::string text;  // without the line end
};

// Things worth a log line (clients coming and going, dropped slow clients, refused lines).
using LogLines = std::vector<std::string>;

// The longest line accepted; longer input is dropped up to its next newline, with a log line.
inline constexpr std::size_t kMaxLineBytes = 4096;
// A client whose unsent output exceeds this (it does not read) is disconnected, so that one slow
// client cannot stall the others or grow memory without bound.
inline constexpr std::size_t kMaxPendingBytes = std::size_t{4} << 20;

class TcpServer {
 public:
  // Listens on bind:port (port 0: any free one). Throws std::runtime_error naming the address.
  TcpServer(const std::string& bind, int port);
  ~TcpServer();
  TcpServer(const TcpServer&) = delete;
  TcpServer& operator=(const TcpServer&) = delete;

  int port() const { return port_; }
  std::size_t clients() const { return clients_.size(); }
  // Appends the descriptors to wait on; service() must get the same vector next.
  void collect(std::vector<pollfd>& fds);
  // Accepts, reads and writes what poll() found ready.
  void service(const std::vector<pollfd>& fds, std::vector<IncomingLine>& in, LogLines& log);
  // Queues `data` for every client and sends what the sockets take now.
  void broadcast(std::string_view data, LogLines& log);
  std::size_t bytes_sent() const { return bytes_sent_; }

 private:
  struct Client {
    int fd = -1;
    std::string peer;
    std::string out;       // queued, not yet sent
    std::string in;        // received, no newline yet
    bool skipping = false; // inside an over-long line
  };
  void flush(Client& c, LogLines& log);
  void drop(std::size_t i, const std::string& why, LogLines& log);
  void read_from(Client& c, std::vector<IncomingLine>& in, LogLines& log, bool& closed);

  int listen_fd_ = -1;
  int port_ = 0;
  std::size_t first_ = 0;  // index of the listening socket in the last collect()
  std::vector<Client> clients_;
  std::size_t bytes_sent_ = 0;
};

class UdpSender {
 public:
  // To host:port (an IPv4 address or a name resolved once). Throws std::runtime_error.
  UdpSender(const std::string& host, int port);
  ~UdpSender();
  UdpSender(const UdpSender&) = delete;
  UdpSender& operator=(const UdpSender&) = delete;
  // One datagram; a failure (no listener: ECONNREFUSED is not reported for unconnected UDP; a
  // full buffer) is counted, never fatal.
  void send(std::string_view data);
  std::size_t failures() const { return failures_; }
  const std::string& destination() const { return destination_; }

 private:
  int fd_ = -1;
  std::string destination_;
  std::size_t failures_ = 0;
};

class UdpReceiver {
 public:
  UdpReceiver(const std::string& bind, int port);
  ~UdpReceiver();
  UdpReceiver(const UdpReceiver&) = delete;
  UdpReceiver& operator=(const UdpReceiver&) = delete;
  int port() const { return port_; }
  void collect(std::vector<pollfd>& fds);
  // Every line of every datagram waiting (at most 256 datagrams per call).
  void service(const std::vector<pollfd>& fds, std::vector<IncomingLine>& in, LogLines& log);

 private:
  int fd_ = -1;
  int port_ = 0;
  std::size_t index_ = 0;
};

// A UDP socket that answers whoever sent it the last datagram (ArduPilot SITL's JSON link).
class UdpResponder {
 public:
  UdpResponder(const std::string& bind, int port);
  ~UdpResponder();
  UdpResponder(const UdpResponder&) = delete;
  UdpResponder& operator=(const UdpResponder&) = delete;
  int port() const { return port_; }
  void collect(std::vector<pollfd>& fds);
  bool readable(const std::vector<pollfd>& fds) const { return (fds[index_].revents & POLLIN) != 0; }
  // The next datagram (false when none waits); its sender becomes the one reply() answers.
  bool receive(std::vector<unsigned char>& data, std::string& from);
  void reply(std::string_view data);

 private:
  int fd_ = -1;
  int port_ = 0;
  std::size_t index_ = 0;
  bool have_peer_ = false;
  unsigned char peer_[16] = {};  // a sockaddr_in
};

}  // namespace leeway::live
