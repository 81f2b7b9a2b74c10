// The main() of a fuzz target in a normal build: runs LLVMFuzzerTestOneInput once
// on every file of the folders (or files) given, in name order, so the seed corpus
// and every reproducer ever found run as a regression test without libFuzzer.
// A failing input aborts (the sanitizers or the target's checks), naming itself
// first. Every input is also fed in chunks and to every configuration (fuzz_harness.hpp samples both
// under libFuzzer). Hidden files (.gitkeep) are skipped; finding no input at all is an error.

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <vector>

#include "fuzz_harness.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);

namespace fs = std::filesystem;

namespace {

void collect(const fs::path& path, std::vector<fs::path>& inputs) {
  if (fs::is_directory(path)) {
    for (const auto& entry : fs::directory_iterator(path)) {
      if (entry.is_regular_file() && !entry.path().filename().string().starts_with(".")) inputs.push_back(entry.path());
    }
  } else if (fs::is_regular_file(path)) {
    inputs.push_back(path);
  } else {
    std::fprintf(stderr, "replay: no such file or folder: %s\n", path.c_str());
    std::exit(2);
  }
}

}  // namespace

int main(int argc, char** argv) {
  // A regression test has a few hundred inputs: each is checked every way.
  sf::fuzz::feed_every_way = true;
  std::vector<fs::path> inputs;
  for (int i = 1; i < argc; ++i) {
    const std::size_t before = inputs.size();
    collect(argv[i], inputs);
    std::sort(inputs.begin() + static_cast<std::ptrdiff_t>(before), inputs.end());
  }
  if (inputs.empty()) {
    std::fprintf(stderr, "replay: no inputs\n");
    return 2;
  }
  for (const auto& input : inputs) {
    std::fprintf(stderr, "replay: %s\n", input.c_str());
    std::ifstream in(input, std::ios::binary);
    const std::vector<char> bytes{std::istreambuf_iterator<char>(in), {}};
    LLVMFuzzerTestOneInput(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size());
  }
  std::printf("replay: %zu inputs, all passed\n", inputs.size());
  return 0;
}
