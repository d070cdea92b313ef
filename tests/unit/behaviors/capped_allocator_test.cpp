// The Lua heap: size classes, the cap, block reuse, and a random workload checked against a
// shadow copy of every block's bytes.
#include "trot/behaviors/capped_allocator.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <map>
#include <vector>

#include "trot/util/rng.hpp"

namespace trot::behaviors {
namespace {

void* alloc(CappedAllocator& a, void* p, std::size_t old, std::size_t size) {
  return CappedAllocator::allocate(&a, p, old, size);
}

TEST(LuaHeap, ClassesCoverTheRequestWithBoundedWaste) {
  for (std::size_t n = 1; n < (1U << 22); n += 1 + n / 7) {
    const std::size_t c = CappedAllocator::classSize(n);
    EXPECT_GE(c, n) << n;
    EXPECT_EQ(c % 16, 0U) << n;
    EXPECT_LE(c, n <= 512 ? n + 15 : n + n / 4 + 1) << n;
  }
  EXPECT_EQ(CappedAllocator::classSize(512), 512U);
  EXPECT_EQ(CappedAllocator::classSize(513), 640U);
  EXPECT_EQ(CappedAllocator::classSize(1024), 1024U);
  EXPECT_EQ(CappedAllocator::classSize(1025), 1280U);
}

TEST(LuaHeap, RefusesPastTheCapAndCountsIt) {
  CappedAllocator heap(64 * 1024);
  std::vector<void*> blocks;
  for (int i = 0; i < 64; ++i) {
    void* b = alloc(heap, nullptr, 0, 1000);
    ASSERT_NE(b, nullptr) << i;
    blocks.push_back(b);
  }
  EXPECT_EQ(alloc(heap, nullptr, 0, 2000), nullptr);
  EXPECT_EQ(heap.refusals(), 1U);
  EXPECT_EQ(heap.used(), 64'000U);
  // A failed growth leaves the block as it was; a shrink always succeeds.
  std::memset(blocks[0], 0x5A, 1000);
  EXPECT_EQ(alloc(heap, blocks[0], 1000, 5000), nullptr);
  EXPECT_EQ(static_cast<unsigned char*>(blocks[0])[999], 0x5A);
  void* shrunk = alloc(heap, blocks[0], 1000, 10);
  ASSERT_NE(shrunk, nullptr);
  EXPECT_EQ(static_cast<unsigned char*>(shrunk)[9], 0x5A);
  blocks[0] = shrunk;
  EXPECT_EQ(heap.used(), 63'010U);
}

TEST(LuaHeap, FreedBlocksAreReusedAndTheRegionStopsGrowing) {
  CappedAllocator heap(1 << 20);
  for (int round = 0; round < 1000; ++round) {
    std::vector<void*> blocks;
    for (std::size_t size : {24U, 56U, 100U, 700U, 3000U}) blocks.push_back(alloc(heap, nullptr, 0, size));
    std::size_t k = 0;
    for (std::size_t size : {24U, 56U, 100U, 700U, 3000U}) alloc(heap, blocks[k++], size, 0);
  }
  EXPECT_EQ(heap.used(), 0U);
  EXPECT_LE(heap.regionTouched(), 32U + 64U + 112U + 768U + 3072U);
}

TEST(LuaHeap, RandomWorkloadKeepsEveryBlocksBytesAndAlignment) {
  CappedAllocator heap(4 << 20);
  Rng rng(11);
  struct Block {
    std::size_t size;
    std::uint8_t fill;
  };
  std::map<void*, Block> live;
  auto check = [](void* p, const Block& b) {
    const auto* bytes = static_cast<const std::uint8_t*>(p);
    for (std::size_t i = 0; i < b.size; i += 1 + b.size / 16)
      if (bytes[i] != b.fill) return false;
    return b.size == 0 || bytes[b.size - 1] == b.fill;
  };
  std::size_t expectedUsed = 0;
  for (int step = 0; step < 40000; ++step) {
    const std::uint64_t r = rng.next();
    const std::size_t size = (r & 7U) == 0 ? 1 + (r >> 8) % 20000 : 1 + (r >> 8) % 300;
    if (live.empty() || (r >> 40) % 3 == 0) {
      void* p = alloc(heap, nullptr, 5, size);  // a type tag as old size, as Lua passes
      if (p == nullptr) continue;
      ASSERT_EQ(reinterpret_cast<std::uintptr_t>(p) % 16, 0U);
      const auto fill = static_cast<std::uint8_t>(r >> 32);
      std::memset(p, fill, size);
      ASSERT_TRUE(live.emplace(p, Block{size, fill}).second) << "block handed out twice";
      expectedUsed += size;
    } else {
      auto it = live.begin();
      std::advance(it, static_cast<long>((r >> 20) % live.size()));
      void* p = it->first;
      const Block b = it->second;
      ASSERT_TRUE(check(p, b)) << "a block's bytes changed under it";
      live.erase(it);
      if ((r >> 50) % 2 == 0) {
        alloc(heap, p, b.size, 0);
        expectedUsed -= b.size;
      } else {
        void* q = alloc(heap, p, b.size, size);
        if (q == nullptr) {  // refused growth: the old block stays
          live.emplace(p, b);
          continue;
        }
        const auto* bytes = static_cast<const std::uint8_t*>(q);
        for (std::size_t i = 0; i < std::min(size, b.size); ++i) ASSERT_EQ(bytes[i], b.fill) << "resize lost data";
        std::memset(q, b.fill, size);
        live.emplace(q, Block{size, b.fill});
        expectedUsed = expectedUsed - b.size + size;
      }
    }
    ASSERT_EQ(heap.used(), expectedUsed);
  }
  for (const auto& [p, b] : live) EXPECT_TRUE(check(p, b));
  EXPECT_LE(heap.peak(), heap.limit());
  EXPECT_LE(heap.regionTouched(), heap.regionBytes());
}

}  // namespace
}  // namespace trot::behaviors
