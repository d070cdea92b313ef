#include "trot/firmware/log_channels.hpp"

#include <array>
#include <memory>
#include <vector>

#include "trot/firmware/log_json.hpp"
#include "trot/representations/audio.hpp"
#include "trot/representations/behavior.hpp"
#include "trot/representations/frame.hpp"
#include "trot/representations/game.hpp"
#include "trot/representations/motion.hpp"
#include "trot/representations/network.hpp"
#include "trot/representations/percepts.hpp"
#include "trot/representations/world.hpp"

namespace trot::firmware {
namespace {

template <Representation T>
LogChannel channel() {
  return {T::kRepresentationName, representationId<T>(),
          [](const Blackboard& b, ByteWriter& out) { writeValue(out, b.get<T>()); },
          [](ByteReader& in, Blackboard& b) { readValue(in, b.get<T>()); },
          [](ByteReader& in) {
            const auto value = std::make_unique<T>();
            readValue(in, *value);
            return in.failed() ? std::string("null") : toJson(*value).dump();
          }};
}

// Pixels are stored raw after the frame's geometry; on reading, the image points into the log.
LogChannel cameraChannel() {
  return {CameraImage::kRepresentationName, representationId<CameraImage>(),
          [](const Blackboard& b, ByteWriter& out) {
            const auto& image = b.get<CameraImage>();
            writeValue(out, image.width);
            writeValue(out, image.height);
            writeValue(out, image.timestamp);
            writeValue(out, image.sequence);
            if (image.yuyv != nullptr) out.raw(image.yuyv, std::size_t{image.width} * image.height * 2);
          },
          [](ByteReader& in, Blackboard& b) {
            auto& image = b.get<CameraImage>();
            readValue(in, image.width);
            readValue(in, image.height);
            readValue(in, image.timestamp);
            readValue(in, image.sequence);
            image.yuyv = in.take(std::size_t{image.width} * image.height * 2);
            image.recorded = image.yuyv != nullptr;
          },
          [](ByteReader& in) {
            // The geometry and timing: a JSON line per cycle must stay readable, so no pixels.
            CameraImage image;
            readValue(in, image.width);
            readValue(in, image.height);
            readValue(in, image.timestamp);
            readValue(in, image.sequence);
            const bool pixels = in.take(std::size_t{image.width} * image.height * 2) != nullptr;
            const nlohmann::json j = {{"width", image.width},
                                      {"height", image.height},
                                      {"timestamp", image.timestamp},
                                      {"sequence", image.sequence},
                                      {"pixels", pixels}};
            return j.dump();
          }};
}

const std::vector<LogChannel>& channels() {
  static const std::vector<LogChannel> all = {
      channel<FrameInfo>(),         cameraChannel(),
      channel<JointAngles>(),       channel<InertialData>(),
      channel<DistanceData>(),      channel<ButtonInput>(),
      channel<MotionInfo>(),        channel<NetworkInbox>(),
      channel<RobotIdentity>(),     channel<ImageSummary>(),
      channel<CameraPose>(),        channel<BallPercept>(),
      channel<LandmarkPercepts>(),  channel<PlayerPercepts>(),
      channel<LinePointPercepts>(), channel<RobotPose>(),
      channel<BallModel>(),         channel<TeammateStates>(),
      channel<TeamBall>(),          channel<GameState>(),
      channel<MotionRequest>(),     channel<NetworkOutbox>(),
      channel<AudioData>(),         channel<WhistleState>(),
      channel<BehaviorStatus>(),    channel<TeamMessageFields>(),
  };
  return all;
}

}  // namespace

std::span<const LogChannel> logChannels() { return channels(); }

const LogChannel* findLogChannel(std::string_view name) {
  for (const auto& c : channels())
    if (c.name == name) return &c;
  return nullptr;
}

}  // namespace trot::firmware
