// A loopback OpenAI-compatible chat server for tests (cpp-httplib, 127.0.0.1, a free port): it
// answers POST .../chat/completions (any path before it: /v1/..., Azure's /openai/deployments/NAME/...)
// with scripted replies in order and records every request: body, headers, path and query.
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
// A chat completion with a finish_reason ("stop", "length", ...).
std::string chat_reply(const std::string& content, const std::string& finish_reason);
// A completion whose content is null and whose message calls a tool.
std::string tool_call_reply(const std::string& name, const std::string& arguments);

class ScriptedLlmServer {
 public:
  explicit ScriptedLlmServer(std::vector<ScriptedReply> replies);
  ~ScriptedLlmServer();

  std::string base_url() const;                            // http://127.0.0.1:PORT/v1
  std::vector<std::string> requests() const;               // bodies, in order
  std::vector<std::string> authorization_headers() const;  // one per request
  // The value of header `name` in each request ("" when absent).
  std::vector<std::string> header_values(const std::string& name) const;
  std::vector<std::string> targets() const;  // "path?query" of each request

 private:
  std::unique_ptr<httplib::Server> server_;
  std::thread thread_;
  int port_ = 0;
  mutable std::mutex mutex_;
  std::vector<ScriptedReply> replies_;
  size_t next_ = 0;
  std::vector<std::string> requests_, auth_, targets_;
  std::vector<std::multimap<std::string, std::string>> headers_;
};

}  // namespace meo::test
