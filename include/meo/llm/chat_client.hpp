// An OpenAI-compatible chat-completions client over libcurl (OpenAI, Azure-style base URLs, Ollama,
// llama.cpp server, vLLM): POST {base_url}/chat/completions. Retries with exponential backoff on
// 429 and 5xx (honouring Retry-After), a timeout per request and a total deadline, cancellation
// through a callback. The API key is sent as a bearer token and never appears in an error message.
// Proxies come from the usual curl environment (http_proxy, https_proxy, no_proxy); a CA bundle
// from CURL_CA_BUNDLE or SSL_CERT_FILE.
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "meo/core/status.hpp"
#include "meo/llm/prompt.hpp"

namespace meo::llm {

struct ChatOptions {
  std::string base_url;  // e.g. "https://api.openai.com/v1" or "http://127.0.0.1:8080/v1"
  std::string model;
  std::string api_key;  // may be empty (local servers)
  double temperature = 0.2;
  double request_timeout_seconds = 60;
  double deadline_seconds = 180;  // all tries of one completion together
  int max_attempts = 5;           // HTTP attempts per completion (429 / 5xx / connection errors)
  double initial_backoff_seconds = 0.5;
  size_t max_reply_bytes = 2 << 20;
  std::function<bool()> cancelled;  // polled during transfers; true stops the call
};

// Checks the endpoint before any request (complete() calls it first; a host may call it when it is
// configured, so a bad URL is refused at once). Errors, all kInvalidArgument naming the problem
// (never the URL itself, which may hold a user name): no base_url, a scheme other than http(s), a
// space or control character in it (a pasted "\r\n" included; the byte and its position are
// named), no host, no model.
Status check_endpoint(const ChatOptions& options);

// MEO_LLM_BASE_URL, MEO_LLM_MODEL, MEO_LLM_API_KEY (else OPENAI_API_KEY), over `defaults`.
ChatOptions options_from_environment(ChatOptions defaults = {});

class ChatClient {
 public:
  explicit ChatClient(ChatOptions options);
  ~ChatClient();
  ChatClient(const ChatClient&) = delete;
  ChatClient& operator=(const ChatClient&) = delete;

  // The assistant message's content. Errors: kInvalidArgument for missing options, kIoError for
  // transport failures, timeouts, exhausted retries and HTTP errors, kParseError for bodies that are
  // not a chat completion, kOutOfRange for replies over max_reply_bytes, kUnsupported when cancelled.
  Expected<std::string> complete(const std::vector<ChatMessage>& messages);

  const ChatOptions& options() const { return options_; }
  int attempts_made() const { return attempts_; }  // HTTP attempts of the last complete()

 private:
  ChatOptions options_;
  int attempts_ = 0;
};

}  // namespace meo::llm
