// A loopback OpenAI-compatible chat server for tests (cpp-httplib, 127.0.0.1, a free port): it
// answers POST /v1/chat/completions with scripted replies in order and records every request.
#pragma once

#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

namespace httplib {
class Server;
}

namespace meo::test {

struct ScriptedReply {
  ScriptedReply(int status_ = 200, std::string body_ = "", double delay = 0,
                std::map<std::string, std::string> headers_ = {})
      : status(status_), body(std::move(body_)), delay_seconds(delay), headers(std::move(headers_)) {}
  int status;
  std::string body;      // raw body; see chat_reply() for a completion
  double delay_seconds;  // wait before answering
  std::map<std::string, std::string> headers;
};

// A chat completion whose message content is `content`.
std::string chat_reply(const std::string& content);

class ScriptedLlmServer {
 public:
  explicit ScriptedLlmServer(std::vector<ScriptedReply> replies);
  ~ScriptedLlmServer();

  std::string base_url() const;                            // http://127.0.0.1:PORT/v1
  std::vector<std::string> requests() const;               // bodies, in order
  std::vector<std::string> authorization_headers() const;  // one per request

 private:
  std::unique_ptr<httplib::Server> server_;
  std::thread thread_;
  int port_ = 0;
  mutable std::mutex mutex_;
  std::vector<ScriptedReply> replies_;
  size_t next_ = 0;
  std::vector<std::string> requests_, auth_;
};

}  // namespace meo::test
