// An OpenAI-compatible chat-completions client over libcurl (OpenAI, Azure-style base URLs, Ollama,
// llama.cpp server, vLLM): POST {base_url}/chat/completions. Retries with exponential backoff on
// 429 and 5xx (honouring Retry-After), a timeout per request and a total deadline, cancellation
// through a callback. The API key is sent as a bearer token (or an `api-key` header, Azure) and never
// appears in an error message. A base URL may carry a query (Azure's ?api-version=...): the path
// /chat/completions goes before it. docs/NATURAL_LANGUAGE.md, "The LLM translator", lists the settings.
// Proxies come from the usual curl environment (http_proxy, https_proxy, no_proxy); a CA bundle
// from CURL_CA_BUNDLE or SSL_CERT_FILE.
#pragma once

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "meo/core/status.hpp"
#include "meo/llm/prompt.hpp"

namespace meo::llm {

struct ChatOptions {
  std::string base_url;  // e.g. "https://api.openai.com/v1" or "http://127.0.0.1:8080/v1"
  std::string model;
  std::string api_key;  // may be empty (local servers); sent to the configured host
  // OPENAI_API_KEY: sent only when the base URL's host is api.openai.com, never to another host (a
  // local server or a proxy would otherwise receive the user's OpenAI key).
  std::string openai_api_key;
  // The header the key goes in: "" for "Authorization: Bearer KEY", else "NAME: KEY" ("api-key" for
  // Azure; chosen by default for hosts ending in .openai.azure.com).
  std::string api_key_header;
  std::optional<double> temperature = 0.2;  // nullopt: not sent (the server's default); 0 is sent as 0
  int max_tokens = 0;                       // 0: not sent
  std::optional<long long> seed;            // not sent when unset
  std::string extra_fields_json;            // a JSON object merged into every request body ("" none)
  // LlmTranslator's structured output (docs/NATURAL_LANGUAGE.md): "schema" (response_format
  // json_schema, the default), "grammar" (a GBNF `grammar` field, as llama.cpp's server takes) or
  // "none" (MEO_LLM_STRUCTURED, --llm-structured).
  std::string structured = "schema";
  int max_tries = 3;  // LlmTranslator: model replies per instruction (MEO_LLM_TRIES)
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

// Over `defaults`: MEO_LLM_BASE_URL, MEO_LLM_MODEL, MEO_LLM_API_KEY (api_key), OPENAI_API_KEY
// (openai_api_key, used for api.openai.com only), MEO_LLM_API_KEY_HEADER, MEO_LLM_TEMPERATURE (a
// number, or "default" for none sent), MEO_LLM_MAX_TOKENS, MEO_LLM_SEED, MEO_LLM_TIMEOUT (seconds per
// request), MEO_LLM_DEADLINE, MEO_LLM_EXTRA (a JSON object), MEO_LLM_STRUCTURED ("schema", "grammar",
// "none"; 0 is "none"). A value that does not parse is ignored with a warning in the log.
ChatOptions options_from_environment(ChatOptions defaults = {});

// The lower-case host of a URL ("api.openai.com"), without user name or port; "" when none.
std::string url_host(const std::string& url);
// {base_url without its query}/chat/completions{?query}.
std::string completions_url(const std::string& base_url);
// The key a request to options.base_url carries, and the header line ("" when no key is sent).
std::string auth_header_line(const ChatOptions& options);

// One chat completion's first choice.
struct ChatReply {
  bool has_content = false;  // false: "content" was null or missing
  std::string content;
  std::string finish_reason;   // "stop", "length", "tool_calls", ... ("" when absent)
  int tool_calls = 0;          // entries of message.tool_calls
  std::string tool_call_text;  // the first tool call's name and arguments, for messages
};

// How a failed complete_reply() ended, for callers that react to an HTTP error (the translator's
// response_format fallback): the status and the error's text (never the key).
struct ChatFailure {
  long http_status = 0;
  std::string detail;
};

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
  // The whole first choice. `response_format_json`, when not empty, is sent as "response_format";
  // `grammar`, when not empty, as "grammar" (a GBNF grammar, llama.cpp's server).
  Expected<ChatReply> complete_reply(const std::vector<ChatMessage>& messages,
                                     const std::string& response_format_json = "", const std::string& grammar = "");
  const ChatFailure& last_failure() const { return failure_; }

  const ChatOptions& options() const { return options_; }
  int attempts_made() const { return attempts_; }  // HTTP attempts of the last complete()

 private:
  ChatOptions options_;
  int attempts_ = 0;
  ChatFailure failure_;
};

}  // namespace meo::llm
