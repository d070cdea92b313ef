#include "trot/view/server.hpp"

#include <httplib.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <sys/socket.h>

#include <chrono>
#include <filesystem>
#include <thread>

namespace trot::view {
namespace {

// A page polls over one kept-alive connection and fetches the camera over another: eight
// threads serve a few pages while a stalled client holds one.
constexpr int kServerThreads = 8;
constexpr int kSocketTimeoutS = 2;
constexpr std::size_t kMaxRequestBody = 4096;  // the controls' posts carry their values in the query

void sendJson(httplib::Response& response, const nlohmann::json& body) {
  response.set_header("Cache-Control", "no-store");
  response.set_content(body.dump(), "application/json");
}

void sendError(httplib::Response& response, int status, const std::string& message) {
  response.status = status;
  sendJson(response, {{"error", message}});
}

int robotParameter(const httplib::Request& request) {
  try {
    return request.has_param("robot") ? std::stoi(request.get_param_value("robot")) : -1;
  } catch (const std::exception&) {
    return -1;
  }
}

}  // namespace

std::string defaultWebDir() {
  std::error_code ec;
  if (std::filesystem::is_directory(TROT_VIEW_SOURCE_DIR, ec)) return TROT_VIEW_SOURCE_DIR;
  return TROT_VIEW_INSTALL_DIR;
}

bool parseViewAddress(const std::string& address, std::string& host, int& port, std::string& error) {
  const auto colon = address.rfind(':');
  host = colon == std::string::npos || colon == 0 ? "127.0.0.1" : address.substr(0, colon);
  const std::string portText = colon == std::string::npos ? address : address.substr(colon + 1);
  try {
    std::size_t used = 0;
    port = std::stoi(portText, &used);
    if (used == portText.size() && port >= 0 && port <= 65535) return true;
  } catch (const std::exception&) {
  }
  error = "view address '" + address + "': expected HOST:PORT, e.g. 127.0.0.1:8080";
  return false;
}

ViewServer::ViewServer(ViewSource& source, std::string webDir)
    : source_(source), webDir_(std::move(webDir)), http_(std::make_unique<httplib::Server>()) {
  http_->new_task_queue = [] { return new httplib::ThreadPool(kServerThreads); };
  http_->set_read_timeout(kSocketTimeoutS, 0);
  http_->set_write_timeout(kSocketTimeoutS, 0);
  http_->set_keep_alive_timeout(kSocketTimeoutS);
  http_->set_payload_max_length(kMaxRequestBody);
  // httplib's default adds SO_REUSEPORT, with which a second view on a taken port would bind too
  // and share the first one's clients. SO_REUSEADDR alone lets a restart take its port back.
  // TCP_NODELAY (inherited by the accepted sockets): httplib writes a response's header and body
  // apart, and on a kept-alive connection Nagle's algorithm would hold the body back until the
  // page's delayed acknowledgement.
  http_->set_socket_options([](socket_t sock) {
    int yes = 1;
    ::setsockopt(sock, SOL_SOCKET, SO_REUSEADDR, &yes, sizeof(yes));
    ::setsockopt(sock, IPPROTO_TCP, TCP_NODELAY, &yes, sizeof(yes));
  });
  routes();
}

ViewServer::~ViewServer() { stop(); }

void ViewServer::routes() {
  http_->set_mount_point("/", webDir_);
  http_->Get("/api/info", [this](const httplib::Request&, httplib::Response& res) { sendJson(res, source_.info()); });
  http_->Get("/api/state", [this](const httplib::Request&, httplib::Response& res) { sendJson(res, source_.state()); });
  http_->Get("/api/camera", [this](const httplib::Request& req, httplib::Response& res) {
    std::string frame;
    if (!source_.camera(robotParameter(req), frame)) return sendError(res, 404, "no camera frame for this robot (yet)");
    res.set_header("Cache-Control", "no-store");
    res.set_content(frame, "application/octet-stream");
  });
  http_->Post("/api/control", [this](const httplib::Request& req, httplib::Response& res) {
    const std::string command = req.has_param("cmd") ? req.get_param_value("cmd") : "";
    const std::string value = req.has_param("value") ? req.get_param_value("value") : "";
    if (!source_.controls().apply(command, value)) return sendError(res, 400, "unknown control '" + command + "'");
    sendJson(res, source_.controls().json());
  });
  http_->Post("/api/seek", [this](const httplib::Request& req, httplib::Response& res) {
    double t = 0.0;
    try {
      t = std::stod(req.has_param("t") ? req.get_param_value("t") : "");
    } catch (const std::exception&) {
      return sendError(res, 400, "seek needs t=SECONDS");
    }
    if (!source_.seek(t)) return sendError(res, 400, "this view cannot seek");
    sendJson(res, {{"t", t}});
  });
  http_->set_exception_handler([](const httplib::Request&, httplib::Response& res, std::exception_ptr error) {
    std::string what = "internal error";
    try {
      std::rethrow_exception(error);
    } catch (const std::exception& e) {
      what = e.what();
    } catch (...) {
    }
    sendError(res, 500, what);
  });
}

bool ViewServer::start(const std::string& address, std::string& error) {
  int port = 0;
  if (!parseViewAddress(address, host_, port, error)) return false;
  if (!std::filesystem::is_regular_file(std::filesystem::path(webDir_) / "index.html")) {
    error = "view: no page in " + webDir_;
    return false;
  }
  port_ = port == 0 ? http_->bind_to_any_port(host_) : (http_->bind_to_port(host_, port) ? port : -1);
  if (port_ <= 0) {
    error = "view: cannot listen on " + address;
    return false;
  }
  thread_ = std::thread([this] {
    http_->listen_after_bind();
    listening_ = false;
  });
  return true;
}

// httplib's stop() reaches only a loop that already runs: ask until the loop has ended.
void ViewServer::stop() {
  if (!thread_.joinable()) return;
  while (listening_) {
    http_->stop();
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  thread_.join();
}

std::string ViewServer::url() const { return "http://" + host_ + ":" + std::to_string(port_) + "/"; }

}  // namespace trot::view
