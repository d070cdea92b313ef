#include "trot/firmware/log_channels.hpp"

#include <array>
#include <vector>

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
          [](ByteReader& in, Blackboard& b) { readValue(in, b.get<T>()); }};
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
          }};
}

const std::vector<LogChannel>& channels() {
  static const std::vector<LogChannel> all = {
      channel<FrameInfo>(),      cameraChannel(),          channel<JointAngles>(),      channel<InertialData>(),
      channel<DistanceData>(),   channel<ButtonInput>(),   channel<MotionInfo>(),       channel<NetworkInbox>(),
      channel<RobotIdentity>(),  channel<ImageSummary>(),  channel<CameraPose>(),       channel<BallPercept>(),
      channel<LandmarkPercepts>(), channel<PlayerPercepts>(), channel<LinePointPercepts>(), channel<RobotPose>(),
      channel<BallModel>(),      channel<TeammateStates>(), channel<TeamBall>(),        channel<GameState>(),
      channel<MotionRequest>(),  channel<NetworkOutbox>(),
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
