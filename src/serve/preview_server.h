// The HTTP side of `limner serve` (cpp-httplib): the embedded page and the
// JSON API of docs/serve.md over a PreviewSession. Bound to loopback unless
// told otherwise; requests are checked (JSON bodies, size limit, Host header,
// JSON content type so that other web sites cannot post to it) and every
// failure is answered with a status and a message, never by going down.
#pragma once

#include "serve/preview_session.h"

#include <functional>
#include <memory>
#include <string>
#include <string_view>

namespace httplib {
class Server;
}

namespace limner {

struct PreviewServerOptions {
  std::string host = "127.0.0.1";
  int port = 8080;                          // 0: any free port
  size_t max_body_bytes = size_t(4) << 20;  // larger request bodies get 413
  // Called (from server threads) with one line per accepted edit, save or failure.
  std::function<void(const std::string&)> log;
};

class PreviewServer {
 public:
  PreviewServer(PreviewSession& session, PreviewServerOptions options);
  ~PreviewServer();
  PreviewServer(const PreviewServer&) = delete;
  PreviewServer& operator=(const PreviewServer&) = delete;

  // Binds the address; returns the port. Throws BadInput when it cannot be bound.
  int bind();
  // Serves until stop() (from another thread or a signal handler's helper
  // thread); false when the listener failed rather than being stopped.
  bool run();
  void stop();
  // "http://127.0.0.1:8080/" once bound.
  std::string url() const;

  // The raw bytes of one HTTP request answered as a connection would answer
  // them (the same checks and routes), without a socket or bind(): the raw
  // response. The fuzzer's way in (fuzz/serve_request_fuzzer.cpp).
  std::string answer(std::string_view request);

 private:
  void add_routes();
  bool host_allowed(const std::string& host_header) const;

  PreviewSession& session_;
  PreviewServerOptions options_;
  std::unique_ptr<httplib::Server> server_;
  int port_ = 0;
};

}  // namespace limner
