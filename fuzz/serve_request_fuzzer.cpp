// The preview server's request handling, from the raw bytes of HTTP requests
// (httplib's parsing, limner's checks and routes, the session's edits,
// previews and saves) through PreviewServer::answer, without sockets. An
// input holds up to four requests separated by "\r\n--next-request--\r\n",
// answered in turn by a server started for that input on a small scene in a
// fresh folder, so every input replays alone. Besides crashes, any answer
// that is not an HTTP response, or is a 500 (an internal error: an input
// the checks let through), is a finding.
#include "fuzz_support.h"

#include "serve/preview_server.h"
#include "serve/preview_session.h"

#include <fstream>

namespace {

namespace fs = std::filesystem;

constexpr std::string_view kSeparator = "\r\n--next-request--\r\n";
constexpr int kMaxRequests = 4;

// A sphere in one look at 32×24, one sample: an edit or preview takes milliseconds.
constexpr const char* kScene = R"({
  "render": {"width": 32, "height": 24, "spp": 1},
  "objects": [{"mesh": "builtin:sphere", "style": "clay"}],
  "styles": {"clay": {"look": "phong", "diffuse_color": "#c08a5a"}}
})";

void check_answer(const std::string& answer) {
  if (answer.rfind("HTTP/1.1 ", 0) != 0) {
    // httplib answers nothing to a request it could not read at all (no request line).
    if (answer.empty()) return;
    limner::fuzz::finding("the answer is not an HTTP response: " + answer.substr(0, 200));
  }
  if (answer.compare(9, 3, "500") == 0) limner::fuzz::finding("500 Internal Server Error: " + answer.substr(0, 2000));
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string_view input = limner::fuzz::as_text(data, size);
  const fs::path folder = limner::fuzz::scratch_folder() / "serve";
  fs::remove_all(folder);
  fs::create_directories(folder);
  std::ofstream(folder / "scene.json") << kScene;
  limner::fuzz::expect_only_input_errors([&] {
    limner::PreviewSessionOptions session_options;
    session_options.max_preview_size = 48;
    session_options.threads = 1;
    limner::PreviewSession session(limner::preview_source_for_file(folder / "scene.json"), session_options);
    limner::PreviewServer server(session, limner::PreviewServerOptions{});
    size_t begin = 0;
    for (int request = 0; request < kMaxRequests && begin <= input.size(); ++request) {
      const size_t end = input.find(kSeparator, begin);
      check_answer(server.answer(input.substr(begin, end == std::string_view::npos ? std::string_view::npos : end - begin)));
      if (end == std::string_view::npos) break;
      begin = end + kSeparator.size();
    }
  });
  return 0;
}
