// The preview server's HTTP API (docs/serve.md) and its safety rules: every
// endpoint, bad bodies, oversized bodies, traversal, confinement of scene
// files, foreign Host headers and garbage on the socket.
#include "serve/preview_server.h"
#include "serve/preview_session.h"

#include "look/surface_preparation.h"
#include "scene/scene_loader.h"
#include "support/command_runner.h"

#include <gtest/gtest.h>
#include <httplib.h>
#include "support/image_files.h"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <chrono>
#include <fstream>
#include <future>
#include <sstream>
#include <thread>

namespace limner {
namespace {

namespace fs = std::filesystem;
using OrderedJson = nlohmann::ordered_json;

fs::path make_scratch_folder(const std::string& name) {
  const fs::path folder = fs::temp_directory_path() / ("limner-serve-test-" + name + "-" + std::to_string(::getpid()));
  fs::remove_all(folder);
  fs::create_directories(folder);
  return folder;
}

std::string read_file(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// The demo, small and quick: 96×72 at 2 samples, the teapot subdivided once.
OrderedJson small_demo() {
  OrderedJson scene = OrderedJson::parse(demo_scene_json());
  scene["render"]["width"] = 96;
  scene["render"]["height"] = 72;
  scene["render"]["spp"] = 2;
  scene["objects"][0]["subdivision"] = 1;
  return scene;
}

// The small demo with a full level that takes hours (640×480 at 65536 spp,
// about 2e10 samples), for renders that must still be running when something
// cancels them however fast or slow the build (a sanitizer build is ~20 times slower).
OrderedJson slow_demo() {
  OrderedJson scene = small_demo();
  scene["render"]["width"] = 640;
  scene["render"]["height"] = 480;
  scene["render"]["spp"] = 65536;
  return scene;
}

struct Pixels {
  int width = 0, height = 0, channels = 0;
  std::vector<unsigned char> values;
  const unsigned char* at(int x, int y) const { return &values[(size_t(y) * width + x) * channels]; }
};

Pixels decode_png_file(const fs::path& file) {
  Pixels pixels;
  const testing::FileImage image = testing::read_png_file(file);
  if (!image.ok) return pixels;
  pixels.width = image.width;
  pixels.height = image.height;
  pixels.channels = image.channels;
  pixels.values.assign(image.values.begin(), image.values.end());
  return pixels;
}

Pixels decode_png(const std::string& bytes, const fs::path& folder) {
  const fs::path file = folder / "decoded.png";
  std::ofstream(file, std::ios::binary) << bytes;
  Pixels pixels = decode_png_file(file);
  fs::remove(file);
  return pixels;
}

class PreviewServerTest : public ::testing::Test {
 protected:
  void SetUp() override { start(small_demo()); }

  void start(const OrderedJson& scene, size_t max_body = size_t(4) << 20) {
    folder_ = make_scratch_folder(::testing::UnitTest::GetInstance()->current_test_info()->name());
    scene_file_ = folder_ / "scene.json";
    std::ofstream(scene_file_) << scene.dump(2);
    session_ = std::make_unique<PreviewSession>(preview_source_for_file(scene_file_));
    PreviewServerOptions options;
    options.port = 0;
    options.max_body_bytes = max_body;
    server_ = std::make_unique<PreviewServer>(*session_, options);
    port_ = server_->bind();
    thread_ = std::thread([this] { server_->run(); });
    client_ = std::make_unique<httplib::Client>("127.0.0.1", port_);
    client_->set_read_timeout(60, 0);
  }

  void TearDown() override {
    server_->stop();
    if (thread_.joinable()) thread_.join();
    fs::remove_all(folder_);
  }

  OrderedJson get_json(const std::string& path, int expected_status = 200) {
    const httplib::Result result = client_->Get(path.c_str());
    EXPECT_TRUE(result) << path;
    if (!result) return {};
    EXPECT_EQ(result->status, expected_status) << path << ": " << result->body;
    return OrderedJson::parse(result->body, nullptr, false);
  }

  // Sends text on a fresh connection in one write and returns what the server
  // answers. One write keeps the whole request in the server's first read, so
  // refusing it early cannot reset the connection under a request still being
  // sent. With half_close the sending side is closed after the write (httplib
  // then answers nothing, seeing the client gone) and everything up to the
  // server's close is returned; without, the first whole response is.
  static bool holds_one_response(const std::string& answer) {
    const size_t head_end = answer.find("\r\n\r\n");
    if (head_end == std::string::npos) return false;
    const size_t length_at = answer.find("Content-Length: ");
    if (length_at == std::string::npos || length_at > head_end) return true;
    return answer.size() >= head_end + 4 + std::stoul(answer.substr(length_at + 16));
  }

  std::string exchange_raw(const std::string& text, bool half_close) const {
    const int socket_fd = ::socket(AF_INET, SOCK_STREAM, 0);
    EXPECT_GE(socket_fd, 0);
    if (socket_fd < 0) return {};
    const timeval timeout{10, 0};
    ::setsockopt(socket_fd, SOL_SOCKET, SO_RCVTIMEO, &timeout, sizeof timeout);
    sockaddr_in address{};
    address.sin_family = AF_INET;
    address.sin_port = htons(uint16_t(port_));
    address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    std::string answer;
    if (::connect(socket_fd, reinterpret_cast<sockaddr*>(&address), sizeof address) == 0) {
      (void)!::send(socket_fd, text.data(), text.size(), MSG_NOSIGNAL);
      if (half_close) ::shutdown(socket_fd, SHUT_WR);
      char buffer[4096];
      for (ssize_t received; (half_close || !holds_one_response(answer)) &&
                             (received = ::recv(socket_fd, buffer, sizeof buffer, 0)) > 0;)
        answer.append(buffer, size_t(received));
    } else {
      ADD_FAILURE() << "cannot connect to port " << port_;
    }
    ::close(socket_fd);
    return answer;
  }

  httplib::Result post(const std::string& path, const std::string& body, const char* type = "application/json") {
    return client_->Post(path.c_str(), body, type);
  }

  OrderedJson post_scene(const OrderedJson& document, int expected_status = 200) {
    const httplib::Result result = post("/api/scene", OrderedJson{{"document", document}}.dump());
    EXPECT_TRUE(result);
    if (!result) return {};
    EXPECT_EQ(result->status, expected_status) << result->body;
    return OrderedJson::parse(result->body, nullptr, false);
  }

  httplib::Result preview(uint64_t generation, int level, const std::string& view = "color") {
    const std::string path = "/api/preview?generation=" + std::to_string(generation) + "&level=" +
                             std::to_string(level) + "&view=" + httplib::detail::encode_query_param(view);
    return client_->Get(path.c_str());
  }

  OrderedJson document() { return get_json("/api/scene")["document"]; }

  fs::path folder_, scene_file_;
  std::unique_ptr<PreviewSession> session_;
  std::unique_ptr<PreviewServer> server_;
  std::thread thread_;
  std::unique_ptr<httplib::Client> client_;
  int port_ = 0;
};

TEST_F(PreviewServerTest, ServesTheEmbeddedPageAndNoFiles) {
  const httplib::Result page = client_->Get("/");
  ASSERT_TRUE(page);
  EXPECT_EQ(page->status, 200);
  EXPECT_NE(page->get_header_value("Content-Type").find("text/html"), std::string::npos);
  for (const char* asset : {"/app.js", "/style.css"}) {
    const httplib::Result result = client_->Get(asset);
    ASSERT_TRUE(result) << asset;
    EXPECT_EQ(result->status, 200) << asset;
    EXPECT_FALSE(result->body.empty()) << asset;
  }
  // The scene file sits in the served folder, yet no path reaches it or anything else.
  for (const char* path : {"/scene.json", "/../scene.json", "/%2e%2e/etc/passwd", "/api/../scene.json", "/etc/passwd"}) {
    const httplib::Result result = client_->Get(path);
    ASSERT_TRUE(result) << path;
    EXPECT_GE(result->status, 400) << path;
    EXPECT_EQ(result->body.find("\"render\""), std::string::npos) << path;
  }
}

TEST_F(PreviewServerTest, SceneDescribesLevelsViewsSchemaAndPaints) {
  const OrderedJson scene = get_json("/api/scene");
  EXPECT_EQ(scene["generation"], 1);
  EXPECT_EQ(scene["document"]["render"]["width"], 96);
  EXPECT_EQ(scene["source"], "scene.json");
  EXPECT_EQ(scene["save_path"], "scene.json");
  // The demo's own camera, resolved.
  EXPECT_EQ(scene["camera"]["position"], OrderedJson::parse("[2.3, 2.0, 4.0]"));
  EXPECT_FLOAT_EQ(scene["camera"]["fov"].get<float>(), 30.0f);
  // 96×72 at 2 spp: 1/4 and 1/2 are at least 16 pixels across, then the full size at the scene's samples.
  const OrderedJson& levels = scene["levels"];
  ASSERT_EQ(levels.size(), 3u);
  EXPECT_EQ(levels[0], OrderedJson::parse(R"({"width":24,"height":18,"spp":1})"));
  EXPECT_EQ(levels[2], OrderedJson::parse(R"({"width":96,"height":72,"spp":2})"));
  std::vector<std::string> views;
  for (const auto& view : scene["views"]) views.push_back(view["id"]);
  for (const char* expected : {"color", "layer:0", "layer:1", "aov:N", "aov:Z", "aov:objectid", "aov:layer0.thickness"})
    EXPECT_NE(std::find(views.begin(), views.end(), expected), views.end()) << expected;
  EXPECT_EQ(std::find(views.begin(), views.end(), "layer:2"), views.end());
  EXPECT_FALSE(scene["schema"].empty());
  ASSERT_GE(scene["paints"].size(), 12u);
  EXPECT_EQ(scene["paints"][0]["name"], "quinacridone_rose");
  EXPECT_EQ(scene["paints"][0]["over_white"].get<std::string>().size(), 7u);
}

TEST_F(PreviewServerTest, AnEditMakesANewGenerationAndAnotherPicture) {
  const httplib::Result before = preview(1, 0);
  ASSERT_TRUE(before);
  ASSERT_EQ(before->status, 200) << before->body;
  EXPECT_EQ(before->get_header_value("Content-Type"), "image/png");
  EXPECT_EQ(before->get_header_value("X-Limner-Generation"), "1");
  const Pixels small = decode_png(before->body, folder_);
  EXPECT_EQ(small.width, 24);
  EXPECT_EQ(small.height, 18);

  OrderedJson edited = document();
  edited["styles"]["watercolor"]["layers"][0]["paint"] = "hansa_yellow";
  const OrderedJson answer = post_scene(edited);
  EXPECT_EQ(answer["generation"], 2);
  EXPECT_EQ(answer["document"]["styles"]["watercolor"]["layers"][0]["paint"], "hansa_yellow");
  const httplib::Result after = preview(2, 0);
  ASSERT_TRUE(after);
  ASSERT_EQ(after->status, 200);
  EXPECT_NE(after->body, before->body);
  // The old generation is stale now.
  const httplib::Result stale = preview(1, 0);
  ASSERT_TRUE(stale);
  EXPECT_EQ(stale->status, 409);
  // Every level of the new one, each of its level's size.
  for (int level = 0; level < 3; ++level) {
    const httplib::Result image = preview(2, level);
    ASSERT_TRUE(image);
    ASSERT_EQ(image->status, 200);
    EXPECT_EQ(decode_png(image->body, folder_).width, answer["levels"][level]["width"].get<int>());
  }
}

TEST_F(PreviewServerTest, AnInvalidSceneIsRefusedWithItsLocationAndChangesNothing) {
  OrderedJson edited = document();
  edited["styles"]["watercolor"]["layers"][0]["k_specular"] = 5;
  const OrderedJson error = post_scene(edited, 400);
  EXPECT_NE(error["error"].get<std::string>().find("k_specular"), std::string::npos) << error.dump();
  EXPECT_NE(error["location"].get<std::string>().find("styles.watercolor.layers[0].k_specular"), std::string::npos)
      << error.dump();
  edited = document();
  edited["styles"]["watercolor"]["layers"][0]["k_difuse"] = 0.5;  // a typo
  const OrderedJson typo = post_scene(edited, 400);
  EXPECT_NE(typo["error"].get<std::string>().find("k_diffuse"), std::string::npos) << typo.dump();
  EXPECT_EQ(get_json("/api/scene")["generation"], 1);
}

TEST_F(PreviewServerTest, BadRequestBodiesGet400Or415) {
  struct Case {
    std::string body;
    const char* type;
    int status;
  };
  const Case cases[] = {
      {"{\"document\": {", "application/json", 400},            // not JSON
      {"[1, 2]", "application/json", 400},                       // not an object
      {"{}", "application/json", 400},                           // no document
      {"{\"document\": 3}", "application/json", 400},            // not a scene
      {"{\"document\": {}, \"extra\": 1}", "application/json", 400},  // unknown key
      {"{\"document\": {}}", "text/plain", 415},                 // what a foreign page can post without asking
  };
  for (const Case& c : cases) {
    const httplib::Result result = post("/api/scene", c.body, c.type);
    ASSERT_TRUE(result) << c.body;
    EXPECT_EQ(result->status, c.status) << c.body << " → " << result->body;
    const OrderedJson answer = OrderedJson::parse(result->body, nullptr, false);
    EXPECT_TRUE(answer.is_object() && answer["error"].is_string()) << result->body;
  }
  for (const char* body : {"{\"path\": 3}", "{\"path\": \"a.json\", \"overwrite\": \"yes\"}", "nope", "{\"path\": \"\"}"}) {
    const httplib::Result result = post("/api/save", body);
    ASSERT_TRUE(result);
    EXPECT_EQ(result->status, 400) << body;
  }
  EXPECT_EQ(get_json("/api/scene")["generation"], 1);
}

TEST_F(PreviewServerTest, DeepNestingAndUnboundedBodiesAreRefused) {
  const std::string deep = "{\"document\": {\"objects\": " + std::string(100000, '[') + std::string(100000, ']') + "}}";
  const httplib::Result nested = post("/api/scene", deep);
  ASSERT_TRUE(nested);
  EXPECT_EQ(nested->status, 400) << nested->body;
  // A wrong type where the loader expects a look name is a 400 too, not a failure of the server.
  OrderedJson edited = document();
  edited["styles"]["watercolor"]["look"] = 5;
  EXPECT_EQ(post_scene(edited, 400)["error"].is_string(), true);
  // Chunked bodies have no length to check against the limit. (httplib's own
  // client sends the chunks after the headers, in writes the server's early
  // answer can race with, so the request goes out whole on a raw socket.)
  const std::string chunked = exchange_raw(
      "POST /api/scene HTTP/1.1\r\nHost: 127.0.0.1\r\nContent-Type: application/json\r\n"
      "Transfer-Encoding: chunked\r\n\r\n10\r\n{\"document\": {}}\r\n0\r\n\r\n",
      /*half_close=*/false);
  EXPECT_EQ(chunked.rfind("HTTP/1.1 411 ", 0), 0u) << chunked;
  const std::string unbounded = exchange_raw(
      "POST /api/scene HTTP/1.1\r\nHost: 127.0.0.1\r\nContent-Type: application/json\r\n\r\n{\"document\": {}}",
      /*half_close=*/false);
  EXPECT_EQ(unbounded.rfind("HTTP/1.1 411 ", 0), 0u) << unbounded;
  EXPECT_EQ(get_json("/api/scene")["generation"], 1);
}

TEST_F(PreviewServerTest, BadPreviewQueriesGet400) {
  for (const char* path : {"/api/preview", "/api/preview?generation=1", "/api/preview?generation=x&level=0",
                           "/api/preview?generation=1&level=-1", "/api/preview?generation=1&level=9",
                           "/api/preview?generation=1&level=0&view=bogus", "/api/preview?generation=1&level=0&view=layer:7",
                           "/api/preview?generation=1&level=0&view=aov:nothing",
                           "/api/preview?generation=99999999999999999999999&level=0",
                           "/api/preview?generation=2&level=0",  // not made yet
                           "/api/preview?generation=1&level=18446744073709551615",
                           "/api/preview?generation=1&level=0&view=%FF", "/api/preview?generation=1&level=%FF"}) {
    const httplib::Result result = client_->Get(path);
    ASSERT_TRUE(result) << path;
    EXPECT_EQ(result->status, 400) << path << " → " << result->body;
    EXPECT_TRUE(OrderedJson::parse(result->body, nullptr, false).is_object()) << result->body;
  }
  const httplib::Result negative = client_->Get("/api/preview?generation=1&level=-1");
  ASSERT_TRUE(negative);
  EXPECT_EQ(OrderedJson::parse(negative->body)["location"], "level");
  // The answer names what was asked for, not a number it was clamped to.
  const httplib::Result huge = client_->Get("/api/preview?generation=1&level=18446744073709551615");
  ASSERT_TRUE(huge);
  EXPECT_NE(huge->body.find("18446744073709551615"), std::string::npos) << huge->body;
}

TEST_F(PreviewServerTest, BytesThatAreNotUtf8GetAnswersNotACrash) {
  // A page on any site can make the browser ask for such a path.
  for (const std::string& path : {"/%FF", "/api/%C0%AF", "/x?y=%FF"}) {
    const httplib::Result result = client_->Get(path.c_str());
    ASSERT_TRUE(result) << path;
    EXPECT_EQ(result->status, 404) << path;
    EXPECT_TRUE(OrderedJson::parse(result->body, nullptr, false)["error"].is_string()) << result->body;
  }
  for (const char* target : {"/api/scene", "/api/save"}) {
    const httplib::Result result = post(target, "{\"document\": \"\xff\", \"path\": \"\xc3(\"}");
    ASSERT_TRUE(result) << target;
    EXPECT_EQ(result->status, 400) << target << " → " << result->body;
    EXPECT_NE(result->body.find("UTF-8"), std::string::npos) << result->body;
  }
  EXPECT_EQ(get_json("/api/scene")["generation"], 1);
}

TEST_F(PreviewServerTest, OnlyGetAndPostAreAllowedAndMediaTypesIgnoreCase) {
  for (const char* method : {"PUT", "DELETE", "PATCH", "OPTIONS"}) {
    const std::string answer = exchange_raw(std::string(method) + " /api/scene HTTP/1.1\r\nHost: 127.0.0.1\r\n"
                                            "Content-Length: 0\r\n\r\n", /*half_close=*/false);
    EXPECT_EQ(answer.rfind("HTTP/1.1 405 ", 0), 0u) << method << ": " << answer;
    EXPECT_NE(answer.find("Allow: GET, HEAD, POST"), std::string::npos) << answer;
  }
  const httplib::Result result = post("/api/scene", OrderedJson{{"document", document()}}.dump(), "Application/JSON; charset=UTF-8");
  ASSERT_TRUE(result);
  EXPECT_EQ(result->status, 200) << result->body;
  EXPECT_EQ(post("/api/scene", "{}", "application/jsonx")->status, 415);
}

TEST_F(PreviewServerTest, ASecondServerCannotTakeTheSamePort) {
  // With SO_REUSEPORT both would listen and the kernel would split the
  // connections between two scenes.
  PreviewSession other_session(preview_source_for_file(scene_file_));
  PreviewServerOptions options;
  options.port = port_;
  PreviewServer other(other_session, options);
  try {
    other.bind();
    ADD_FAILURE() << "a second server bound port " << port_;
  } catch (const Error& error) {
    EXPECT_EQ(error.kind(), ErrorKind::BadInput);
    EXPECT_NE(error.message().find("in use"), std::string::npos) << error.message();
  }
}

TEST_F(PreviewServerTest, AnEditThatLoadsAfterANewerOneIsDropped) {
  // A new subdivision level loads for a second or more (dicing_rate 0: even
  // the smallest preview level takes it whole); a paint edit sent just after
  // it loads at once and takes effect first.
  OrderedJson slow = document();
  slow["objects"][0]["subdivision"] = 3;
  slow["render"]["dicing_rate"] = 0;
  OrderedJson quick = document();
  quick["styles"]["watercolor"]["layers"][0]["paint"] = "hansa_yellow";
  auto slow_answer = std::async(std::launch::async, [&] {
    httplib::Client client("127.0.0.1", port_);
    client.set_read_timeout(60, 0);
    return client.Post("/api/scene", OrderedJson{{"document", slow}}.dump(), "application/json");
  });
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  const OrderedJson quick_answer = post_scene(quick);
  const httplib::Result late = slow_answer.get();
  ASSERT_TRUE(late);
  EXPECT_EQ(late->status, 409) << late->body;
  const OrderedJson now = get_json("/api/scene");
  EXPECT_EQ(now["generation"], quick_answer["generation"]);
  EXPECT_EQ(now["document"]["objects"][0]["subdivision"], 1);
  EXPECT_EQ(now["document"]["styles"]["watercolor"]["layers"][0]["paint"], "hansa_yellow");
}

TEST_F(PreviewServerTest, ErrorsInAnEditedSceneNameTheKeyNotLinesOfAPrintout) {
  OrderedJson edited = document();
  edited["render"]["spp"] = 0;
  const OrderedJson answer = post_scene(edited, 400);
  const std::string location = answer["location"].get<std::string>();
  EXPECT_EQ(location, "scene.json (as edited) (render.spp)");
}

TEST_F(PreviewServerTest, ErrorsThroughATrackOrAboutTheWholeSceneNameNoLinesEither) {
  OrderedJson edited = document();
  edited["lights"][0] = OrderedJson::parse(R"({"type": "point", "position": [0, 3, 0]})");
  edited["animation"] = OrderedJson::parse(
      R"({"frames": [1, 2], "tracks": [{"path": "lights.0.direction", "keys": [[1, [0, -1, 0]], [2, [1, -1, 0]]]}]})");
  const std::string through_track = post_scene(edited, 400)["location"].get<std::string>();
  EXPECT_EQ(through_track.rfind("scene.json (as edited) (", 0), 0u) << through_track;
  EXPECT_NE(through_track.find("lights[0].direction"), std::string::npos) << through_track;
  EXPECT_EQ(through_track.find("(as edited):"), std::string::npos) << through_track;
  const std::string whole = post_scene(OrderedJson::object(), 400)["location"].get<std::string>();
  EXPECT_EQ(whole, "scene.json (as edited)");
}

TEST(PreviewServerLimits, OversizedBodiesAreRefused) {
  // A fixture of its own: a 64 KiB limit.
  const fs::path folder = make_scratch_folder("limits");
  std::ofstream(folder / "scene.json") << small_demo().dump();
  PreviewSession session(preview_source_for_file(folder / "scene.json"));
  PreviewServerOptions options;
  options.port = 0;
  options.max_body_bytes = 64 << 10;
  PreviewServer server(session, options);
  const int port = server.bind();
  std::thread thread([&] { server.run(); });
  httplib::Client client("127.0.0.1", port);
  const std::string huge = "{\"document\": {\"padding\": \"" + std::string(100 << 10, 'x') + "\"}}";
  const httplib::Result result = client.Post("/api/scene", huge, "application/json");
  if (result) EXPECT_EQ(result->status, 413);  // or the server closed the connection: refused either way
  const httplib::Result alive = client.Get("/api/scene");
  ASSERT_TRUE(alive);
  EXPECT_EQ(alive->status, 200);
  EXPECT_EQ(OrderedJson::parse(alive->body)["generation"], 1);
  server.stop();
  thread.join();
  fs::remove_all(folder);
}

TEST_F(PreviewServerTest, SaveWritesNewFilesAndBacksUpBeforeOverwriting) {
  OrderedJson edited = document();
  edited["styles"]["watercolor"]["layers"][0]["k_diffuse"] = 0.7;
  post_scene(edited);
  httplib::Result saved = post("/api/save", R"({"path": "tuned.json"})");
  ASSERT_TRUE(saved);
  ASSERT_EQ(saved->status, 200) << saved->body;
  EXPECT_EQ(OrderedJson::parse(saved->body)["backup"], nullptr);
  const OrderedJson written = OrderedJson::parse(read_file(folder_ / "tuned.json"));
  EXPECT_EQ(written["styles"]["watercolor"]["layers"][0]["k_diffuse"], 0.7);
  // The file keeps the document's key order (render, camera, lights, objects, styles).
  EXPECT_EQ(written.begin().key(), "render");

  // Existing file: refused without overwrite; with it, the old one is kept as .bak, then .bak.1.
  saved = post("/api/save", R"({"path": "scene.json"})");
  ASSERT_TRUE(saved);
  EXPECT_EQ(saved->status, 409);
  const std::string original = read_file(scene_file_);
  saved = post("/api/save", R"({"path": "scene.json", "overwrite": true})");
  ASSERT_TRUE(saved);
  ASSERT_EQ(saved->status, 200) << saved->body;
  EXPECT_EQ(OrderedJson::parse(saved->body)["backup"], "scene.json.bak");
  EXPECT_EQ(read_file(folder_ / "scene.json.bak"), original);
  EXPECT_EQ(OrderedJson::parse(read_file(scene_file_)), written);
  saved = post("/api/save", R"({"path": "scene.json", "overwrite": true})");
  ASSERT_TRUE(saved);
  EXPECT_EQ(OrderedJson::parse(saved->body)["backup"], "scene.json.bak.1");
  EXPECT_EQ(read_file(folder_ / "scene.json.bak"), original);
}

TEST_F(PreviewServerTest, SaveRefusesPathsOutsideTheFolder) {
  const fs::path outside = folder_.parent_path() / ("limner-outside-" + std::to_string(::getpid()));
  fs::create_directories(outside);
  fs::create_directory_symlink(outside, folder_ / "link");
  fs::create_directories(folder_ / "sub");
  const std::string absolute = (outside / "x.json").string();
  fs::create_symlink(outside / "target.json", folder_ / "dangling.json");
  std::ofstream(folder_ / "mesh.obj") << "v 0 0 0\n";
  fs::create_symlink(folder_ / "mesh.obj", folder_ / "alias.json");
  for (const std::string& path : {std::string("../escape.json"), std::string("sub/../../escape.json"), absolute,
                                  std::string("link/x.json"), std::string("notes.txt"), std::string("sub"), std::string("missing/x.json"), std::string("sub/x.json"),
                                  std::string("dangling.json"), std::string("alias.json")}) {
    const httplib::Result result = post("/api/save", OrderedJson{{"path", path}, {"overwrite", true}}.dump());
    ASSERT_TRUE(result) << path;
    EXPECT_EQ(result->status, 403) << path << " → " << result->body;
  }
  EXPECT_TRUE(fs::is_empty(outside));
  EXPECT_FALSE(fs::exists(folder_.parent_path() / "escape.json"));
  EXPECT_EQ(read_file(folder_ / "mesh.obj"), "v 0 0 0\n");
  // A path that comes back into the folder is fine.
  const httplib::Result inside = post("/api/save", R"({"path": "sub/../ok.json"})");
  ASSERT_TRUE(inside);
  EXPECT_EQ(inside->status, 200) << inside->body;
  EXPECT_TRUE(fs::exists(folder_ / "ok.json"));
  fs::remove_all(outside);
}

TEST_F(PreviewServerTest, SceneFilesOutsideTheFolderAreNotRead) {
  const fs::path outside = folder_.parent_path() / ("limner-outside-mesh-" + std::to_string(::getpid()) + ".obj");
  std::ofstream(outside) << "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";
  for (const std::string& mesh : {"../" + outside.filename().string(), outside.string(), std::string("/etc/passwd")}) {
    OrderedJson edited = document();
    edited["objects"][0]["mesh"] = mesh;
    const OrderedJson error = post_scene(edited, 400);
    EXPECT_NE(error["error"].get<std::string>().find("the folder the preview server may read"), std::string::npos) << error.dump();
    edited = document();
    edited["import"] = mesh;
    EXPECT_NE(post_scene(edited, 400)["error"].get<std::string>().find("outside"), std::string::npos);
  }
  // A painterly brush image is a file too.
  OrderedJson edited = document();
  // The object's own style becomes painterly (a style no object uses would be an error of its own).
  const std::string style = edited["objects"][0]["style"].get<std::string>();
  edited["styles"][style] = OrderedJson::parse(R"({"look": "painterly", "uv": {"projection": "spherical"}})");
  edited["styles"][style]["strokes"]["brushes"] = OrderedJson::array({"../brush.png"});
  EXPECT_NE(post_scene(edited, 400)["error"].get<std::string>().find("outside"), std::string::npos) << edited.dump();
  fs::remove(outside);
  EXPECT_EQ(get_json("/api/scene")["generation"], 1);
}

// A one-triangle glTF whose buffer is the file `buffer_uri`, and that buffer at `buffer_file`.
void write_triangle_gltf(const fs::path& gltf, const std::string& buffer_uri, const fs::path& buffer_file) {
  const float positions[9] = {0, 0, 0, 1, 0, 0, 0, 1, 0};
  const uint16_t indices[4] = {0, 1, 2, 0};
  std::ofstream bin(buffer_file, std::ios::binary);
  bin.write(reinterpret_cast<const char*>(positions), sizeof positions);
  bin.write(reinterpret_cast<const char*>(indices), sizeof indices);
  bin.close();
  OrderedJson model = OrderedJson::parse(R"({
    "asset": {"version": "2.0"}, "scene": 0, "scenes": [{"nodes": [0]}], "nodes": [{"mesh": 0}],
    "meshes": [{"primitives": [{"attributes": {"POSITION": 0}, "indices": 1}]}],
    "buffers": [{"byteLength": 44}],
    "bufferViews": [{"buffer": 0, "byteOffset": 0, "byteLength": 36, "target": 34962},
                    {"buffer": 0, "byteOffset": 36, "byteLength": 6, "target": 34963}],
    "accessors": [{"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3", "min": [0, 0, 0], "max": [1, 1, 0]},
                  {"bufferView": 1, "componentType": 5123, "count": 3, "type": "SCALAR"}]})");
  model["buffers"][0]["uri"] = buffer_uri;
  std::ofstream(gltf) << model.dump();
}

TEST_F(PreviewServerTest, FilesThatSceneFilesNameMustBeInsideTheFolderToo) {
  // Control: a glTF with its buffer beside it loads.
  write_triangle_gltf(folder_ / "inside.gltf", "inside.bin", folder_ / "inside.bin");
  OrderedJson edited = document();
  edited["objects"][0]["mesh"] = "inside.gltf";
  edited["objects"][0]["subdivision"] = 0;
  post_scene(edited, 200);
  // The same glTF reading its buffer from outside the folder is refused.
  const fs::path outside_bin = folder_.parent_path() / ("limner-outside-" + std::to_string(::getpid()) + ".bin");
  write_triangle_gltf(folder_ / "leaky.gltf", "../" + outside_bin.filename().string(), outside_bin);
  edited["objects"][0]["mesh"] = "leaky.gltf";
  const OrderedJson error = post_scene(edited, 400);
  EXPECT_NE(error["error"].get<std::string>().find("the folder the preview server may read"), std::string::npos) << error.dump();
  fs::remove(outside_bin);
}

TEST_F(PreviewServerTest, ForeignHostHeadersAreRefused) {
  const httplib::Result evil = client_->Get("/api/scene", httplib::Headers{{"Host", "evil.example:" + std::to_string(port_)}});
  ASSERT_TRUE(evil);
  EXPECT_EQ(evil->status, 403);
  const httplib::Result local = client_->Get("/api/scene", httplib::Headers{{"Host", "localhost:" + std::to_string(port_)}});
  ASSERT_TRUE(local);
  EXPECT_EQ(local->status, 200);
}

TEST_F(PreviewServerTest, GarbageOnTheSocketDoesNotBringItDown) {
  const std::string garbage[] = {
      "GARBAGE\r\n\r\n",
      "GET\r\n\r\n",
      "POST /api/scene HTTP/1.1\r\nHost: 127.0.0.1\r\nContent-Type: application/json\r\nContent-Length: 99999\r\n\r\n{",
      "GET /api/preview?generation=1&level=0&view=%ZZ HTTP/1.1\r\nHost: 127.0.0.1\r\n\r\n",
      std::string("GET / HTTP/1.1\r\nHost: 127.0.0.1\r\nX: ") + std::string(70000, 'a') + "\r\n\r\n",
      std::string("\0\1\2\3\xff\xfe", 6),
  };
  for (const std::string& text : garbage) exchange_raw(text, /*half_close=*/true);
  const OrderedJson scene = get_json("/api/scene");
  EXPECT_EQ(scene["generation"], 1);
}

TEST_F(PreviewServerTest, LayerViewsShowEachPaintAloneAndAovsAreMapped) {
  // The demo's layer 0 is a warm orange wash, layer 1 a cool ultramarine one:
  // alone, each tints the teapot's middle its own way.
  const OrderedJson scene = get_json("/api/scene");
  const int full = int(scene["levels"].size()) - 1;
  auto centre = [&](const std::string& view) {
    const httplib::Result image = preview(1, full, view);
    EXPECT_TRUE(image && image->status == 200) << view;
    const Pixels pixels = decode_png(image ? image->body : std::string(), folder_);
    std::array<int, 3> sum{0, 0, 0};
    for (int dy = -2; dy <= 2; ++dy)
      for (int dx = -2; dx <= 2; ++dx)
        for (int c = 0; c < 3; ++c) sum[c] += pixels.at(pixels.width / 2 + dx, pixels.height / 2 + dy)[c];
    return sum;
  };
  const auto orange = centre("layer:0");
  const auto blue = centre("layer:1");
  const auto both = centre("color");
  EXPECT_GT(orange[0], orange[2]);
  EXPECT_GT(blue[2], blue[0]);
  EXPECT_NE(both, orange);
  EXPECT_NE(both, blue);
  // Normals as 0.5 + 0.5·N: the middle of the teapot faces the camera, which
  // looks from +z, so blue (z) is above one half.
  const auto normal = centre("aov:N");
  EXPECT_GT(normal[2], 25 * 128);
}

TEST_F(PreviewServerTest, TheSavedSceneRendersToThePreviewsPixels) {
  OrderedJson edited = document();
  edited["styles"]["watercolor"]["layers"][1]["paint"] = "cerulean_blue";
  edited["lights"][0]["intensity"] = 1.3;
  const OrderedJson answer = post_scene(edited);
  const int full = int(answer["levels"].size()) - 1;
  const httplib::Result image = preview(2, full);
  ASSERT_TRUE(image);
  ASSERT_EQ(image->status, 200);
  const httplib::Result saved = post("/api/save", R"({"path": "tuned.json"})");
  ASSERT_TRUE(saved && saved->status == 200);
  const fs::path rendered = folder_ / "tuned.png";
  const testing::CommandResult result =
      testing::run_limner("render " + (folder_ / "tuned.json").string() + " -o " + rendered.string() + " --quiet");
  ASSERT_EQ(result.exit_code, 0) << result.output;
  const Pixels from_cli = decode_png_file(rendered);
  const Pixels from_preview = decode_png(image->body, folder_);
  ASSERT_EQ(from_cli.width, from_preview.width);
  ASSERT_EQ(from_cli.height, from_preview.height);
  ASSERT_EQ(from_cli.channels, from_preview.channels);
  EXPECT_TRUE(from_cli.values == from_preview.values);
}

// A mesh file served on its own: its lights and its look are written out so
// the page can edit them, its path stays relative, and the saved scene renders
// exactly what `limner render` makes of the mesh file itself.
TEST(PreviewSession, AMeshFileBecomesAnEditableSceneThatRendersTheSame) {
  const fs::path folder = make_scratch_folder("mesh-file");
  std::ofstream(folder / "pyramid.obj") << "v -1 0 -1\nv 1 0 -1\nv 1 0 1\nv -1 0 1\nv 0 1.5 0\n"
                                           "f 1 2 5\nf 2 3 5\nf 3 4 5\nf 4 1 5\nf 1 4 3\nf 1 3 2\n";
  PreviewSession session(preview_source_for_file(folder / "pyramid.obj"));
  const OrderedJson description = session.describe();
  const OrderedJson& document = description["document"];
  EXPECT_EQ(document["objects"][0]["mesh"], "pyramid.obj");
  ASSERT_TRUE(document["lights"].is_array());
  EXPECT_EQ(document["lights"].size(), 3u);  // key, fill, ambient (docs/scene-format.md#lights)
  const std::string style = document["objects"][0]["style"].get<std::string>();
  EXPECT_EQ(document["styles"][style]["look"], "phong");
  bool light_listed = false, look_listed = false;
  for (const auto& entry : description["schema"]) {
    const std::string pointer = entry.value("path", "");
    light_listed |= pointer == "/lights/0/intensity";
    look_listed |= pointer == "/styles/" + style + "/look";
  }
  EXPECT_TRUE(light_listed && look_listed) << description["schema"].dump().substr(0, 400);

  const SaveResult saved = session.save("pyramid.json", false);
  const auto render = [&](const std::string& scene, const std::string& png) {
    const testing::CommandResult result = testing::run_limner("render " + (folder / scene).string() + " --size 64x48 --spp 2 -o " +
                                                              (folder / png).string() + " --quiet");
    EXPECT_EQ(result.exit_code, 0) << result.output;
    return decode_png_file(folder / png);
  };
  const Pixels from_obj = render("pyramid.obj", "obj.png");
  const Pixels from_saved = render(saved.path, "saved.png");
  ASSERT_EQ(from_obj.values.size(), from_saved.values.size());
  EXPECT_TRUE(from_obj.values == from_saved.values);
  fs::remove_all(folder);
}

// --root: a scene naming ../assets/... can be served from a folder above
// both; reading stops at that folder and Save still writes only beside the scene.
TEST(PreviewSession, ARootAboveTheSceneWidensReadingButNotSaving) {
  const fs::path root = make_scratch_folder("root");
  fs::create_directories(root / "assets");
  fs::create_directories(root / "shots");
  std::ofstream(root / "assets" / "tri.obj") << "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";
  OrderedJson scene = small_demo();
  scene["objects"][0]["mesh"] = "../assets/tri.obj";
  scene["objects"][0]["subdivision"] = 0;
  std::ofstream(root / "shots" / "shot.json") << scene.dump();
  const PreviewSource source = preview_source_for_file(root / "shots" / "shot.json");
  try {
    PreviewSession confined(source);
    ADD_FAILURE() << "../assets was read without --root";
  } catch (const Error& error) {
    EXPECT_NE(error.message().find("--root"), std::string::npos) << error.message();
  }
  PreviewSessionOptions options;
  options.read_root = root;
  PreviewSession session(source, options);
  EXPECT_THROW(session.save("../escape.json", false), SaveRefused);
  EXPECT_FALSE(fs::exists(root / "escape.json"));
  EXPECT_EQ(session.save("tuned.json", false).path, "tuned.json");
  EXPECT_TRUE(fs::exists(root / "shots" / "tuned.json"));
  // Above the root is still out of reach.
  scene["objects"][0]["mesh"] = "../../" + root.filename().string() + "-elsewhere.obj";
  EXPECT_THROW(session.update(scene), Error);
  // A root that does not hold the scene is refused.
  options.read_root = root / "assets";
  EXPECT_THROW(PreviewSession(source, options), Error);
  fs::remove_all(root);
}

// A scene the server rewrites (here: no lights, so the default ones are
// written out) is still reported against its own file's lines.
TEST(PreviewSession, AWrongSceneIsReportedAtItsOwnLines) {
  const fs::path folder = make_scratch_folder("own-lines");
  std::ofstream(folder / "scene.json") << "{\n"
                                          "  \"render\": {\"width\": 32, \"height\": 24},\n"
                                          "  \"objects\": [{\"mesh\": \"builtin:cube\", \"style\": \"s\"}],\n"
                                          "  \"styles\": {\n"
                                          "    \"s\": {\"look\": \"phong\", \"k_specularr\": 0.5}\n"
                                          "  }\n"
                                          "}\n";
  try {
    PreviewSession session(preview_source_for_file(folder / "scene.json"));
    ADD_FAILURE() << "the typo was accepted";
  } catch (const Error& error) {
    EXPECT_EQ(error.where().file, "scene.json") << error.formatted();
    EXPECT_EQ(error.where().line, 5) << error.formatted();
  }
  fs::remove_all(folder);
}

TEST(PreviewSession, AnEmptyLightListGetsTheDefaultLightsItRendersWith) {
  const fs::path folder = make_scratch_folder("empty-lights");
  OrderedJson scene = small_demo();
  scene["lights"] = OrderedJson::array();
  std::ofstream(folder / "scene.json") << scene.dump();
  PreviewSession session(preview_source_for_file(folder / "scene.json"));
  // The default rig, placed relative to the camera the scene renders with.
  const CameraDesc camera = load_scene_file(folder / "scene.json").camera;
  EXPECT_EQ(session.describe()["document"]["lights"], OrderedJson::parse(default_lights_json(camera).dump()));
  fs::remove_all(folder);
}

// The stale render is one that would take hours (slow_demo), so its returning
// at all shows that the edit stopped it. Nothing is compared with how long a
// full render takes: the test once rendered a full 64-spp level as its
// yardstick, which takes minutes under the sanitizers or on a loaded machine,
// and so hung `make test-sanitize`.
TEST(PreviewSession, ANewerEditCancelsAStaleRender) {
  const fs::path folder = make_scratch_folder("cancel");
  OrderedJson scene = slow_demo();
  std::ofstream(folder / "scene.json") << scene.dump();
  PreviewSession session(preview_source_for_file(folder / "scene.json"));
  const int full = int(session.describe()["levels"].size()) - 1;
  ASSERT_EQ(session.describe()["levels"][full]["spp"], 65536);
  auto render = std::async(std::launch::async, [&] { return session.render(1, full, "color"); });
  // Usually the render is in its first tiles by now; if it has not begun, the
  // edit stops it before its first pixel, which is the same promise.
  std::this_thread::sleep_for(std::chrono::milliseconds(150));
  scene["render"]["paper"] = "#ffffff";
  session.update(scene);
  // It stops within a pixel of the edit (65536 samples: a tenth of a second
  // here, seconds under the sanitizers); the 120 s only make a render that
  // does not stop a failure instead of a hang.
  if (render.wait_for(std::chrono::seconds(120)) != std::future_status::ready) {
    ADD_FAILURE() << "the stale render was still running 120 s after the edit";
    session.stop_renders();
  }
  EXPECT_THROW(render.get(), StalePreview);
  fs::remove_all(folder);
}

TEST(PreviewSession, ANewerRequestCancelsAnOlderRender) {
  // The page switches views: the full level of the old view is not wanted any more.
  const fs::path folder = make_scratch_folder("supersede");
  std::ofstream(folder / "scene.json") << slow_demo().dump();
  PreviewSession session(preview_source_for_file(folder / "scene.json"));
  auto render = std::async(std::launch::async, [&] { return session.render(1, 3, "color"); });
  std::this_thread::sleep_for(std::chrono::milliseconds(150));
  const PreviewImage small = session.render(1, 0, "aov:N");
  EXPECT_FALSE(small.png.empty());
  EXPECT_THROW(render.get(), StalePreview);
  fs::remove_all(folder);
}

// Counts of the session's cache, kind by kind: builds of "surface" and "lic textures".
struct PreparedCounts {
  uint64_t surfaces = 0, surface_hits = 0, textures = 0, subdivisions = 0;
};

PreparedCounts prepared_counts(const PreviewSession& session) {
  PreparedCounts counts;
  for (const PreparationKindStats& s : session.preparation_cache().stats()) {
    if (s.kind == "surface") counts.surfaces = s.builds, counts.surface_hits = s.hits;
    if (s.kind == "lic textures") counts.textures = s.builds;
    if (s.kind == "subdivision") counts.subdivisions = s.builds;
  }
  return counts;
}

TEST(PreviewSession, PreparationIsReusedUnlessGeometryChanges) {
  const fs::path folder = make_scratch_folder("reuse");
  OrderedJson scene = small_demo();
  std::ofstream(folder / "scene.json") << scene.dump();
  PreviewSession session(preview_source_for_file(folder / "scene.json"));
  const PreparedCounts first = prepared_counts(session);
  EXPECT_GT(first.surfaces, 0u);
  // Colours, lights, camera and layer weights (keys not declared prepared()): nothing is prepared again.
  scene["styles"]["watercolor"]["layers"][0]["paint"] = "hansa_yellow";
  scene["styles"]["watercolor"]["layers"][1]["k_ambient"] = 0.9;
  scene["lights"][0]["intensity"] = 0.8;
  scene["camera"]["position"] = OrderedJson::parse("[3, 2, 3]");
  session.update(scene);
  const PreparedCounts after_look = prepared_counts(session);
  EXPECT_EQ(after_look.surfaces, first.surfaces);
  EXPECT_EQ(after_look.textures, first.textures);
  EXPECT_EQ(after_look.subdivisions, first.subdivisions);
  EXPECT_GT(after_look.surface_hits, first.surface_hits);
  // A texture field parameter builds that layer's texture again, on the same surface.
  scene["styles"]["watercolor"]["layers"][0]["texture"]["length"] = 0.4;
  session.update(scene);
  const PreparedCounts after_texture = prepared_counts(session);
  EXPECT_EQ(after_texture.surfaces, first.surfaces);
  EXPECT_GT(after_texture.textures, after_look.textures);
  // Subdivision is geometry: the surface is prepared anew, for the first
  // preview level as that small image needs it (render.dicing_rate: 24x18
  // pixels show no more than level 1, prepared already), and at level 2 for
  // the full level, the scene's own size, when it is asked for.
  scene["objects"][0]["subdivision"] = 2;
  const OrderedJson described = session.update(scene);
  EXPECT_EQ(prepared_counts(session).surfaces, after_texture.surfaces);
  session.render(session.generation(), int(described["levels"].size()) - 1, "color");
  EXPECT_GT(prepared_counts(session).surfaces, after_texture.surfaces);
  fs::remove_all(folder);
}

// Two sessions of the same scene share nothing: each prepares its own.
TEST(PreviewSession, TwoSessionsPrepareEachTheirOwn) {
  const fs::path folder = make_scratch_folder("two");
  std::ofstream(folder / "scene.json") << small_demo().dump();
  PreviewSession one(preview_source_for_file(folder / "scene.json"));
  PreviewSession two(preview_source_for_file(folder / "scene.json"));
  EXPECT_NE(&one.preparation_cache(), &two.preparation_cache());
  EXPECT_EQ(prepared_counts(two).surfaces, prepared_counts(one).surfaces);
  EXPECT_GT(prepared_counts(two).surfaces, 0u);
  fs::remove_all(folder);
}

}  // namespace
}  // namespace limner
