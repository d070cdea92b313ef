// Fuzzes the bridge decoders the firmware and the daemon run on every frame from the other
// side: a frame stream (header, CRC, payload per kind), and each payload decoder on raw bytes
// so that mutations are not all stopped by the CRC. Anything may be refused; nothing may crash,
// and whatever decodes must encode to bytes that decode to the same encoding again.
#include <array>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <vector>

#include "trot/protocol/bridge.hpp"

namespace {
namespace pb = trot::protocol::bridge;

template <class Message>
void roundTrip(const std::uint8_t* data, std::size_t size) {
  Message message;
  if (!pb::decode(data, size, message).ok()) return;
  static std::array<std::uint8_t, 2048> once{};
  static std::array<std::uint8_t, 2048> twice{};
  const std::size_t n = pb::encode(message, once.data());
  Message again;
  if (!pb::decode(once.data(), n, again).ok()) std::abort();
  if (pb::encode(again, twice.data()) != n || std::memcmp(once.data(), twice.data(), n) != 0) std::abort();
}

void payload(pb::Kind kind, const std::uint8_t* data, std::size_t size) {
  switch (kind) {
    case pb::Kind::Hello: roundTrip<pb::Hello>(data, size); break;
    case pb::Kind::Welcome: roundTrip<pb::Welcome>(data, size); break;
    case pb::Kind::Sensors: roundTrip<pb::Sensors>(data, size); break;
    case pb::Kind::Actuators: roundTrip<pb::Actuators>(data, size); break;
    case pb::Kind::Bye: roundTrip<pb::Bye>(data, size); break;
    case pb::Kind::Audio: roundTrip<pb::Audio>(data, size); break;
    case pb::Kind::Camera: {
      pb::CameraHeader camera;
      if (pb::decode(data, size, camera).ok() && size != pb::kCameraHeaderSize + camera.pixelBytes()) std::abort();
      break;
    }
  }
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  // As a stream of frames, the way Link::receive reads them.
  std::size_t at = 0;
  while (at < size) {
    pb::Header header;
    if (!pb::decodeHeader(data + at, size - at, header).ok()) break;
    const std::size_t frame = pb::kHeaderSize + header.payloadSize + pb::kCrcSize;
    if (frame > size - at) break;
    if (pb::checkCrc(data + at, frame).ok()) payload(header.kind, data + at + pb::kHeaderSize, header.payloadSize);
    at += frame;
  }
  // As a bare payload: the first byte picks the decoder.
  if (size >= 1) payload(static_cast<pb::Kind>(1 + data[0] % pb::kMaxKind), data + 1, size - 1);
  return 0;
}
