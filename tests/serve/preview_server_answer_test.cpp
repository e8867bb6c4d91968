// PreviewServer::answer, the socket-free way into the server that the fuzzer
// (fuzz/serve_request_fuzzer.cpp) uses: raw request bytes get the answers
// docs/serve.md gives for them over a socket — the same Host check, routes,
// edits and statuses — without bind() or a listening thread.
#include "serve/preview_server.h"
#include "serve/preview_session.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <unistd.h>

#include <filesystem>
#include <fstream>

namespace limner {
namespace {

namespace fs = std::filesystem;

class PreviewServerAnswerTest : public ::testing::Test {
 protected:
  void SetUp() override {
    folder_ = fs::temp_directory_path() / ("limner-answer-test-" + std::to_string(::getpid()));
    fs::remove_all(folder_);
    fs::create_directories(folder_);
    std::ofstream(folder_ / "scene.json") << R"({"render": {"width": 32, "height": 24, "spp": 1},
      "objects": [{"mesh": "builtin:sphere", "style": "clay"}],
      "styles": {"clay": {"look": "phong", "diffuse_color": "#c08a5a"}}})";
    session_ = std::make_unique<PreviewSession>(preview_source_for_file(folder_ / "scene.json"));
    server_ = std::make_unique<PreviewServer>(*session_, PreviewServerOptions{});
  }
  void TearDown() override {
    server_.reset();
    session_.reset();
    fs::remove_all(folder_);
  }

  static std::string get(const std::string& path, const std::string& host = "127.0.0.1:8080") {
    return "GET " + path + " HTTP/1.1\r\nHost: " + host + "\r\n\r\n";
  }
  static std::string post(const std::string& path, const std::string& body) {
    return "POST " + path + " HTTP/1.1\r\nHost: localhost:8080\r\nContent-Type: application/json\r\nContent-Length: " +
           std::to_string(body.size()) + "\r\n\r\n" + body;
  }
  static std::string status(const std::string& answer) { return answer.substr(0, 12); }
  static nlohmann::json body(const std::string& answer) {
    return nlohmann::json::parse(answer.substr(answer.find("\r\n\r\n") + 4));
  }

  fs::path folder_;
  std::unique_ptr<PreviewSession> session_;
  std::unique_ptr<PreviewServer> server_;
};

TEST_F(PreviewServerAnswerTest, AnswersTheApiWithoutASocket) {
  const std::string scene = server_->answer(get("/api/scene"));
  ASSERT_EQ(status(scene), "HTTP/1.1 200");
  EXPECT_EQ(body(scene)["generation"], 1);
  EXPECT_EQ(body(scene)["document"]["render"]["width"], 32);

  const std::string edited = server_->answer(post(
      "/api/scene", R"({"document": {"render": {"width": 40, "height": 30, "spp": 1},
        "objects": [{"mesh": "builtin:cube", "style": "clay"}],
        "styles": {"clay": {"look": "phong", "diffuse_color": "#c08a5a"}}}})"));
  ASSERT_EQ(status(edited), "HTTP/1.1 200") << edited;
  EXPECT_EQ(body(edited)["generation"], 2);
  EXPECT_EQ(body(server_->answer(get("/api/scene")))["document"]["render"]["width"], 40);

  const std::string preview = server_->answer(get("/api/preview?generation=2&level=0&view=color"));
  ASSERT_EQ(status(preview), "HTTP/1.1 200");
  EXPECT_NE(preview.find("Content-Type: image/png"), std::string::npos);
  EXPECT_NE(preview.find("\x89PNG"), std::string::npos);
}

TEST_F(PreviewServerAnswerTest, AppliesTheSameChecksAsOverASocket) {
  EXPECT_EQ(status(server_->answer(get("/api/scene", "evil.example"))), "HTTP/1.1 403");
  EXPECT_EQ(status(server_->answer(get("/api/preview?generation=1&level=x"))), "HTTP/1.1 400");
  EXPECT_EQ(status(server_->answer(get("/no-such-page"))), "HTTP/1.1 404");
  EXPECT_EQ(status(server_->answer(post("/api/scene", "{\"document\": 1"))), "HTTP/1.1 400");
  EXPECT_EQ(status(server_->answer("DELETE /api/scene HTTP/1.1\r\nHost: localhost\r\n\r\n")), "HTTP/1.1 405");
  // Not HTTP at all: httplib's 400, or no answer when there is no request line.
  const std::string garbage = server_->answer(std::string("\x01\x02 nonsense\r\n\r\n", 16));
  EXPECT_TRUE(garbage.empty() || status(garbage) == "HTTP/1.1 400") << garbage;
  EXPECT_EQ(server_->answer(""), "");
  EXPECT_EQ(session_->generation(), 1u);
}

}  // namespace
}  // namespace limner
