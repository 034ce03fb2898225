// meo serve's connections (docs/LIMITS.md, "meo serve"): cpp-httplib gives every connection a worker
// thread for as long as it is open, and its timeouts are per read, so a client sending a header byte a
// second, or a few idle keep-alive connections, used to hold all 8 of its workers. GuardedServer
// replaces its connection loop: many workers, a cap on open connections per remote address and in
// all (past it the connection gets a 503 at once and is closed), and deadlines on every wait: a
// request (line, headers and body) must arrive within request_seconds of its first byte with no pause
// over stall_seconds and in at most request_bytes, a response must not stall over stall_seconds nor be
// read slower than reply_bytes_per_second once it has taken request_seconds, and an idle connection is
// closed after keep_alive_seconds. The handlers themselves have no deadline (an LLM edit may take a minute).
// Included by cmd_serve.cpp only, after <httplib.h>.
#pragma once

#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstring>
#include <map>
#include <mutex>
#include <string>

namespace meo::cli {

struct ConnectionLimits {
  size_t threads = 128;         // workers; more than max_connections, so a refusal never waits
  int max_connections = 112;    // open at once, all clients
  int max_per_address = 16;     // open at once from one remote address (a browser uses about 6)
  double request_seconds = 10;  // from a request's first byte to its last (1 MiB at 100 KiB/s)
  double stall_seconds = 5;     // the longest pause while reading a request or writing a response
  double keep_alive_seconds = 5;
  int keep_alive_requests = 100;
  // Bytes of one request (line, headers and body as sent): past it the connection is closed. Above
  // the body bound (httplib answers 413 there, chunked bodies included), it bounds what anything else,
  // a request line without an end, can make the server read.
  size_t request_bytes = size_t{4} << 20;
  // A reply must be read at this rate or better once it has taken `request_seconds` (a client reading
  // a byte now and then would otherwise hold its connection for hours).
  double reply_bytes_per_second = 16 * 1024;
};

namespace serve_detail {

using Clock = std::chrono::steady_clock;

inline std::string address_of(int sock, bool peer, int* port) {
  sockaddr_storage addr{};
  socklen_t len = sizeof(addr);
  const int rc = peer ? getpeername(sock, reinterpret_cast<sockaddr*>(&addr), &len)
                      : getsockname(sock, reinterpret_cast<sockaddr*>(&addr), &len);
  char text[INET6_ADDRSTRLEN] = "";
  *port = 0;
  if (rc != 0) return "";
  if (addr.ss_family == AF_INET) {
    const auto* a = reinterpret_cast<const sockaddr_in*>(&addr);
    inet_ntop(AF_INET, &a->sin_addr, text, sizeof(text));
    *port = ntohs(a->sin_port);
  } else if (addr.ss_family == AF_INET6) {
    const auto* a = reinterpret_cast<const sockaddr_in6*>(&addr);
    inet_ntop(AF_INET6, &a->sin6_addr, text, sizeof(text));
    *port = ntohs(a->sin6_port);
  }
  return text;
}

// Waits for `events` on `sock` until `until`; false on a timeout or an error.
inline bool wait_for(int sock, short events, Clock::time_point until) {
  for (;;) {
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(until - Clock::now()).count();
    if (left <= 0) return false;
    pollfd p{sock, events, 0};
    const int rc = poll(&p, 1, static_cast<int>(left));
    if (rc > 0) return (p.revents & (events | POLLHUP | POLLERR)) != 0;
    if (rc == 0 || errno != EINTR) return false;
  }
}

inline Clock::time_point after(double seconds) {
  return Clock::now() + std::chrono::microseconds(static_cast<int64_t>(seconds * 1e6));
}

// One connection's socket with the deadlines above, buffered like httplib's own (its header parser
// reads a byte at a time); the buffer survives between the requests of a keep-alive connection.
class DeadlineStream : public httplib::Stream {
 public:
  DeadlineStream(int sock, const ConnectionLimits& limits) : sock_(sock), limits_(limits) {}

  // Waits up to keep_alive_seconds for the next request; true when one has begun (its deadline set).
  bool next_request() {
    if (begin_ == end_ && !wait_for(sock_, POLLIN, after(limits_.keep_alive_seconds))) return false;
    deadline_ = after(limits_.request_seconds);
    read_bytes_ = end_ - begin_;
    written_ = 0;
    reply_started_ = false;
    return true;
  }

  bool is_readable() const override {
    if (begin_ < end_) return true;
    return wait_for(sock_, POLLIN, std::min(deadline_, after(limits_.stall_seconds)));
  }
  bool is_writable() const override { return wait_for(sock_, POLLOUT, after(limits_.stall_seconds)); }

  ssize_t read(char* ptr, size_t size) override {
    if (begin_ == end_) {
      if (!is_readable()) return -1;
      ssize_t n;
      do {
        n = recv(sock_, buffer_, sizeof(buffer_), 0);
      } while (n < 0 && errno == EINTR);
      if (n <= 0) return n;
      begin_ = 0;
      end_ = static_cast<size_t>(n);
      read_bytes_ += end_;
      if (read_bytes_ > limits_.request_bytes) return -1;  // too large a request: the connection closes
    }
    const size_t n = std::min(size, end_ - begin_);
    std::memcpy(ptr, buffer_ + begin_, n);
    begin_ += n;
    return static_cast<ssize_t>(n);
  }

  ssize_t write(const char* ptr, size_t size) override {
    if (!reply_started_) {
      reply_started_ = true;
      reply_start_ = Clock::now();
    }
    const double took = std::chrono::duration<double>(Clock::now() - reply_start_).count();
    if (took > limits_.request_seconds && written_ < limits_.reply_bytes_per_second * took)
      return -1;  // too slow a reader
    if (!is_writable()) return -1;
    ssize_t n;
    do {
      n = send(sock_, ptr, size, MSG_NOSIGNAL);
    } while (n < 0 && errno == EINTR);
    if (n > 0) written_ += static_cast<size_t>(n);
    return n;
  }

  void get_remote_ip_and_port(std::string& ip, int& port) const override { ip = address_of(sock_, true, &port); }
  void get_local_ip_and_port(std::string& ip, int& port) const override { ip = address_of(sock_, false, &port); }
  socket_t socket() const override { return sock_; }

 private:
  int sock_;
  const ConnectionLimits& limits_;
  Clock::time_point deadline_ = Clock::now();
  char buffer_[4096];
  size_t begin_ = 0, end_ = 0;
  size_t read_bytes_ = 0;  // of the current request
  size_t written_ = 0;     // of the current reply
  bool reply_started_ = false;
  Clock::time_point reply_start_ = Clock::now();
};

}  // namespace serve_detail

class GuardedServer : public httplib::Server {
 public:
  explicit GuardedServer(const ConnectionLimits& limits) : limits_(limits) {
    const size_t threads = limits_.threads;
    new_task_queue = [threads] { return new httplib::ThreadPool(threads); };
    // The Keep-Alive header httplib writes says what this loop does.
    set_keep_alive_max_count(static_cast<size_t>(limits_.keep_alive_requests));
    set_keep_alive_timeout(static_cast<time_t>(limits_.keep_alive_seconds));
  }
  const ConnectionLimits& connection_limits() const { return limits_; }

 private:
  // Replaces httplib's loop for one accepted connection (it runs on a worker and closes the socket).
  bool process_and_close_socket(socket_t sock) override {
    int port = 0;
    const std::string address = serve_detail::address_of(sock, true, &port);
    std::string refusal = admit(address);
    bool ok = false;
    if (!refusal.empty()) {
      refuse(sock, refusal);
    } else {
      serve_detail::DeadlineStream strm(sock, limits_);
      for (int n = 0; n < limits_.keep_alive_requests && svr_sock_ != INVALID_SOCKET && strm.next_request(); ++n) {
        bool closed = false;
        ok = process_request(strm, n + 1 == limits_.keep_alive_requests, closed, nullptr);
        if (!ok || closed) break;
      }
      std::lock_guard<std::mutex> lock(mutex_);
      --open_;
      if (--per_address_[address] == 0) per_address_.erase(address);
    }
    shutdown(sock, SHUT_RDWR);
    close(sock);
    return ok;
  }

  // "" when the connection may stay (it is counted), else why not.
  std::string admit(const std::string& address) {
    std::lock_guard<std::mutex> lock(mutex_);
    if (open_ >= limits_.max_connections) {
      return "meo serve has " + std::to_string(open_) + " connections open, its limit; try again shortly";
    }
    int& mine = per_address_[address];
    if (mine >= limits_.max_per_address) {
      return "meo serve allows " + std::to_string(limits_.max_per_address) + " open connections from one address (" +
             address + " has " + std::to_string(mine) + "); close some and try again";
    }
    ++mine;
    ++open_;
    return "";
  }

  // A 503 written without waiting (the client may not read it), then the socket is closed.
  static void refuse(int sock, const std::string& why) {
    const std::string body = "{\"error\": \"" + why + "\"}";
    const std::string text =
        "HTTP/1.1 503 Service Unavailable\r\nConnection: close\r\nRetry-After: 1\r\n"
        "Content-Type: application/json\r\nContent-Length: " +
        std::to_string(body.size()) + "\r\n\r\n" + body;
    (void)send(sock, text.data(), text.size(), MSG_NOSIGNAL | MSG_DONTWAIT);
    // Closing with the client's request unread would reset the connection and could lose the 503:
    // end our side, then read what the client sent for up to 100 ms.
    shutdown(sock, SHUT_WR);
    char sink[4096];
    const auto until = serve_detail::after(0.1);
    while (serve_detail::wait_for(sock, POLLIN, until) && recv(sock, sink, sizeof(sink), MSG_DONTWAIT) > 0) {
    }
  }

  ConnectionLimits limits_;
  std::mutex mutex_;
  int open_ = 0;
  std::map<std::string, int> per_address_;
};

}  // namespace meo::cli
