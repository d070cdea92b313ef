#pragma once
// The view's web server (cpp-httplib): the page from the tree's tools/view/web and the JSON of a
// ViewSource, on a few threads of its own. Bound to loopback unless the address names another
// host. A slow or vanished client costs one of its threads for at most the socket timeouts.
#include <atomic>
#include <memory>
#include <string>
#include <thread>

#include "trot/view/source.hpp"

namespace httplib {
class Server;
}

namespace trot::view {

// The page's folder: the source tree's tools/view/web, else the installed share/trot/view.
std::string defaultWebDir();

// "HOST:PORT", ":PORT" or "PORT" (host 127.0.0.1); false with `error` when it is none.
bool parseViewAddress(const std::string& address, std::string& host, int& port, std::string& error);

class ViewServer {
 public:
  explicit ViewServer(ViewSource& source, std::string webDir = defaultWebDir());
  ~ViewServer();
  ViewServer(const ViewServer&) = delete;
  ViewServer& operator=(const ViewServer&) = delete;

  // Binds (port 0: any free one) and serves on a thread; false with `error` when it cannot.
  bool start(const std::string& address, std::string& error);
  void stop();
  int port() const { return port_; }
  std::string url() const;

 private:
  void routes();

  ViewSource& source_;
  std::string webDir_;
  std::unique_ptr<httplib::Server> http_;
  std::thread thread_;
  std::atomic<bool> listening_{true};
  std::string host_;
  int port_ = 0;
};

}  // namespace trot::view
