// The only file of the project that includes curl.
#include "meo/llm/chat_client.hpp"

#include <curl/curl.h>

#include <cctype>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <mutex>
#include <nlohmann/json.hpp>
#include <thread>

#include "meo/core/log.hpp"

namespace meo::llm {
namespace {

using Clock = std::chrono::steady_clock;

struct Transfer {
  std::string body;
  size_t limit = 0;
  bool too_large = false;
  long retry_after = -1;
  const std::function<bool()>* cancelled = nullptr;
};

size_t on_body(char* data, size_t size, size_t n, void* user) {
  auto* t = static_cast<Transfer*>(user);
  const size_t bytes = size * n;
  if (t->body.size() + bytes > t->limit) {
    t->too_large = true;
    return 0;  // aborts the transfer
  }
  t->body.append(data, bytes);
  return bytes;
}

size_t on_header(char* data, size_t size, size_t n, void* user) {
  auto* t = static_cast<Transfer*>(user);
  std::string h(data, size * n);
  const std::string key = "retry-after:";
  if (h.size() > key.size()) {
    std::string lower = h.substr(0, key.size());
    for (char& c : lower) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    if (lower == key) t->retry_after = std::atol(h.c_str() + key.size());
  }
  return size * n;
}

int on_progress(void* user, curl_off_t, curl_off_t, curl_off_t, curl_off_t) {
  auto* t = static_cast<Transfer*>(user);
  return (t->cancelled && *t->cancelled && (*t->cancelled)()) ? 1 : 0;
}

void global_init() {
  static std::once_flag once;
  std::call_once(once, [] { curl_global_init(CURL_GLOBAL_DEFAULT); });
}

std::string env(const char* name) {
  const char* v = std::getenv(name);
  return v ? v : "";
}

// Only http:// and https:// endpoints: curl would otherwise read file://, ftp://, dict://, ...
bool http_url(const std::string& url) {
  std::string head = url.substr(0, 8);
  for (char& c : head) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return head.rfind("http://", 0) == 0 || head.rfind("https://", 0) == 0;
}

// The scheme of a URL for a message (never the rest: it may hold a user name or a path).
std::string scheme_of(const std::string& url) {
  const size_t colon = url.find("://");
  if (colon == std::string::npos || colon > 16) return "a URL without a scheme";
  return "a " + url.substr(0, colon) + ":// URL";
}

// "carriage return (0x0d)" for a byte that may not appear in a URL.
std::string byte_name(unsigned char c) {
  char hex[8];
  std::snprintf(hex, sizeof(hex), "0x%02x", c);
  const char* name = c == '\r'   ? "carriage return"
                     : c == '\n' ? "line feed"
                     : c == '\t' ? "tab"
                     : c == ' '  ? "space"
                                 : "control character";
  return std::string(name) + " (" + hex + ")";
}

}  // namespace

Status check_endpoint(const ChatOptions& options) {
  const std::string& url = options.base_url;
  if (url.empty())
    return InvalidArgument("LLM: no endpoint: set MEO_LLM_BASE_URL (for example https://api.openai.com/v1)");
  if (!http_url(url)) {
    return InvalidArgument("LLM: the endpoint must be an http:// or https:// URL, got " + scheme_of(url));
  }
  // A URL never holds a space or a control character (RFC 3986); one pasted with its line end
  // ("...\r\n" from a file written on Windows) would otherwise fail every retry for the whole
  // backoff ladder. The message gives the position, never the URL (it may hold a user name).
  for (size_t i = 0; i < url.size(); ++i) {
    const unsigned char c = static_cast<unsigned char>(url[i]);
    if (c <= 0x20 || c == 0x7f) {
      return InvalidArgument(
          "LLM: the endpoint URL (" + scheme_of(url) + ", " + std::to_string(url.size()) + " characters) has a " +
          byte_name(c) + " at position " + std::to_string(i) +
          "; a URL may not contain spaces or control characters (check MEO_LLM_BASE_URL, --llm-url or "
          "llm_base_url for a trailing line end)");
    }
  }
  const size_t host = url.find("://") + 3;
  if (host >= url.size() || url[host] == '/' || url[host] == '?' || url[host] == '#') {
    return InvalidArgument("LLM: the endpoint URL (" + scheme_of(url) + ") has no host");
  }
  if (options.model.empty()) return InvalidArgument("LLM: no model: set MEO_LLM_MODEL");
  return Status::Ok();
}

namespace {

bool env_number(const char* name, double* out) {
  const std::string v = env(name);
  if (v.empty()) return false;
  char* end = nullptr;
  const double d = std::strtod(v.c_str(), &end);
  if (end == v.c_str() || *end != '\0' || !std::isfinite(d) || d < 0) {
    log(LogLevel::kWarning, std::string("LLM: ") + name + " is not a non-negative number; ignored");
    return false;
  }
  *out = d;
  return true;
}

}  // namespace

ChatOptions options_from_environment(ChatOptions o) {
  if (!env("MEO_LLM_BASE_URL").empty()) o.base_url = env("MEO_LLM_BASE_URL");
  if (!env("MEO_LLM_MODEL").empty()) o.model = env("MEO_LLM_MODEL");
  if (!env("MEO_LLM_API_KEY").empty()) o.api_key = env("MEO_LLM_API_KEY");
  // OPENAI_API_KEY is kept apart: auth_header_line() sends it to api.openai.com only.
  if (!env("OPENAI_API_KEY").empty()) o.openai_api_key = env("OPENAI_API_KEY");
  if (!env("MEO_LLM_API_KEY_HEADER").empty()) o.api_key_header = env("MEO_LLM_API_KEY_HEADER");
  double d = 0;
  if (env("MEO_LLM_TEMPERATURE") == "default") {
    o.temperature.reset();
  } else if (env_number("MEO_LLM_TEMPERATURE", &d)) {
    o.temperature = d;
  }
  if (env_number("MEO_LLM_MAX_TOKENS", &d)) o.max_tokens = static_cast<int>(d);
  if (env_number("MEO_LLM_SEED", &d)) o.seed = static_cast<long long>(d);
  if (env_number("MEO_LLM_TIMEOUT", &d) && d > 0) o.request_timeout_seconds = d;
  if (env_number("MEO_LLM_DEADLINE", &d) && d > 0) o.deadline_seconds = d;
  if (env_number("MEO_LLM_TRIES", &d) && d >= 1) o.max_tries = static_cast<int>(d);
  if (!env("MEO_LLM_EXTRA").empty()) o.extra_fields_json = env("MEO_LLM_EXTRA");
  const std::string structured = env("MEO_LLM_STRUCTURED");
  if (structured == "0" || structured == "none") {
    o.structured = "none";
  } else if (structured == "1" || structured == "schema" || structured == "grammar") {
    o.structured = structured == "grammar" ? "grammar" : "schema";
  } else if (!structured.empty()) {
    log(LogLevel::kWarning,
        "MEO_LLM_STRUCTURED=\"" + structured.substr(0, 40) + "\" is not schema, grammar or none; it is ignored");
  }
  return o;
}

std::string url_host(const std::string& url) {
  const size_t scheme = url.find("://");
  if (scheme == std::string::npos) return "";
  const size_t start = scheme + 3;
  size_t end = url.find_first_of("/?#", start);
  std::string authority = url.substr(start, end == std::string::npos ? std::string::npos : end - start);
  const size_t at = authority.rfind('@');
  if (at != std::string::npos) authority = authority.substr(at + 1);
  std::string host;
  if (!authority.empty() && authority[0] == '[') {
    host = authority.substr(0, authority.find(']') + 1);
  } else {
    host = authority.substr(0, authority.find(':'));
  }
  while (!host.empty() && host.back() == '.') host.pop_back();  // "api.openai.com." is the same host
  for (char& c : host) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return host;
}

std::string completions_url(const std::string& base_url) {
  const size_t q = base_url.find('?');
  std::string path = base_url.substr(0, q);
  const std::string query = q == std::string::npos ? "" : base_url.substr(q);
  while (!path.empty() && path.back() == '/') path.pop_back();
  return path + "/chat/completions" + query;
}

std::string auth_header_line(const ChatOptions& o) {
  const std::string host = url_host(o.base_url);
  std::string key = o.api_key;
  if (key.empty() && host == "api.openai.com") key = o.openai_api_key;
  if (key.empty()) return "";
  std::string header = o.api_key_header;
  const std::string azure = ".openai.azure.com";
  if (header.empty() && host.size() > azure.size() &&
      host.compare(host.size() - azure.size(), azure.size(), azure) == 0)
    header = "api-key";
  if (header.empty() || header == "Authorization" || header == "authorization") return "Authorization: Bearer " + key;
  return header + ": " + key;
}

// The options of one POST: its body, the reply callbacks, timeouts, http(s) only, the CA bundle.
static void set_request(CURL* curl, const std::string& url, curl_slist* headers, const std::string& payload,
                        Transfer* transfer, double timeout) {
  Transfer& t = *transfer;
  curl_easy_setopt(curl, CURLOPT_URL, url.c_str());
  curl_easy_setopt(curl, CURLOPT_HTTPHEADER, headers);
  curl_easy_setopt(curl, CURLOPT_POSTFIELDS, payload.c_str());
  curl_easy_setopt(curl, CURLOPT_POSTFIELDSIZE, static_cast<long>(payload.size()));
  curl_easy_setopt(curl, CURLOPT_WRITEFUNCTION, on_body);
  curl_easy_setopt(curl, CURLOPT_WRITEDATA, &t);
  curl_easy_setopt(curl, CURLOPT_HEADERFUNCTION, on_header);
  curl_easy_setopt(curl, CURLOPT_HEADERDATA, &t);
  curl_easy_setopt(curl, CURLOPT_XFERINFOFUNCTION, on_progress);
  curl_easy_setopt(curl, CURLOPT_XFERINFODATA, &t);
  curl_easy_setopt(curl, CURLOPT_NOPROGRESS, 0L);
  curl_easy_setopt(curl, CURLOPT_TIMEOUT_MS, static_cast<long>(std::max(1.0, timeout * 1000)));
  curl_easy_setopt(curl, CURLOPT_CONNECTTIMEOUT_MS, static_cast<long>(std::max(1.0, std::min(timeout, 10.0) * 1000)));
  curl_easy_setopt(curl, CURLOPT_NOSIGNAL, 1L);
  // http and https only, for the request and for any redirect it follows.
#if LIBCURL_VERSION_NUM >= 0x075500
  curl_easy_setopt(curl, CURLOPT_PROTOCOLS_STR, "http,https");
  curl_easy_setopt(curl, CURLOPT_REDIR_PROTOCOLS_STR, "http,https");
#else
  curl_easy_setopt(curl, CURLOPT_PROTOCOLS, static_cast<long>(CURLPROTO_HTTP | CURLPROTO_HTTPS));
  curl_easy_setopt(curl, CURLOPT_REDIR_PROTOCOLS, static_cast<long>(CURLPROTO_HTTP | CURLPROTO_HTTPS));
#endif
  if (!env("CURL_CA_BUNDLE").empty()) {
    curl_easy_setopt(curl, CURLOPT_CAINFO, env("CURL_CA_BUNDLE").c_str());
  } else if (!env("SSL_CERT_FILE").empty()) {
    curl_easy_setopt(curl, CURLOPT_CAINFO, env("SSL_CERT_FILE").c_str());
  }
}

ChatClient::ChatClient(ChatOptions options) : options_(std::move(options)) { global_init(); }
ChatClient::~ChatClient() = default;

Expected<std::string> ChatClient::complete(const std::vector<ChatMessage>& messages) {
  auto r = complete_reply(messages);
  if (!r.ok()) return r.status();
  if (!r->has_content) return ParseError("LLM: the reply's message has no text content");
  return r->content;
}

namespace {

// MEO_LLM_EXTRA's fields over the request's (never its messages).
Status add_extra_fields(const std::string& extra_fields_json, nlohmann::ordered_json* req) {
  nlohmann::ordered_json extra;
  try {
    extra = nlohmann::ordered_json::parse(extra_fields_json);
  } catch (const nlohmann::json::exception& e) {
    return InvalidArgument(std::string("LLM: the extra request fields (MEO_LLM_EXTRA) are not JSON (") + e.what() +
                           ")");
  }
  if (!extra.is_object()) return InvalidArgument("LLM: the extra request fields (MEO_LLM_EXTRA) must be a JSON object");
  for (auto it = extra.begin(); it != extra.end(); ++it) {
    if (it.key() == "messages") return InvalidArgument("LLM: the extra request fields may not replace \"messages\"");
    (*req)[it.key()] = it.value();
  }
  return Status::Ok();
}

// The request body: model, messages, the sampling options set, the response format or grammar.
Expected<std::string> request_payload(const ChatOptions& options, const std::vector<ChatMessage>& messages,
                                      const std::string& response_format_json, const std::string& grammar) {
  // Ordered: the schema's property order ("reasoning" first) is the order a constrained model writes in.
  nlohmann::ordered_json req = {{"model", options.model}, {"messages", nlohmann::ordered_json::array()}};
  if (options.temperature) req["temperature"] = *options.temperature;
  if (options.max_tokens > 0) req["max_tokens"] = options.max_tokens;
  if (options.seed) req["seed"] = *options.seed;
  for (const ChatMessage& m : messages) req["messages"].push_back({{"role", m.role}, {"content", m.content}});
  if (!response_format_json.empty()) {
    try {
      req["response_format"] = nlohmann::ordered_json::parse(response_format_json);
    } catch (const nlohmann::json::exception& e) {
      return InvalidArgument(std::string("LLM: the response format is not JSON (") + e.what() + ")");
    }
  }
  if (!grammar.empty()) req["grammar"] = grammar;
  if (!options.extra_fields_json.empty()) {
    if (Status s = add_extra_fields(options.extra_fields_json, &req); !s.ok()) return s;
  }
  // Invalid UTF-8 anywhere in the request (a note, a reading) is replaced, not thrown.
  return req.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
}

// One POST of the payload: the reply's body in `t`, curl's result and the HTTP status.
Status post(const std::string& url, const std::string& auth, const std::string& payload, double timeout, Transfer* t,
            CURLcode* rc, long* status) {
  CURL* curl = curl_easy_init();
  if (!curl) return IoError("LLM: cannot start a curl session");
  curl_slist* headers = nullptr;
  headers = curl_slist_append(headers, "Content-Type: application/json");
  if (!auth.empty()) headers = curl_slist_append(headers, auth.c_str());
  set_request(curl, url, headers, payload, t, timeout);
  *rc = curl_easy_perform(curl);
  *status = 0;
  curl_easy_getinfo(curl, CURLINFO_RESPONSE_CODE, status);
  curl_slist_free_all(headers);
  curl_easy_cleanup(curl);
  return Status::Ok();
}

// An HTTP 200 reply: its first choice's text, finish reason and tool calls.
Expected<ChatReply> read_completion(const std::string& body, const std::string& shown) {
  try {
    const auto j = nlohmann::json::parse(body);
    const auto& choice = j.at("choices").at(0);
    const auto& message = choice.at("message");
    ChatReply out;
    if (auto c = message.find("content"); c != message.end() && c->is_string()) {
      out.has_content = true;
      out.content = c->get<std::string>();
    }
    if (auto f = choice.find("finish_reason"); f != choice.end() && f->is_string()) out.finish_reason = *f;
    if (auto tc = message.find("tool_calls"); tc != message.end() && tc->is_array() && !tc->empty()) {
      out.tool_calls = static_cast<int>(tc->size());
      const auto& fn = (*tc)[0].value("function", nlohmann::json::object());
      out.tool_call_text =
          fn.value("name", std::string("?")) + "(" +
          (fn.contains("arguments") && fn["arguments"].is_string() ? fn["arguments"].get<std::string>().substr(0, 200)
                                                                   : std::string()) +
          ")";
    }
    return out;
  } catch (const nlohmann::json::exception& e) {
    return ParseError("LLM: the reply from " + shown + " is not a chat completion (" + std::string(e.what()) + ")");
  }
}

// The error message of a refusing reply (OpenAI's error.message), else the body's start.
std::string error_detail(const std::string& body) {
  std::string detail;
  try {
    detail = nlohmann::json::parse(body).at("error").at("message").get<std::string>();
  } catch (const std::exception&) {
    detail = body.substr(0, 200);
  }
  return detail;
}

// Sleeps `wait` seconds in small steps, so cancellation stays responsive.
Status sleep_unless_cancelled(double wait, const std::function<bool()>& cancelled) {
  const auto until = Clock::now() + std::chrono::duration<double>(wait);
  while (Clock::now() < until) {
    if (cancelled && cancelled()) return Cancelled("LLM: cancelled");
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return Status::Ok();
}

}  // namespace

Expected<ChatReply> ChatClient::complete_reply(const std::vector<ChatMessage>& messages,
                                               const std::string& response_format_json, const std::string& grammar) {
  attempts_ = 0;
  failure_ = {};
  if (Status s = check_endpoint(options_); !s.ok()) return s;
  const std::string url = completions_url(options_.base_url);
  // Error messages name the URL without its query (Azure's may hold more than the version).
  const std::string shown = url.substr(0, url.find('?'));
  auto payload = request_payload(options_, messages, response_format_json, grammar);
  if (!payload.ok()) return payload.status();
  const std::string auth = auth_header_line(options_);

  const auto start = Clock::now();
  auto left = [&] { return options_.deadline_seconds - std::chrono::duration<double>(Clock::now() - start).count(); };
  double backoff = options_.initial_backoff_seconds;
  std::string last_error;
  int unreachable_tries = 0;
  constexpr double kUnreachableRetrySeconds = 0.2;
  while (attempts_ < options_.max_attempts) {
    if (left() <= 0) break;
    ++attempts_;
    Transfer t;
    t.limit = options_.max_reply_bytes;
    t.cancelled = &options_.cancelled;
    CURLcode rc = CURLE_OK;
    long status = 0;
    if (Status s = post(url, auth, *payload, std::min(options_.request_timeout_seconds, left()), &t, &rc, &status);
        !s.ok()) {
      return s;
    }

    if (rc == CURLE_ABORTED_BY_CALLBACK) return Cancelled("LLM: cancelled");
    if (t.too_large) {
      return OutOfRange("LLM: the reply from " + shown + " is larger than " + std::to_string(options_.max_reply_bytes) +
                        " bytes");
    }
    bool retry = false;
    // A refused connection (nothing listens there) or an unknown host is not a busy server: one
    // quick retry, then give up, instead of the whole backoff ladder.
    const bool unreachable = rc == CURLE_COULDNT_CONNECT || rc == CURLE_COULDNT_RESOLVE_HOST;
    if (rc == CURLE_UNSUPPORTED_PROTOCOL) {
      return InvalidArgument("LLM: " + shown + ": only http:// and https:// are allowed");
    }
    // A URL curl cannot parse stays unparsable: no retry (the message names the scheme only).
    if (rc == CURLE_URL_MALFORMAT) {
      return InvalidArgument("LLM: the endpoint URL (" + scheme_of(url) + ") is malformed: " + curl_easy_strerror(rc));
    }
    if (rc != CURLE_OK) {
      last_error = std::string(rc == CURLE_OPERATION_TIMEDOUT ? "no reply within the timeout" : curl_easy_strerror(rc));
      retry = !unreachable || ++unreachable_tries < 2;
    } else if (status == 429 || status >= 500) {
      last_error = "HTTP " + std::to_string(status);
      failure_.http_status = status;
      retry = true;
    } else if (status != 200) {
      const std::string detail = error_detail(t.body);
      failure_ = {status, detail};
      return IoError("LLM: " + shown + " answered HTTP " + std::to_string(status) +
                     (detail.empty() ? "" : ": " + detail));
    } else {
      return read_completion(t.body, shown);
    }
    if (!retry) break;
    double wait = t.retry_after >= 0 ? static_cast<double>(t.retry_after) : backoff;
    if (unreachable) wait = kUnreachableRetrySeconds;
    backoff *= 2;
    if (wait >= left()) break;
    log(LogLevel::kInfo, "LLM: " + last_error + "; retrying in " + std::to_string(wait).substr(0, 4) + " s");
    if (Status s = sleep_unless_cancelled(wait, options_.cancelled); !s.ok()) return s;
  }
  const double took = options_.deadline_seconds - left();
  char seconds[32];
  std::snprintf(seconds, sizeof(seconds), took < 10 ? "%.1f" : "%.0f", took);
  failure_.detail = last_error;
  return IoError("LLM: " + shown + " gave no usable reply after " + std::to_string(attempts_) + " attempt" +
                 (attempts_ == 1 ? "" : "s") + " in " + seconds + " s (last: " + last_error + ")");
}

}  // namespace meo::llm
