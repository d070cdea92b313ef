// The view's server on loopback against a real lockstep firmware: the page and its scripts, the
// JSON of the robot's snapshot and of the truth, the controls, the camera frame, and the server
// surviving garbage, closed and stalled clients.
#include <arpa/inet.h>
#include <gtest/gtest.h>
#include <httplib.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <sys/time.h>
#include <unistd.h>

#include <chrono>
#include <nlohmann/json.hpp>
#include <string>
#include <thread>
#include <vector>

#include "firmware_fixture.hpp"
#include "trot/firmware/view_probe.hpp"
#include "trot/framework/field_model.hpp"
#include "trot/view/live_source.hpp"
#include "trot/view/server.hpp"

namespace {
using nlohmann::json;
using Clock = std::chrono::steady_clock;

class ViewServerTest : public ::testing::Test {
 protected:
  ViewServerTest()
      : firmware("sim"),
        probe(10001),
        field(trot::loadField(trot::defaultFieldPath())),
        source(field, {{true, 1, &probe}, {false, 1, nullptr}}, 0.0, {{"title", "test"}}, nullptr),
        server(source) {
    firmware.runtime->attachView(&probe);
    std::string error;
    if (!server.start("127.0.0.1:0", error)) throw std::runtime_error(error);
    client = std::make_unique<httplib::Client>("127.0.0.1", server.port());
    client->set_read_timeout(5, 0);
  }
  ~ViewServerTest() override { firmware.runtime->attachView(nullptr); }

  json getJson(const std::string& path) {
    auto response = client->Get(path);
    if (!response || response->status != 200) {
      ADD_FAILURE() << path << ": " << (response ? std::to_string(response->status) : "no answer");
      return {};
    }
    return json::parse(response->body);
  }

  trot::testing::LockstepFirmware firmware;
  trot::firmware::ViewProbe probe;
  trot::FieldModel field;
  trot::view::LiveSource source;
  trot::view::ViewServer server;
  std::unique_ptr<httplib::Client> client;
};

// A raw connection to the server, for what no well-behaved client sends.
int connectRaw(int port) {
  const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in address{};
  address.sin_family = AF_INET;
  address.sin_port = htons(static_cast<std::uint16_t>(port));
  address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  if (::connect(fd, reinterpret_cast<sockaddr*>(&address), sizeof(address)) != 0) {
    ::close(fd);
    return -1;
  }
  timeval timeout{5, 0};
  ::setsockopt(fd, SOL_SOCKET, SO_RCVTIMEO, &timeout, sizeof(timeout));
  return fd;
}

// Sends `bytes` and returns what the server answers until it closes (or 5 s pass).
std::string exchangeRaw(int port, const std::string& bytes) {
  const int fd = connectRaw(port);
  if (fd < 0) return "no connection";
  ::send(fd, bytes.data(), bytes.size(), MSG_NOSIGNAL);
  std::string answer;
  char buffer[4096];
  for (ssize_t n = 0; (n = ::recv(fd, buffer, sizeof(buffer), 0)) > 0;)
    answer.append(buffer, static_cast<std::size_t>(n));
  ::close(fd);
  return answer;
}

TEST_F(ViewServerTest, ServesThePageAndItsScripts) {
  auto page = client->Get("/");
  ASSERT_TRUE(page);
  EXPECT_EQ(page->status, 200);
  EXPECT_NE(page->body.find("<canvas id=\"field\""), std::string::npos);
  for (const char* file : {"/view.js", "/field.js", "/panel.js", "/view.css"}) {
    auto response = client->Get(file);
    ASSERT_TRUE(response) << file;
    EXPECT_EQ(response->status, 200) << file;
    EXPECT_GT(response->body.size(), 100U) << file;
  }
  auto missing = client->Get("/no_such_file.js");
  ASSERT_TRUE(missing);
  EXPECT_EQ(missing->status, 404);
}

TEST_F(ViewServerTest, InfoDescribesTheField) {
  const json info = getJson("/api/info");
  EXPECT_EQ(info["mode"], "live");
  EXPECT_EQ(info["title"], "test");
  EXPECT_FLOAT_EQ(info["field"]["length"].get<float>(), field.length);
  EXPECT_EQ(info["field"]["goals"].size(), 2U);
  EXPECT_EQ(info["field"]["lines"].size(), field.lines().size());
}

TEST_F(ViewServerTest, StateShowsTheRobotsSnapshotAndTheTruth) {
  json state = getJson("/api/state");
  ASSERT_EQ(state["robots"].size(), 2U);
  EXPECT_FALSE(state["truth"].get<bool>());
  EXPECT_FALSE(state["robots"][0]["live"].get<bool>());  // no cycle yet

  ASSERT_TRUE(firmware.runtime->runLockstep(20));
  trot::view::FieldTruth truth;
  truth.valid = true;
  truth.time = 12.5;
  truth.redScore = 2;
  truth.blueScore = 1;
  truth.ballX = 300.0;
  truth.robotCount = 2;
  truth.robots[0] = {true, 1, -1000.0, 200.0, 0.5, false, false, false, 0, 0};
  truth.robots[1] = {false, 1, 1000.0, 0.0, 3.0, false, true, false, 2, 17};
  source.publishTruth(truth);

  state = getJson("/api/state");
  EXPECT_TRUE(state["truth"].get<bool>());
  EXPECT_EQ(state["score"]["red"], 2);
  EXPECT_EQ(state["score"]["blue"], 1);
  EXPECT_DOUBLE_EQ(state["ball"]["x"].get<double>(), 300.0);
  const json& red = state["robots"][0];
  EXPECT_EQ(red["name"], "red1");
  EXPECT_TRUE(red["live"].get<bool>());
  EXPECT_EQ(red["cycle"].get<std::uint64_t>(), 19U);  // the 20th cycle is number 19
  EXPECT_GT(red["cycle_us"].get<double>(), 0.0);
  EXPECT_TRUE(red["believed"]["pose"].contains("confidence"));
  EXPECT_TRUE(red["behavior"].contains("reloads"));
  EXPECT_DOUBLE_EQ(red["truth"]["x"].get<double>(), -1000.0);
  const json& blue = state["robots"][1];
  EXPECT_FALSE(blue.contains("live"));  // its firmware is elsewhere: truth only
  EXPECT_EQ(blue["truth"]["penalty"], "player_pushing");
  EXPECT_EQ(blue["truth"]["penalty_s"], 17);
}

TEST_F(ViewServerTest, ControlsAnswerAndRefuseUnknownCommands) {
  auto paused = client->Post("/api/control?cmd=pause");
  ASSERT_TRUE(paused);
  EXPECT_EQ(paused->status, 200);
  EXPECT_TRUE(json::parse(paused->body)["paused"].get<bool>());
  auto speed = client->Post("/api/control?cmd=speed&value=4");
  ASSERT_TRUE(speed);
  EXPECT_DOUBLE_EQ(json::parse(speed->body)["speed"].get<double>(), 4.0);
  for (const char* bad : {"/api/control?cmd=explode", "/api/control?cmd=speed&value=fast", "/api/control"}) {
    auto response = client->Post(bad);
    ASSERT_TRUE(response) << bad;
    EXPECT_EQ(response->status, 400) << bad;
    EXPECT_TRUE(json::parse(response->body).contains("error")) << bad;
  }
  auto seek = client->Post("/api/seek?t=3");
  ASSERT_TRUE(seek);
  EXPECT_EQ(seek->status, 400);  // a live run cannot seek
  EXPECT_TRUE(getJson("/api/state")["controls"]["paused"].get<bool>());
}

TEST_F(ViewServerTest, CameraFrameAfterAsking) {
  auto none = client->Get("/api/camera?robot=0");
  ASSERT_TRUE(none);
  EXPECT_EQ(none->status, 404);  // asked now, copied from the next frame on
  ASSERT_TRUE(firmware.runtime->runLockstep(3));
  auto frame = client->Get("/api/camera?robot=0");
  ASSERT_TRUE(frame);
  ASSERT_EQ(frame->status, 200);
  const std::string& bytes = frame->body;
  ASSERT_GT(bytes.size(), 8U);
  const auto u8 = [&bytes](std::size_t i) { return static_cast<std::uint32_t>(static_cast<unsigned char>(bytes[i])); };
  const std::uint32_t marks = u8(0) | u8(1) << 8 | u8(2) << 16 | u8(3) << 24;
  EXPECT_TRUE(json::parse(bytes.substr(4, marks)).is_array());
  const std::uint32_t width = u8(4 + marks) | u8(5 + marks) << 8;
  const std::uint32_t height = u8(6 + marks) | u8(7 + marks) << 8;
  EXPECT_GT(width, 0U);
  EXPECT_GT(height, 0U);
  EXPECT_EQ(bytes.size(), 8 + marks + width * height * 5);
  for (const char* bad : {"/api/camera?robot=1", "/api/camera?robot=99", "/api/camera?robot=x", "/api/camera"}) {
    auto response = client->Get(bad);
    ASSERT_TRUE(response) << bad;
    EXPECT_EQ(response->status, 404) << bad;
  }
}

TEST_F(ViewServerTest, SurvivesGarbageClosedAndStalledClients) {
  const int port = server.port();
  EXPECT_NE(exchangeRaw(port, "\x01\x02garbage\xff\r\n\r\n").find("400"), std::string::npos);
  EXPECT_NE(exchangeRaw(port, "GET /" + std::string(20000, 'a') + " HTTP/1.1\r\n\r\n").find("HTTP/1.1 4"),
            std::string::npos);
  EXPECT_EQ(exchangeRaw(port, "GET /../../../../etc/passwd HTTP/1.1\r\nHost: x\r\n\r\n").find("root:"),
            std::string::npos);
  const std::string big =
      "POST /api/control?cmd=pause HTTP/1.1\r\nHost: x\r\nContent-Length: 100000\r\n\r\n" + std::string(100000, 'x');
  EXPECT_NE(exchangeRaw(port, big).find("413"), std::string::npos);
  // Clients that connect and vanish, and clients that stall in the middle of a request.
  for (int i = 0; i < 20; ++i) ::close(connectRaw(port));
  std::vector<int> stalled;
  for (int i = 0; i < 3; ++i) {
    stalled.push_back(connectRaw(port));
    ::send(stalled.back(), "GET /api/state HTTP/1.1\r\nHo", 27, MSG_NOSIGNAL);
  }
  const auto t0 = Clock::now();
  EXPECT_EQ(getJson("/api/state")["robots"].size(), 2U);
  // Served while the stalled clients still hold their threads (they time out after 2 s); the
  // margin is for a loaded machine.
  EXPECT_LT(std::chrono::duration<double>(Clock::now() - t0).count(), 1.5) << "a stalled client held up the others";
  for (int fd : stalled) ::close(fd);
  httplib::Client fresh("127.0.0.1", port);
  auto response = fresh.Get("/api/info");
  ASSERT_TRUE(response);
  EXPECT_EQ(response->status, 200);
}

TEST(ViewAddress, LoopbackUnlessAHostIsNamed) {
  std::string host;
  int port = -1;
  std::string error;
  ASSERT_TRUE(trot::view::parseViewAddress("8080", host, port, error));
  EXPECT_EQ(host, "127.0.0.1");
  EXPECT_EQ(port, 8080);
  ASSERT_TRUE(trot::view::parseViewAddress(":0", host, port, error));
  EXPECT_EQ(host, "127.0.0.1");
  EXPECT_EQ(port, 0);
  ASSERT_TRUE(trot::view::parseViewAddress("0.0.0.0:9000", host, port, error));
  EXPECT_EQ(host, "0.0.0.0");
  for (const char* bad : {"", "host:", "host:port", "127.0.0.1:70000", "127.0.0.1:-1"}) {
    EXPECT_FALSE(trot::view::parseViewAddress(bad, host, port, error)) << bad;
    EXPECT_NE(error.find("HOST:PORT"), std::string::npos);
  }
}

TEST(ViewAddress, APortInUseIsAnError) {
  trot::FieldModel field = trot::loadField(trot::defaultFieldPath());
  trot::view::LiveSource source(field, {}, 0.0, json::object(), nullptr);
  trot::view::ViewServer first(source);
  std::string error;
  ASSERT_TRUE(first.start("127.0.0.1:0", error)) << error;
  trot::view::ViewServer second(source);
  EXPECT_FALSE(second.start("127.0.0.1:" + std::to_string(first.port()), error));
  EXPECT_NE(error.find("cannot listen"), std::string::npos);
}

}  // namespace
