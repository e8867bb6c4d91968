#include "serve/preview_server.h"

#include "core/error.h"
#include "core/failure_report.h"
#include "core/json_nesting.h"
#include "core/stop_request.h"
#include "serve/web_assets.h"

#include <httplib.h>

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cstring>

namespace limner {

namespace {

using OrderedJson = nlohmann::ordered_json;

void send_json(httplib::Response& response, int status, const OrderedJson& body) {
  response.status = status;
  // A message may quote a request's bytes (a path, a query value), which need
  // not be UTF-8: those are replaced rather than failing the answer.
  response.set_content(body.dump(-1, ' ', false, OrderedJson::error_handler_t::replace), "application/json");
  response.set_header("Cache-Control", "no-store");
}

void send_error(httplib::Response& response, int status, const std::string& message, const std::string& location = "") {
  OrderedJson body;
  body["error"] = message;
  body["location"] = location.empty() ? OrderedJson(nullptr) : OrderedJson(location);
  send_json(response, status, body);
}

std::string location_text(const SourceLocation& where) {
  std::string text = where.str();
  if (!where.path.empty()) text += (text.empty() ? "" : " ") + std::string("(") + where.path + ")";
  return text;
}

// Deeper than any scene: a body nested deeper is refused before parsing,
// because copying and printing JSON recurse once per level.
constexpr int kMaxNesting = 128;

// The request body as a JSON object, or a 400 (returns false).
bool parse_body(const httplib::Request& request, httplib::Response& response, OrderedJson& body) {
  if (json_nesting_depth(request.body) > kMaxNesting) {
    send_error(response, 400, "the request body nests arrays or objects more than " + std::to_string(kMaxNesting) +
                                  " deep");
    return false;
  }
  try {
    body = OrderedJson::parse(request.body);
    (void)body.dump();  // JSON text is UTF-8 (RFC 8259 §8.1); the parser lets other bytes through in strings
  } catch (const nlohmann::json::parse_error& error) {
    send_error(response, 400, std::string("the request body is not valid JSON: ") + error.what());
    return false;
  } catch (const nlohmann::json::type_error& error) {
    send_error(response, 400, std::string("the request body is not valid UTF-8: ") + error.what());
    return false;
  } catch (const nlohmann::json::out_of_range& error) {
    // 1e999: JSON allows it, a double cannot hold it (nlohmann reports "number overflow").
    send_error(response, 400, std::string("the request body has a number out of range: ") + error.what());
    return false;
  }
  if (!body.is_object()) {
    send_error(response, 400, "the request body must be a JSON object");
    return false;
  }
  return true;
}

bool unknown_keys(const OrderedJson& body, std::initializer_list<const char*> known, httplib::Response& response) {
  for (const auto& item : body.items()) {
    if (std::find_if(known.begin(), known.end(), [&](const char* key) { return item.key() == key; }) == known.end()) {
      send_error(response, 400, "unknown key \"" + item.key() + "\" in the request body");
      return true;
    }
  }
  return false;
}

// A non-negative integer query parameter; false (and a 400) when malformed.
bool query_number(const httplib::Request& request, httplib::Response& response, const char* name, uint64_t& value) {
  if (!request.has_param(name)) {
    send_error(response, 400, std::string("missing query parameter ") + name, name);
    return false;
  }
  const std::string text = request.get_param_value(name);
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (text.empty() || error != std::errc() || end != text.data() + text.size()) {
    send_error(response, 400, std::string(name) + " must be a non-negative integer, got \"" + text + "\"", name);
    return false;
  }
  return true;
}

// A media type's name is case-insensitive (RFC 9110 §8.3.1).
bool is_json_media_type(std::string type) {
  std::transform(type.begin(), type.end(), type.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  return type.rfind("application/json", 0) == 0 && (type.size() == 16 || type[16] == ';' || type[16] == ' ');
}

// httplib's default sets SO_REUSEPORT, with which a second server on the same
// port binds without error and the kernel splits the connections between
// them. SO_REUSEADDR alone still lets a restart bind at once.
void exclusive_port_socket_options(int socket) {
  const int yes = 1;
  ::setsockopt(socket, SOL_SOCKET, SO_REUSEADDR, &yes, sizeof yes);
}

// "name" of "name:port" / "[v6]:port".
std::string host_name(const std::string& header) {
  if (!header.empty() && header.front() == '[') return header.substr(0, header.find(']') + 1);
  return header.substr(0, header.find(':'));
}

std::string lowercase(std::string text) {
  std::transform(text.begin(), text.end(), text.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  return text;
}

// A connection made of one request's bytes: what the server reads, and the answer it writes.
class RequestBytesStream final : public httplib::Stream {
 public:
  explicit RequestBytesStream(std::string_view request) : request_(request) {}
  bool is_readable() const override { return true; }
  bool is_writable() const override { return true; }
  ssize_t read(char* out, size_t size) override {
    const size_t count = std::min(size, request_.size() - position_);
    std::memcpy(out, request_.data() + position_, count);
    position_ += count;
    return ssize_t(count);
  }
  ssize_t write(const char* bytes, size_t size) override {
    answer_.append(bytes, size);
    return ssize_t(size);
  }
  void get_remote_ip_and_port(std::string& ip, int& port) const override {
    ip = "127.0.0.1";
    port = 0;
  }
  void get_local_ip_and_port(std::string& ip, int& port) const override {
    ip = "127.0.0.1";
    port = 0;
  }
  socket_t socket() const override { return INVALID_SOCKET; }
  const std::string& answer() const { return answer_; }

 private:
  std::string_view request_;
  size_t position_ = 0;
  std::string answer_;
};

// httplib::Server with its request processing (protected there) reachable
// for bytes that did not come from a socket.
class InProcessServer final : public httplib::Server {
 public:
  std::string answer(std::string_view request) {
    RequestBytesStream stream(request);
    bool connection_closed = false;
    process_request(stream, true, connection_closed, [](httplib::Request&) {});
    return stream.answer();
  }
};

// An IP address as a Host header or --host writes it: dotted IPv4, or IPv6
// (bracketed in a Host header, RFC 3986 §3.2.2). Parsed by inet_pton, so
// "127.evil.example" is a name, not an address.
struct IpAddress {
  bool valid = false, loopback = false;
};

IpAddress parse_ip_address(const std::string& text) {
  IpAddress address;
  in_addr v4{};
  if (::inet_pton(AF_INET, text.c_str(), &v4) == 1) {
    address.valid = true;
    address.loopback = (ntohl(v4.s_addr) >> 24) == 127;  // 127.0.0.0/8
    return address;
  }
  const std::string bare = text.size() >= 2 && text.front() == '[' && text.back() == ']' ? text.substr(1, text.size() - 2) : text;
  in6_addr v6{};
  if (::inet_pton(AF_INET6, bare.c_str(), &v6) == 1) {
    address.valid = true;
    address.loopback = IN6_IS_ADDR_LOOPBACK(&v6) || (IN6_IS_ADDR_V4MAPPED(&v6) && v6.s6_addr[12] == 127);
  }
  return address;
}

bool is_loopback(const std::string& host) { return lowercase(host) == "localhost" || parse_ip_address(host).loopback; }

}  // namespace

PreviewServer::PreviewServer(PreviewSession& session, PreviewServerOptions options)
    : session_(session), options_(std::move(options)), server_(std::make_unique<InProcessServer>()) {
  server_->set_payload_max_length(options_.max_body_bytes);
  // Short timeouts and more workers than the library's 8: a client that opens
  // connections and sends nothing must not starve the page.
  server_->set_read_timeout(3, 0);
  server_->set_write_timeout(10, 0);
  server_->set_keep_alive_timeout(3);
  server_->new_task_queue = [] { return new httplib::ThreadPool(32); };
  server_->set_socket_options(exclusive_port_socket_options);
  add_routes();
}

PreviewServer::~PreviewServer() { stop(); }

bool PreviewServer::host_allowed(const std::string& host_header) const {
  // A page on another site could reach the server through a DNS name that it
  // re-points here (DNS rebinding), so names are refused: bound to loopback,
  // only loopback names; bound elsewhere, IP addresses, localhost and this
  // machine's own name.
  const std::string name = lowercase(host_name(host_header));
  if (name.empty()) return false;
  if (is_loopback(options_.host)) return is_loopback(name);
  if (name == "localhost" || parse_ip_address(name).valid || name == lowercase(options_.host)) return true;
  char machine[256] = {};
  return ::gethostname(machine, sizeof machine - 1) == 0 && name == lowercase(machine);
}

void PreviewServer::add_routes() {
  httplib::Server& server = *server_;
  auto log = [this](const std::string& line) {
    if (options_.log) options_.log(line);
  };

  server.set_pre_routing_handler([this](const httplib::Request& request, httplib::Response& response) {
    if (!host_allowed(request.get_header_value("Host"))) {
      send_error(response, 403, "this server answers only requests addressed to " + options_.host);
      return httplib::Server::HandlerResponse::Handled;
    }
    if (request.method != "GET" && request.method != "HEAD" && request.method != "POST") {
      response.set_header("Allow", "GET, HEAD, POST");
      send_error(response, 405, request.method + " is not allowed here; the API uses GET and POST");
      return httplib::Server::HandlerResponse::Handled;
    }
    if (request.method == "POST" && !is_json_media_type(request.get_header_value("Content-Type"))) {
      send_error(response, 415, "POST bodies must be sent as Content-Type: application/json");
      return httplib::Server::HandlerResponse::Handled;
    }
    // The body limit holds only for a declared length: a chunked or unbounded
    // body is refused before it is read.
    if (request.method == "POST" && (request.has_header("Transfer-Encoding") || !request.has_header("Content-Length"))) {
      send_error(response, 411, "POST bodies need a Content-Length (chunked bodies are not accepted)");
      return httplib::Server::HandlerResponse::Handled;
    }
    return httplib::Server::HandlerResponse::Unhandled;
  });

  for (const WebAsset& asset : web_assets()) {
    const std::string type = std::string(asset.content_type) + "; charset=utf-8";
    server.Get(std::string(asset.path), [asset, type](const httplib::Request&, httplib::Response& response) {
      response.set_content(asset.body.data(), asset.body.size(), type.c_str());
      response.set_header("Cache-Control", "no-cache");
    });
  }

  server.Get("/api/scene", [this](const httplib::Request&, httplib::Response& response) {
    send_json(response, 200, session_.describe());
  });

  // What the session's preparation cache did, per kind, as `limner render --stats` prints it.
  server.Get("/api/stats", [this](const httplib::Request&, httplib::Response& response) {
    const PreparationCache& cache = session_.preparation_cache();
    OrderedJson kinds = OrderedJson::array();
    for (const PreparationKindStats& s : cache.stats())
      kinds.push_back({{"kind", s.kind},     {"entries", s.entries}, {"bytes", s.bytes},
                       {"hits", s.hits},     {"misses", s.misses},   {"builds", s.builds},
                       {"build_seconds", s.build_seconds},           {"evictions", s.evictions}});
    send_json(response, 200,
              OrderedJson{{"preparation", kinds}, {"bytes", cache.bytes()}, {"budget_bytes", cache.budget_bytes()}});
  });

  server.Post("/api/scene", [this, log](const httplib::Request& request, httplib::Response& response) {
    OrderedJson body;
    if (!parse_body(request, response, body) || unknown_keys(body, {"document"}, response)) return;
    if (!body.contains("document")) return send_error(response, 400, "the request body needs \"document\": the scene");
    try {
      const OrderedJson description = session_.update(body["document"]);
      log("limner: edit accepted, generation " + std::to_string(description["generation"].get<uint64_t>()));
      send_json(response, 200, description);
    } catch (const StalePreview& stale) {
      send_error(response, 409, "a newer edit took effect while this one loaded; it was dropped");
    } catch (const Error& error) {
      if (error.kind() != ErrorKind::BadInput) throw;
      log("limner: edit refused: " + error.formatted());
      send_error(response, 400, error.message(), location_text(error.where()));
    }
  });

  server.Get("/api/preview", [this](const httplib::Request& request, httplib::Response& response) {
    uint64_t generation = 0, level = 0;
    if (!query_number(request, response, "generation", generation) || !query_number(request, response, "level", level))
      return;
    const std::string view = request.has_param("view") ? request.get_param_value("view") : "color";
    if (level > (1u << 20))
      return send_error(response, 400, "level " + request.get_param_value("level") + " does not exist", "level");
    try {
      const PreviewImage image = session_.render(generation, int(level), view);
      response.set_content(image.png, "image/png");
      response.set_header("Cache-Control", "no-store");
      response.set_header("X-Limner-Generation", std::to_string(image.generation));
      response.set_header("X-Limner-Level", std::to_string(image.level));
      response.set_header("X-Limner-Milliseconds", std::to_string(image.milliseconds));
    } catch (const StalePreview& stale) {
      send_error(response, 409, stale.what());
    } catch (const Error& error) {
      if (error.kind() != ErrorKind::BadInput) throw;
      send_error(response, 400, error.message(), location_text(error.where()));
    }
  });

  server.Post("/api/save", [this, log](const httplib::Request& request, httplib::Response& response) {
    OrderedJson body;
    if (!parse_body(request, response, body) || unknown_keys(body, {"path", "overwrite"}, response)) return;
    if (!body.contains("path") || !body["path"].is_string())
      return send_error(response, 400, "the request body needs \"path\": a file name ending in .json");
    if (body.contains("overwrite") && !body["overwrite"].is_boolean())
      return send_error(response, 400, "\"overwrite\" must be true or false");
    const bool overwrite = body.value("overwrite", false);
    if (body["path"].get<std::string>().empty())
      return send_error(response, 400, "\"path\" is empty: give a file name ending in .json");
    try {
      const SaveResult saved = session_.save(body["path"].get<std::string>(), overwrite);
      log("limner: saved " + saved.path + (saved.backup.empty() ? "" : " (backup " + saved.backup + ")"));
      send_json(response, 200,
                {{"path", saved.path},
                 {"backup", saved.backup.empty() ? OrderedJson(nullptr) : OrderedJson(saved.backup)},
                 {"bytes", saved.bytes}});
    } catch (const SaveRefused& refused) {
      send_error(response, refused.reason == SaveRefused::Reason::Exists ? 409 : 403, refused.what());
    }
  });

  server.set_exception_handler([log](const httplib::Request& request, httplib::Response& response,
                                     std::exception_ptr exception) {
    std::string message = "internal error";
    try {
      if (exception) std::rethrow_exception(exception);
    } catch (const StopRequested&) {
      // A signal stops the server: the edit or preview being prepared stopped with it.
      return send_error(response, 503, "limner serve is stopping");
    } catch (const std::exception& error) {
      message = describe_failure(error).text;
    } catch (...) {
    }
    log("limner: " + request.method + " " + request.path + " failed: " + message);
    send_error(response, 500, message);
  });

  server.set_error_handler(httplib::Server::HandlerWithResponse([](const httplib::Request& request,
                                                                  httplib::Response& response) {
    if (!response.body.empty()) return httplib::Server::HandlerResponse::Unhandled;
    std::string message = "the request failed (HTTP status " + std::to_string(response.status) + ")";
    if (response.status == 400) message = "malformed request";
    if (response.status == 404) message = "no such page: " + request.path;
    if (response.status == 405) message = request.method + " is not allowed on " + request.path;
    if (response.status == 413) message = "the request body is too large";
    send_error(response, response.status, message);
    return httplib::Server::HandlerResponse::Handled;
  }));
}

int PreviewServer::bind() {
  SourceLocation where;
  where.file = "--host " + options_.host + " --port " + std::to_string(options_.port);
  if (options_.port < 0 || options_.port > 65535) throw_input_error(where, "the port must be between 0 and 65535");
  if (options_.port == 0) {
    port_ = server_->bind_to_any_port(options_.host);
    if (port_ <= 0) throw_input_error(where, "cannot listen on " + options_.host + " (any port)");
  } else {
    if (!server_->bind_to_port(options_.host, options_.port))
      throw_input_error(where, "cannot listen on " + options_.host + ":" + std::to_string(options_.port) +
                                   " (in use, or not an address of this machine); try another --port");
    port_ = options_.port;
  }
  return port_;
}

bool PreviewServer::run() { return server_->listen_after_bind(); }

void PreviewServer::stop() {
  if (server_) server_->stop();
}

std::string PreviewServer::answer(std::string_view request) {
  return static_cast<InProcessServer&>(*server_).answer(request);
}

std::string PreviewServer::url() const {
  const std::string host = options_.host.find(':') != std::string::npos ? "[" + options_.host + "]" : options_.host;
  return "http://" + (host == "0.0.0.0" ? std::string("127.0.0.1") : host) + ":" + std::to_string(port_) + "/";
}

}  // namespace limner
