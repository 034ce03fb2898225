// What the LLM path sends (issue 30), captured by the scripted server on 127.0.0.1: the JSON schema
// by default, the key rules (MEO_LLM_API_KEY to the configured host, OPENAI_API_KEY to
// api.openai.com only), Azure-style URLs with a query and an api-key header, and the settings
// (temperature 0, max_tokens, seed, extra fields) from options and from the environment.
#include <gtest/gtest.h>
#include <stdlib.h>

#include <nlohmann/json.hpp>

#include "manifest.hpp"
#include "meo/core/bvh/bvh_reader.hpp"
#include "meo/core/session/session.hpp"
#include "meo/llm/chat_client.hpp"
#include "meo/llm/llm_translator.hpp"
#include "scripted_llm_server.hpp"

namespace meo {
namespace {

using test::chat_reply;
using test::ScriptedLlmServer;

const std::string kProgram =
    "```python\ndef edit():\n    load_motion(\"motion_0\")\n"
    "    do_translate(\"left_hand\", \"up\", at_global_moment(\"middle_of_motion\"))\n    "
    "save_motion(\"motion_1\")\n```";

Session walk() {
  auto m = read_bvh_file(test::mocap_file("cmu-cc/002_01.bvh"));
  EXPECT_TRUE(m.ok());
  auto s = Session::from_source(*m);
  EXPECT_TRUE(s.ok());
  return std::move(s).value();
}

// Sets environment variables for one test and restores them after.
class Env {
 public:
  void set(const char* name, const char* value) {
    const char* old = std::getenv(name);
    saved_.push_back({name, old ? std::optional<std::string>(old) : std::nullopt});
    if (value) {
      ::setenv(name, value, 1);
    } else {
      ::unsetenv(name);
    }
  }
  ~Env() {
    for (auto it = saved_.rbegin(); it != saved_.rend(); ++it) {
      if (it->second) {
        ::setenv(it->first.c_str(), it->second->c_str(), 1);
      } else {
        ::unsetenv(it->first.c_str());
      }
    }
  }

 private:
  std::vector<std::pair<std::string, std::optional<std::string>>> saved_;
};

// Clears every MEO_LLM_* and OPENAI_API_KEY variable the test did not set.
void clear_llm_env(Env* env) {
  for (const char* n : {"MEO_LLM_BASE_URL", "MEO_LLM_MODEL", "MEO_LLM_API_KEY", "OPENAI_API_KEY",
                        "MEO_LLM_API_KEY_HEADER", "MEO_LLM_TEMPERATURE", "MEO_LLM_MAX_TOKENS", "MEO_LLM_SEED",
                        "MEO_LLM_TIMEOUT", "MEO_LLM_DEADLINE", "MEO_LLM_EXTRA", "MEO_LLM_STRUCTURED"}) {
    env->set(n, nullptr);
  }
}

nlohmann::json body(const ScriptedLlmServer& server, size_t i = 0) {
  return nlohmann::json::parse(server.requests().at(i));
}

TEST(LlmRequest, TheSchemaIsSentByDefault) {
  ScriptedLlmServer server({{200, chat_reply(kProgram)}});
  Session s = walk();
  llm::ChatOptions o;
  o.base_url = server.base_url();
  o.model = "m";
  llm::LlmTranslator t(o);
  ASSERT_TRUE(s.edit("raise your left hand", t).ok());
  const auto b = body(server);
  ASSERT_TRUE(b.contains("response_format"));
  EXPECT_EQ(b["response_format"]["type"], "json_schema");
  EXPECT_EQ(b["response_format"]["json_schema"]["strict"], true);
  const auto& props = b["response_format"]["json_schema"]["schema"]["properties"];
  EXPECT_TRUE(props.contains("reasoning"));
  // As sent, "reasoning" is the schema's first property: a constrained model writes it first.
  const auto ordered = nlohmann::ordered_json::parse(server.requests().at(0));
  EXPECT_EQ(ordered["response_format"]["json_schema"]["schema"]["properties"].begin().key(), "reasoning");
  EXPECT_TRUE(props.contains("kind"));
  EXPECT_NE(b["response_format"].dump().find("\"left_hand\""), std::string::npos);
  // The system message describes the JSON form.
  EXPECT_NE(b["messages"][0]["content"].get<std::string>().find("\"not_understood\""), std::string::npos);
  // Turned off: no response_format, fenced Python asked for.
  ScriptedLlmServer plain({{200, chat_reply(kProgram)}});
  o.base_url = plain.base_url();
  o.structured = "none";
  llm::LlmTranslator t2(o);
  Session s2 = walk();
  ASSERT_TRUE(s2.edit("raise your left hand", t2).ok());
  EXPECT_FALSE(body(plain).contains("response_format"));
  EXPECT_FALSE(body(plain).contains("grammar"));
}

// "grammar" (llama.cpp's server): the GBNF grammar of the same form as the request's "grammar", no
// response_format; the reply is the JSON object. A server that refuses it with a 400 gets fenced
// Python from then on, like a refused schema.
TEST(LlmRequest, TheGrammarIsSentWhenAskedFor) {
  const std::string json_reply =
      R"({"reasoning":"raise the left hand at mid-walk","kind":"program","message":null,"load":"motion_0",)"
      R"("save":"motion_1","ops":[{"op":"translate","joint":"left_hand","direction":"up","amount":null,)"
      R"("time":{"fn":"at_global_moment","moment":"middle_of_motion"}}]})";
  ScriptedLlmServer server({{200, chat_reply(json_reply)}});
  Session s = walk();
  llm::ChatOptions o;
  o.base_url = server.base_url();
  o.model = "m";
  o.structured = "grammar";
  llm::LlmTranslator t(o);
  auto r = s.edit("raise your left hand", t);
  ASSERT_TRUE(r.ok()) << r.status().message();
  const auto b = body(server);
  EXPECT_FALSE(b.contains("response_format"));
  ASSERT_TRUE(b.contains("grammar"));
  const std::string g = b["grammar"].get<std::string>();
  EXPECT_EQ(g.rfind("root ::= ", 0), 0u) << g.substr(0, 200);
  EXPECT_NE(g.find("\"\\\"left_hand\\\"\""), std::string::npos);
  EXPECT_NE(b["messages"][0]["content"].get<std::string>().find("\"not_understood\""), std::string::npos);

  ScriptedLlmServer refusing(
      {{400, R"({"error":{"message":"grammar is not supported"}})"}, {200, chat_reply(kProgram)}});
  o.base_url = refusing.base_url();
  llm::LlmTranslator t2(o);
  Session s2 = walk();
  ASSERT_TRUE(s2.edit("raise your left hand", t2).ok());
  ASSERT_EQ(refusing.requests().size(), 2u);
  EXPECT_FALSE(body(refusing, 1).contains("grammar"));
  EXPECT_FALSE(t2.structured());
}

TEST(LlmRequest, KeysGoOnlyWhereTheyBelong) {
  Env env;
  clear_llm_env(&env);
  env.set("OPENAI_API_KEY", "sk-openai-secret");
  {
    // OPENAI_API_KEY is never sent to another base URL.
    ScriptedLlmServer server({{200, chat_reply("hi")}});
    env.set("MEO_LLM_BASE_URL", server.base_url().c_str());
    env.set("MEO_LLM_MODEL", "m");
    llm::ChatClient c(llm::options_from_environment());
    ASSERT_TRUE(c.complete({{"user", "x"}}).ok());
    EXPECT_EQ(server.authorization_headers().at(0), "");
    EXPECT_EQ(server.requests().at(0).find("sk-openai"), std::string::npos);
  }
  {
    // MEO_LLM_API_KEY is sent to the configured host.
    ScriptedLlmServer server({{200, chat_reply("hi")}});
    env.set("MEO_LLM_BASE_URL", server.base_url().c_str());
    env.set("MEO_LLM_API_KEY", "meo-key");
    llm::ChatClient c(llm::options_from_environment());
    ASSERT_TRUE(c.complete({{"user", "x"}}).ok());
    EXPECT_EQ(server.authorization_headers().at(0), "Bearer meo-key");
  }
  // The OpenAI key goes to api.openai.com itself, and to no look-alike.
  llm::ChatOptions o;
  o.openai_api_key = "sk-openai-secret";
  for (const char* url :
       {"https://api.openai.com/v1", "https://API.OpenAI.com:443/v1/", "https://api.openai.com./v1"}) {
    o.base_url = url;
    EXPECT_EQ(llm::auth_header_line(o), "Authorization: Bearer sk-openai-secret") << url;
  }
  for (const char* url : {"https://api.openai.com.evil.example/v1", "https://evil.example/api.openai.com/v1",
                          "https://api.openai.com@evil.example/v1", "http://127.0.0.1:8080/v1",
                          "https://my-proxy.example/v1?host=api.openai.com"}) {
    o.base_url = url;
    EXPECT_EQ(llm::auth_header_line(o), "") << url;
  }
  o.api_key = "meo-key";
  o.base_url = "http://127.0.0.1:8080/v1";
  EXPECT_EQ(llm::auth_header_line(o), "Authorization: Bearer meo-key");
}

TEST(LlmRequest, AzureStyleUrlsAndTheApiKeyHeader) {
  ScriptedLlmServer server({{200, chat_reply("hi")}});
  const std::string root = server.base_url().substr(0, server.base_url().size() - 3);  // without "/v1"
  llm::ChatOptions o;
  o.base_url = root + "/openai/deployments/gpt4o?api-version=2024-06-01";
  o.model = "gpt4o";
  o.api_key = "azure-key";
  o.api_key_header = "api-key";
  llm::ChatClient c(o);
  auto r = c.complete({{"user", "x"}});
  ASSERT_TRUE(r.ok()) << r.status().message();
  EXPECT_EQ(server.targets().at(0), "/openai/deployments/gpt4o/chat/completions?api-version=2024-06-01");
  EXPECT_EQ(server.header_values("api-key").at(0), "azure-key");
  EXPECT_EQ(server.authorization_headers().at(0), "");
  EXPECT_EQ(llm::completions_url("https://x.openai.azure.com/openai/deployments/d/?api-version=1"),
            "https://x.openai.azure.com/openai/deployments/d/chat/completions?api-version=1");
  // Azure hosts get the api-key header without being told.
  llm::ChatOptions azure;
  azure.base_url = "https://res.openai.azure.com/openai/deployments/d?api-version=1";
  azure.api_key = "k";
  EXPECT_EQ(llm::auth_header_line(azure), "api-key: k");
}

TEST(LlmRequest, TemperatureZeroAndTheOtherSettingsReachTheServer) {
  ScriptedLlmServer server({{200, chat_reply("a")}, {200, chat_reply("b")}, {200, chat_reply("c")}});
  llm::ChatOptions o;
  o.base_url = server.base_url();
  o.model = "m";
  o.temperature = 0.0;
  o.max_tokens = 700;
  o.seed = 42;
  o.extra_fields_json = R"({"top_p":0.5,"stop":["\n\n\n"]})";
  {
    llm::ChatClient c(o);
    ASSERT_TRUE(c.complete({{"user", "x"}}).ok());
  }
  auto b = body(server, 0);
  ASSERT_TRUE(b.contains("temperature"));
  EXPECT_TRUE(b["temperature"].is_number());
  EXPECT_EQ(b["temperature"].get<double>(), 0.0);
  EXPECT_EQ(b["max_tokens"], 700);
  EXPECT_EQ(b["seed"], 42);
  EXPECT_EQ(b["top_p"], 0.5);
  EXPECT_EQ(b["stop"][0], "\n\n\n");
  // Unset: not sent at all (the server's default).
  o.temperature.reset();
  o.max_tokens = 0;
  o.seed.reset();
  o.extra_fields_json.clear();
  {
    llm::ChatClient c(o);
    ASSERT_TRUE(c.complete({{"user", "x"}}).ok());
  }
  b = body(server, 1);
  EXPECT_FALSE(b.contains("temperature"));
  EXPECT_FALSE(b.contains("max_tokens"));
  EXPECT_FALSE(b.contains("seed"));
  // From the environment: 0 is 0, not "the default".
  Env env;
  clear_llm_env(&env);
  env.set("MEO_LLM_BASE_URL", server.base_url().c_str());
  env.set("MEO_LLM_MODEL", "m");
  env.set("MEO_LLM_TEMPERATURE", "0");
  env.set("MEO_LLM_MAX_TOKENS", "512");
  env.set("MEO_LLM_SEED", "7");
  env.set("MEO_LLM_TIMEOUT", "12");
  env.set("MEO_LLM_STRUCTURED", "0");
  const llm::ChatOptions e = llm::options_from_environment();
  EXPECT_EQ(e.temperature, std::optional<double>(0.0));
  EXPECT_EQ(e.request_timeout_seconds, 12);
  EXPECT_EQ(e.structured, "none");
  env.set("MEO_LLM_STRUCTURED", "grammar");
  EXPECT_EQ(llm::options_from_environment().structured, "grammar");
  env.set("MEO_LLM_STRUCTURED", "xml");  // not a mode: ignored with a warning, the default kept
  EXPECT_EQ(llm::options_from_environment().structured, "schema");
  env.set("MEO_LLM_STRUCTURED", "0");
  {
    llm::ChatClient c(e);
    ASSERT_TRUE(c.complete({{"user", "x"}}).ok());
  }
  b = body(server, 2);
  EXPECT_EQ(b["temperature"].get<double>(), 0.0);
  EXPECT_EQ(b["max_tokens"], 512);
  EXPECT_EQ(b["seed"], 7);
  // Extra fields that are not a JSON object are refused before any request.
  o.extra_fields_json = "[1]";
  llm::ChatClient bad(o);
  auto r = bad.complete({{"user", "x"}});
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.status().message().find("must be a JSON object"), std::string::npos);
  EXPECT_EQ(server.requests().size(), 3u);
}

// The prompt grounds the clip: every occurrence of a repeated moment (the walk's two left-foot peaks,
// the error message's "2 times (frames 49, 115)"), the hands' furthest and closest frames, the
// duration in seconds and the playhead.
TEST(LlmRequest, ThePromptListsEveryOccurrenceAndThePlayhead) {
  ScriptedLlmServer server({{200, chat_reply(kProgram)}});
  llm::ChatOptions o;
  o.base_url = server.base_url();
  o.model = "m";
  llm::LlmTranslator t(o);
  Session s = walk();
  s.set_playhead(42);
  ASSERT_TRUE(s.edit("raise your left hand", t).ok());
  const std::string u = body(server)["messages"][1]["content"].get<std::string>();
  const size_t from = u.find("# What motion_0 does");
  ASSERT_NE(from, std::string::npos);
  EXPECT_NE(u.find("#   left_foot highest 2 times (frames 49, 115)"), std::string::npos);
  EXPECT_NE(u.find("#   left_hand furthest_from_body 1 time (frame "), std::string::npos);
  EXPECT_NE(u.find("#   right_hand closest_to_body"), std::string::npos);
  EXPECT_NE(u.find("(171 frames at 60 fps, 2.85 s)"), std::string::npos);
  EXPECT_NE(u.find("is at frame 42."), std::string::npos);
}

// docs/NATURAL_LANGUAGE.md, "Servers": the llama.cpp, vLLM and Ollama lines, with the fake's port in
// place of theirs. Each edits, sends the schema and the documented model, and no key (an
// OPENAI_API_KEY in the environment stays home).
TEST(LlmRequest, TheDocumentedServerLines) {
  struct Line {
    const char* server;
    const char* model;
    const char* temperature;  // MEO_LLM_TEMPERATURE, or nullptr
  };
  for (const Line& line : {Line{"llama.cpp", "local", nullptr}, Line{"vLLM", "Qwen/Qwen2.5-7B-Instruct", nullptr},
                           Line{"Ollama", "qwen2.5:7b", "0"}}) {
    SCOPED_TRACE(line.server);
    Env env;
    clear_llm_env(&env);
    ScriptedLlmServer server({{200, chat_reply(kProgram)}});
    env.set("OPENAI_API_KEY", "sk-openai-secret");
    env.set("MEO_LLM_BASE_URL", server.base_url().c_str());
    env.set("MEO_LLM_MODEL", line.model);
    if (line.temperature) env.set("MEO_LLM_TEMPERATURE", line.temperature);
    llm::LlmTranslator t(llm::options_from_environment());
    Session s = walk();
    auto r = s.edit("raise your left hand", t);
    ASSERT_TRUE(r.ok()) << r.status().message();
    ASSERT_EQ(server.requests().size(), 1u);
    const auto b = body(server);
    EXPECT_EQ(b["model"], line.model);
    EXPECT_TRUE(b.contains("response_format"));
    EXPECT_EQ(b["temperature"].get<double>(), line.temperature ? 0.0 : 0.2);
    EXPECT_EQ(server.authorization_headers().at(0), "");
    EXPECT_EQ(server.targets().at(0), "/v1/chat/completions");
  }
}

}  // namespace
}  // namespace meo
