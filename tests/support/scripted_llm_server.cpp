#include "scripted_llm_server.hpp"

#include <httplib.h>

#include <algorithm>
#include <cctype>
#include <chrono>
#include <nlohmann/json.hpp>

namespace meo::test {

std::string chat_reply(const std::string& content) {
  nlohmann::json j = {{"id", "test"},
                      {"object", "chat.completion"},
                      {"choices", {{{"index", 0}, {"message", {{"role", "assistant"}, {"content", content}}}}}}};
  return j.dump();
}

std::string chat_reply(const std::string& content, const std::string& finish_reason) {
  nlohmann::json j = nlohmann::json::parse(chat_reply(content));
  j["choices"][0]["finish_reason"] = finish_reason;
  return j.dump();
}

std::string tool_call_reply(const std::string& name, const std::string& arguments) {
  nlohmann::json call = {
      {"id", "call_1"}, {"type", "function"}, {"function", {{"name", name}, {"arguments", arguments}}}};
  nlohmann::json message = {{"role", "assistant"}, {"content", nullptr}, {"tool_calls", {call}}};
  nlohmann::json j = {{"id", "test"},
                      {"object", "chat.completion"},
                      {"choices", {{{"index", 0}, {"message", message}, {"finish_reason", "tool_calls"}}}}};
  return j.dump();
}

ScriptedLlmServer::ScriptedLlmServer(std::vector<ScriptedReply> replies)
    : server_(std::make_unique<httplib::Server>()), replies_(std::move(replies)) {
  server_->Post(R"(/.*chat/completions)", [this](const httplib::Request& req, httplib::Response& res) {
    ScriptedReply r;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      requests_.push_back(req.body);
      auth_.push_back(req.get_header_value("Authorization"));
      headers_.emplace_back(req.headers.begin(), req.headers.end());
      std::string query;
      for (const auto& [k, v] : req.params) query += (query.empty() ? "?" : "&") + k + "=" + v;
      targets_.push_back(req.path + query);
      r = next_ < replies_.size() ? replies_[next_] : ScriptedReply{500, "{\"error\":{\"message\":\"script ended\"}}"};
      ++next_;
    }
    if (r.delay_seconds > 0) std::this_thread::sleep_for(std::chrono::duration<double>(r.delay_seconds));
    res.status = r.status;
    for (const auto& [k, v] : r.headers) res.set_header(k, v);
    res.set_content(r.body, "application/json");
  });
  port_ = server_->bind_to_any_port("127.0.0.1");
  thread_ = std::thread([this] { server_->listen_after_bind(); });
  for (int i = 0; i < 200 && !server_->is_running(); ++i) std::this_thread::sleep_for(std::chrono::milliseconds(5));
}

ScriptedLlmServer::~ScriptedLlmServer() {
  server_->stop();
  if (thread_.joinable()) thread_.join();
}

std::string ScriptedLlmServer::base_url() const { return "http://127.0.0.1:" + std::to_string(port_) + "/v1"; }

std::vector<std::string> ScriptedLlmServer::requests() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return requests_;
}

std::vector<std::string> ScriptedLlmServer::authorization_headers() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return auth_;
}

std::vector<std::string> ScriptedLlmServer::header_values(const std::string& name) const {
  std::lock_guard<std::mutex> lock(mutex_);
  std::vector<std::string> out;
  for (const auto& h : headers_) {
    std::string value;
    for (const auto& [k, v] : h) {
      if (k.size() == name.size() && std::equal(k.begin(), k.end(), name.begin(), [](char a, char b) {
            return std::tolower(static_cast<unsigned char>(a)) == std::tolower(static_cast<unsigned char>(b));
          })) {
        value = v;
      }
    }
    out.push_back(value);
  }
  return out;
}

std::vector<std::string> ScriptedLlmServer::targets() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return targets_;
}

}  // namespace meo::test
