#include "leeway/live/sockets.hpp"

#include <arpa/inet.h>
#include <fcntl.h>
#include <netdb.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>

#include <fmt/format.h>

namespace leeway::live {

namespace {

void set_nonblocking(int fd) {
  const int flags = ::fcntl(fd, F_GETFL, 0);
  ::fcntl(fd, F_SETFL, flags | O_NONBLOCK);
  ::fcntl(fd, F_SETFD, FD_CLOEXEC);  // children (gpsd started by a test) do not inherit it
}

sockaddr_in ipv4(const std::string& host, int port, const char* what) {
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_port = htons(static_cast<std::uint16_t>(port));
  if (::inet_pton(AF_INET, host.c_str(), &a.sin_addr) == 1) return a;
  addrinfo hints{}, *res = nullptr;
  hints.ai_family = AF_INET;
  if (::getaddrinfo(host.c_str(), nullptr, &hints, &res) != 0 || !res)
    throw std::runtime_error(fmt::format("{}: {} is not an IPv4 address or a known host name", what, host));
  a.sin_addr = reinterpret_cast<sockaddr_in*>(res->ai_addr)->sin_addr;
  ::freeaddrinfo(res);
  return a;
}

int bound_port(int fd) {
  sockaddr_in a{};
  socklen_t len = sizeof a;
  ::getsockname(fd, reinterpret_cast<sockaddr*>(&a), &len);
  return ntohs(a.sin_port);
}

std::string peer_name(const sockaddr_in& a) {
  char buf[INET_ADDRSTRLEN] = {};
  ::inet_ntop(AF_INET, &a.sin_addr, buf, sizeof buf);
  return fmt::format("{}:{}", buf, ntohs(a.sin_port));
}

// Splits `data` into lines appended to `in`; the unfinished rest stays in `pending`.
void split_lines(std::string& pending, bool& skipping, std::string_view data, const std::string& from,
                 std::vector<IncomingLine>& in, LogLines& log) {
  for (char c : data) {
    if (c == '\n' || c == '\r') {
      if (skipping) skipping = false;
      else if (!pending.empty()) in.push_back({from, pending});
      pending.clear();
      continue;
    }
    if (skipping) continue;
    pending += c;
    if (pending.size() > kMaxLineBytes) {
      log.push_back(fmt::format("{}: line longer than {} bytes dropped", from, kMaxLineBytes));
      pending.clear();
      skipping = true;
    }
  }
}

}  // namespace

TcpServer::TcpServer(const std::string& bind, int port) {
  const sockaddr_in a = ipv4(bind, port, "live.bind");
  listen_fd_ = ::socket(AF_INET, SOCK_STREAM, 0);
  if (listen_fd_ < 0) throw std::runtime_error(fmt::format("socket(): {}", std::strerror(errno)));
  const int one = 1;
  ::setsockopt(listen_fd_, SOL_SOCKET, SO_REUSEADDR, &one, sizeof one);
  if (::bind(listen_fd_, reinterpret_cast<const sockaddr*>(&a), sizeof a) != 0 || ::listen(listen_fd_, 32) != 0) {
    const std::string why = std::strerror(errno);
    ::close(listen_fd_);
    throw std::runtime_error(fmt::format("cannot listen on tcp {}:{} ({})", bind, port, why));
  }
  set_nonblocking(listen_fd_);
  port_ = bound_port(listen_fd_);
}

TcpServer::~TcpServer() {
  for (auto& c : clients_) ::close(c.fd);
  if (listen_fd_ >= 0) ::close(listen_fd_);
}

void TcpServer::collect(std::vector<pollfd>& fds) {
  first_ = fds.size();
  fds.push_back({listen_fd_, POLLIN, 0});
  for (auto& c : clients_)
    fds.push_back({c.fd, static_cast<short>(POLLIN | (c.out.empty() ? 0 : POLLOUT)), 0});
}

void TcpServer::drop(std::size_t i, const std::string& why, LogLines& log) {
  log.push_back(fmt::format("tcp client {} {}", clients_[i].peer, why));
  ::close(clients_[i].fd);
  clients_.erase(clients_.begin() + static_cast<std::ptrdiff_t>(i));
}

void TcpServer::flush(Client& c, LogLines&) {
  while (!c.out.empty()) {
    const ssize_t n = ::send(c.fd, c.out.data(), c.out.size(), MSG_NOSIGNAL);
    if (n <= 0) break;  // EAGAIN: the rest when poll() says it can take more; errors show on read
    bytes_sent_ += static_cast<std::size_t>(n);
    c.out.erase(0, static_cast<std::size_t>(n));
  }
}

void TcpServer::read_from(Client& c, std::vector<IncomingLine>& in, LogLines& log, bool& closed) {
  char buf[4096];
  for (int round = 0; round < 64; ++round) {  // bounded: one client cannot hold the loop
    const ssize_t n = ::recv(c.fd, buf, sizeof buf, 0);
    if (n > 0) {
      split_lines(c.in, c.skipping, std::string_view(buf, static_cast<std::size_t>(n)), "tcp " + c.peer, in, log);
      continue;
    }
    if (n == 0 || (errno != EAGAIN && errno != EWOULDBLOCK && errno != EINTR)) closed = true;
    return;
  }
}

void TcpServer::service(const std::vector<pollfd>& fds, std::vector<IncomingLine>& in, LogLines& log) {
  const std::size_t n_clients = clients_.size();
  // The clients of collect(), from the back so that dropping one keeps the indices of the others.
  for (std::size_t k = n_clients; k-- > 0;) {
    const pollfd& p = fds[first_ + 1 + k];
    Client& c = clients_[k];
    bool closed = false;
    if (p.revents & (POLLIN | POLLHUP | POLLERR)) read_from(c, in, log, closed);
    if (!closed && (p.revents & POLLOUT)) flush(c, log);
    if (closed) drop(k, "disconnected", log);
  }
  if (fds[first_].revents & POLLIN) {
    for (int round = 0; round < 16; ++round) {
      sockaddr_in a{};
      socklen_t len = sizeof a;
      const int fd = ::accept(listen_fd_, reinterpret_cast<sockaddr*>(&a), &len);
      if (fd < 0) break;
      set_nonblocking(fd);
      const int one = 1;
      ::setsockopt(fd, IPPROTO_TCP, TCP_NODELAY, &one, sizeof one);
      clients_.push_back({fd, peer_name(a), {}, {}, false});
      log.push_back(fmt::format("tcp client {} connected ({} now)", clients_.back().peer, clients_.size()));
    }
  }
}

void TcpServer::broadcast(std::string_view data, LogLines& log) {
  for (std::size_t k = clients_.size(); k-- > 0;) {
    Client& c = clients_[k];
    if (c.out.size() + data.size() > kMaxPendingBytes) {
      drop(k, fmt::format("dropped: it reads too slowly ({} bytes unsent)", c.out.size()), log);
      continue;
    }
    c.out.append(data);
    flush(c, log);
  }
}

UdpSender::UdpSender(const std::string& host, int port) {
  const sockaddr_in a = ipv4(host, port, "live.udp_host");
  fd_ = ::socket(AF_INET, SOCK_DGRAM, 0);
  if (fd_ < 0) throw std::runtime_error(fmt::format("socket(): {}", std::strerror(errno)));
  set_nonblocking(fd_);
  if (::connect(fd_, reinterpret_cast<const sockaddr*>(&a), sizeof a) != 0) {
    const std::string why = std::strerror(errno);
    ::close(fd_);
    throw std::runtime_error(fmt::format("cannot send udp to {}:{} ({})", host, port, why));
  }
  destination_ = peer_name(a);
}

UdpSender::~UdpSender() {
  if (fd_ >= 0) ::close(fd_);
}

void UdpSender::send(std::string_view data) {
  if (::send(fd_, data.data(), data.size(), MSG_NOSIGNAL) != static_cast<ssize_t>(data.size())) ++failures_;
}

UdpReceiver::UdpReceiver(const std::string& bind, int port) {
  const sockaddr_in a = ipv4(bind, port, "live.bind");
  fd_ = ::socket(AF_INET, SOCK_DGRAM, 0);
  if (fd_ < 0) throw std::runtime_error(fmt::format("socket(): {}", std::strerror(errno)));
  if (::bind(fd_, reinterpret_cast<const sockaddr*>(&a), sizeof a) != 0) {
    const std::string why = std::strerror(errno);
    ::close(fd_);
    throw std::runtime_error(fmt::format("cannot listen on udp {}:{} ({})", bind, port, why));
  }
  set_nonblocking(fd_);
  port_ = bound_port(fd_);
}

UdpReceiver::~UdpReceiver() {
  if (fd_ >= 0) ::close(fd_);
}

void UdpReceiver::collect(std::vector<pollfd>& fds) {
  index_ = fds.size();
  fds.push_back({fd_, POLLIN, 0});
}

void UdpReceiver::service(const std::vector<pollfd>& fds, std::vector<IncomingLine>& in, LogLines& log) {
  if (!(fds[index_].revents & POLLIN)) return;
  char buf[65536];
  for (int round = 0; round < 256; ++round) {
    sockaddr_in a{};
    socklen_t len = sizeof a;
    const ssize_t n = ::recvfrom(fd_, buf, sizeof buf, 0, reinterpret_cast<sockaddr*>(&a), &len);
    if (n < 0) return;
    std::string pending;
    bool skipping = false;
    const std::string from = "udp " + peer_name(a);
    split_lines(pending, skipping, std::string_view(buf, static_cast<std::size_t>(n)), from, in, log);
    if (!pending.empty() && !skipping) in.push_back({from, pending});  // a datagram ends a line
  }
}

UdpResponder::UdpResponder(const std::string& bind, int port) {
  const sockaddr_in a = ipv4(bind, port, "live.bind");
  fd_ = ::socket(AF_INET, SOCK_DGRAM, 0);
  if (fd_ < 0) throw std::runtime_error(fmt::format("socket(): {}", std::strerror(errno)));
  if (::bind(fd_, reinterpret_cast<const sockaddr*>(&a), sizeof a) != 0) {
    const std::string why = std::strerror(errno);
    ::close(fd_);
    throw std::runtime_error(fmt::format("cannot listen on udp {}:{} ({})", bind, port, why));
  }
  set_nonblocking(fd_);
  port_ = bound_port(fd_);
  static_assert(sizeof(peer_) >= sizeof(sockaddr_in));
}

UdpResponder::~UdpResponder() {
  if (fd_ >= 0) ::close(fd_);
}

void UdpResponder::collect(std::vector<pollfd>& fds) {
  index_ = fds.size();
  fds.push_back({fd_, POLLIN, 0});
}

bool UdpResponder::receive(std::vector<unsigned char>& data, std::string& from) {
  data.resize(2048);
  sockaddr_in a{};
  socklen_t len = sizeof a;
  const ssize_t n = ::recvfrom(fd_, data.data(), data.size(), 0, reinterpret_cast<sockaddr*>(&a), &len);
  if (n < 0) return false;
  data.resize(static_cast<std::size_t>(n));
  std::memcpy(peer_, &a, sizeof a);
  have_peer_ = true;
  from = "sitl " + peer_name(a);
  return true;
}

void UdpResponder::reply(std::string_view data) {
  if (!have_peer_) return;
  ::sendto(fd_, data.data(), data.size(), MSG_NOSIGNAL, reinterpret_cast<const sockaddr*>(peer_), sizeof(sockaddr_in));
}

}  // namespace leeway::live
