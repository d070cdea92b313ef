#include "trot/sim/memory_network.hpp"

#include <algorithm>

namespace trot::sim {

bool MemoryNetwork::receive(hal::Datagram& datagram) {
  if (count_ == 0) return false;
  datagram = queue_[head_];
  head_ = (head_ + 1) % kCapacity;
  --count_;
  return true;
}

bool MemoryNetwork::send(std::uint16_t port, const std::uint8_t* data, std::size_t size) {
  if (router_ != nullptr) router_->route(robot_, port, data, size);
  return true;
}

bool MemoryNetwork::deliver(std::uint16_t port, const std::uint8_t* data, std::size_t size) {
  if (count_ == kCapacity) {
    ++dropped_;
    return false;
  }
  hal::Datagram& d = queue_[(head_ + count_) % kCapacity];
  const std::size_t n = std::min(size, d.data.size());
  std::copy(data, data + n, d.data.begin());
  d.size = static_cast<std::uint16_t>(n);
  d.truncated = n < size;
  d.port = port;
  d.sourceAddress = 0x7F000001;
  ++count_;
  return true;
}

}  // namespace trot::sim
