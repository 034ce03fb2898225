// The chat client's transport rules: only http:// and https:// endpoints (curl would read a local
// file:// and the error would echo it), no control character or space in the URL (refused before
// any request), a refused connection given up quickly, and 5xx replies still retried with backoff.
#include "meo/llm/chat_client.hpp"

#include <arpa/inet.h>
#include <gtest/gtest.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <fstream>
#include <string>

#include "scripted_llm_server.hpp"

namespace meo {
namespace {

using Clock = std::chrono::steady_clock;

std::vector<llm::ChatMessage> ask() { return {{"user", "hello"}}; }

llm::ChatOptions options(const std::string& url) {
  llm::ChatOptions o;
  o.base_url = url;
  o.model = "test-model";
  o.request_timeout_seconds = 5;
  o.deadline_seconds = 20;
  o.initial_backoff_seconds = 0.5;
  return o;
}

// A loopback port that nothing listens on: bound, then closed.
int closed_port() {
  const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
  EXPECT_GE(fd, 0);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  a.sin_port = 0;
  EXPECT_EQ(::bind(fd, reinterpret_cast<sockaddr*>(&a), sizeof(a)), 0);
  socklen_t len = sizeof(a);
  EXPECT_EQ(::getsockname(fd, reinterpret_cast<sockaddr*>(&a), &len), 0);
  const int port = ntohs(a.sin_port);
  ::close(fd);
  return port;
}

TEST(ChatClient, OnlyHttpAndHttpsEndpoints) {
  const std::string secret_file = "/tmp/meo_chat_client_secret.txt";
  std::ofstream(secret_file) << "TOP-SECRET-LINE\n";
  for (const std::string& url :
       {"file://" + secret_file + "#", std::string("file:///etc/passwd"), std::string("ftp://127.0.0.1/v1"),
        std::string("gopher://127.0.0.1/"), std::string("127.0.0.1:8080/v1"), std::string("dict://127.0.0.1:1/")}) {
    llm::ChatClient client(options(url));
    const auto start = Clock::now();
    auto r = client.complete(ask());
    ASSERT_FALSE(r.ok()) << url;
    EXPECT_EQ(r.status().code(), StatusCode::kInvalidArgument) << url;
    EXPECT_NE(r.status().message().find("must be an http:// or https:// URL"), std::string::npos)
        << r.status().message();
    EXPECT_EQ(r.status().message().find("TOP-SECRET"), std::string::npos) << "a local file leaked";
    EXPECT_EQ(r.status().message().find("root:"), std::string::npos) << "a local file leaked";
    EXPECT_EQ(client.attempts_made(), 0) << url << ": a request was made";
    EXPECT_LT(std::chrono::duration<double>(Clock::now() - start).count(), 0.5);
  }
  std::remove(secret_file.c_str());
  // The scheme in any case is still http.
  llm::ChatClient upper(options("HTTP://127.0.0.1:" + std::to_string(closed_port()) + "/v1"));
  auto r = upper.complete(ask());
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.status().code(), StatusCode::kIoError) << r.status().message();
}

// A base URL with a line end pasted into it (or any control character or space) used to be sent to
// curl, which failed it as malformed on every try of the backoff ladder (15.6 s).
TEST(ChatClient, ControlCharactersInTheUrlAreRefusedAtOnce) {
  const int port = closed_port();
  const std::string good = "http://user:TOP-SECRET@127.0.0.1:" + std::to_string(port) + "/v1";
  struct Case {
    std::string url;
    std::string named;
  };
  for (const Case& c : {Case{good + "\r\n", "carriage return (0x0d) at position " + std::to_string(good.size())},
                        Case{good + "\n", "line feed (0x0a)"}, Case{"http://127.0.0.1:1/v1 x", "space (0x20)"},
                        Case{"http://127.0.0.1\t:1/v1", "tab (0x09)"}, Case{"http://127.0.0.1:1/v\x01", "(0x01)"},
                        Case{"https://127.0.0.1:1/\x7f", "(0x7f)"}, Case{std::string("http://a\0b", 10), "(0x00)"},
                        Case{"https://", "has no host"}, Case{"http:///v1", "has no host"}}) {
    EXPECT_FALSE(llm::check_endpoint(options(c.url)).ok()) << c.named;
    llm::ChatClient client(options(c.url));
    const auto start = Clock::now();
    auto r = client.complete(ask());
    const double took = std::chrono::duration<double>(Clock::now() - start).count();
    ASSERT_FALSE(r.ok()) << c.named;
    EXPECT_EQ(r.status().code(), StatusCode::kInvalidArgument) << r.status().message();
    EXPECT_NE(r.status().message().find(c.named), std::string::npos) << r.status().message();
    EXPECT_EQ(r.status().message().find("TOP-SECRET"), std::string::npos) << "the URL's password leaked";
    EXPECT_EQ(client.attempts_made(), 0) << c.named << ": a request was made";
    EXPECT_LT(took, 0.1) << c.named;
    if (c.url == good + "\r\n") std::printf("CRLF base URL refused in %.3f ms\n", took * 1000);
  }
  EXPECT_TRUE(llm::check_endpoint(options(good)).ok());
  EXPECT_TRUE(llm::check_endpoint(options("HTTPS://api.example.com/v1/")).ok());
  auto no_model = options(good);
  no_model.model.clear();
  EXPECT_NE(llm::check_endpoint(no_model).message().find("no model"), std::string::npos);
}

TEST(ChatClient, ARefusedConnectionFailsQuickly) {
  const int port = closed_port();
  llm::ChatClient client(options("http://127.0.0.1:" + std::to_string(port) + "/v1"));
  const auto start = Clock::now();
  auto r = client.complete(ask());
  const double took = std::chrono::duration<double>(Clock::now() - start).count();
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.status().code(), StatusCode::kIoError);
  EXPECT_NE(r.status().message().find("connect"), std::string::npos) << r.status().message();
  EXPECT_LE(client.attempts_made(), 2);
  EXPECT_LT(took, 2.0) << "a refused connection took " << took << " s: " << r.status().message();
  std::printf("refused loopback connection: %d attempts in %.3f s\n", client.attempts_made(), took);
}

TEST(ChatClient, ServerErrorsAreStillRetried) {
  test::ScriptedLlmServer server({{503, "busy"}, {500, "down"}, {200, test::chat_reply("fine")}});
  auto o = options(server.base_url());
  o.initial_backoff_seconds = 0.05;
  llm::ChatClient client(o);
  auto r = client.complete(ask());
  ASSERT_TRUE(r.ok()) << r.status().message();
  EXPECT_EQ(*r, "fine");
  EXPECT_EQ(client.attempts_made(), 3);
  EXPECT_EQ(server.requests().size(), 3u);
}

TEST(ChatClient, TimeoutsAreStillRetried) {
  test::ScriptedLlmServer server({{200, test::chat_reply("late"), 1.0}, {200, test::chat_reply("fine")}});
  auto o = options(server.base_url());
  o.request_timeout_seconds = 0.3;
  o.initial_backoff_seconds = 0.05;
  llm::ChatClient client(o);
  auto r = client.complete(ask());
  ASSERT_TRUE(r.ok()) << r.status().message();
  EXPECT_EQ(*r, "fine");
  EXPECT_EQ(client.attempts_made(), 2);
}

}  // namespace
}  // namespace meo
