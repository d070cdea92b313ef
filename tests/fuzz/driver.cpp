// A seeded stand-in for libFuzzer's driver, so fuzz targets run as ordinary ctest regression
// tests with gcc: every corpus file first, then byte flips, truncations, splices and random
// inserts of corpus entries. A crash or sanitizer report fails the test; the input that caused
// it is written to fuzz-crash-<target>.bin for reproduction.
#include <algorithm>
#include <csignal>
#include <cstdint>
#include <cstdlib>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <string>
#include <vector>

#include "trot/util/rng.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);

namespace {
std::vector<std::uint8_t> gCurrent;
std::string gCrashPath;

void saveCurrent() {
  std::ofstream out(gCrashPath, std::ios::binary);
  out.write(reinterpret_cast<const char*>(gCurrent.data()), static_cast<std::streamsize>(gCurrent.size()));
}

void run(const std::vector<std::uint8_t>& input) {
  gCurrent = input;
  LLVMFuzzerTestOneInput(input.data(), input.size());
}
}  // namespace

int main(int argc, char** argv) {
  std::string corpusDir;
  long iterations = 10000;
  std::uint64_t seed = 1;
  std::vector<std::string> files;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--corpus" && i + 1 < argc) corpusDir = argv[++i];
    else if (arg == "--iterations" && i + 1 < argc) iterations = std::stol(argv[++i]);
    else if (arg == "--seed" && i + 1 < argc) seed = std::stoull(argv[++i]);
    else files.push_back(arg);
  }
  gCrashPath = "fuzz-crash-" + std::filesystem::path(argv[0]).filename().string() + ".bin";
  std::vector<std::vector<std::uint8_t>> corpus;
  auto load = [&](const std::filesystem::path& p) {
    std::ifstream in(p, std::ios::binary);
    corpus.emplace_back(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  };
  // The directory's order is the file system's; sorted by name, a run is the same on every machine.
  // (Sorting the contents instead tripped GCC 12's -Wstringop-overread false positive.)
  std::vector<std::filesystem::path> paths;
  if (!corpusDir.empty() && std::filesystem::is_directory(corpusDir))
    for (const auto& entry : std::filesystem::directory_iterator(corpusDir))
      if (entry.is_regular_file()) paths.push_back(entry.path());
  std::sort(paths.begin(), paths.end());
  for (const auto& p : paths) load(p);
  for (const auto& f : files) load(f);
  if (corpus.empty()) corpus.emplace_back();

  std::signal(SIGSEGV, [](int) { saveCurrent(); std::_Exit(139); });
  std::signal(SIGABRT, [](int) { saveCurrent(); std::_Exit(134); });
  for (const auto& input : corpus) run(input);

  trot::Rng rng(seed);
  for (long i = 0; i < iterations; ++i) {
    std::vector<std::uint8_t> input = corpus[rng.below(corpus.size())];
    const int mutations = 1 + static_cast<int>(rng.below(8));
    for (int m = 0; m < mutations; ++m) {
      switch (rng.below(6)) {
        case 0:  // flip a bit
          if (!input.empty()) input[rng.below(input.size())] ^= static_cast<std::uint8_t>(1U << rng.below(8));
          break;
        case 1:  // random byte
          if (!input.empty()) input[rng.below(input.size())] = static_cast<std::uint8_t>(rng.next());
          break;
        case 2:  // truncate
          input.resize(rng.below(input.size() + 1));
          break;
        case 3:  // insert random bytes
          for (std::uint64_t k = rng.below(16); k > 0; --k)
            input.insert(input.begin() + static_cast<long>(rng.below(input.size() + 1)), static_cast<std::uint8_t>(rng.next()));
          break;
        case 4: {  // splice another corpus entry
          const auto& other = corpus[rng.below(corpus.size())];
          if (!other.empty()) {
            const std::size_t from = rng.below(other.size());
            input.insert(input.begin() + static_cast<long>(rng.below(input.size() + 1)), other.begin() + static_cast<long>(from), other.end());
          }
          break;
        }
        default:  // interesting values
          if (input.size() >= 4) {
            static const std::uint32_t kInteresting[] = {0, 1, 0x7F, 0x80, 0xFF, 0xFFFF, 0x7FFFFFFF, 0xFFFFFFFF};
            const std::uint32_t v = kInteresting[rng.below(8)];
            std::memcpy(input.data() + rng.below(input.size() - 3), &v, 4);
          }
      }
    }
    run(input);
  }
  std::cout << "fuzz driver: " << corpus.size() << " corpus inputs and " << iterations << " mutations, no crash\n";
  return 0;
}
