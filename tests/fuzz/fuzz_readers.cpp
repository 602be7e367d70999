// libFuzzer target over every mesh reader and validation. The first byte selects the format
// (value % 4: OFF, OBJ, PLY, PMI); the rest is the file. Every input must either load or throw
// pm::Error; anything else (crash, sanitizer report, other exception, hang) is a bug.
//
// Build (from the repository root; see tests/fuzz/README.md):
//   clang++ -std=gnu++20 -O1 -g -fsanitize=fuzzer,address,undefined -Ilib \
//     tests/fuzz/fuzz_readers.cpp lib/mesh/*.cpp lib/core/*.cpp -lmpfr -lgmp -o /tmp/fuzz_readers
// Run:
//   /tmp/fuzz_readers -max_len=4096 -timeout=10 -rss_limit_mb=2048 /tmp/fuzz_corpus tests/data/broken
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "core/error.hpp"
#include "mesh/load.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const pm::MeshFormat formats[4] = {pm::MeshFormat::off, pm::MeshFormat::obj, pm::MeshFormat::ply, pm::MeshFormat::pmi};
  const pm::MeshFormat format = formats[data[0] % 4];
  const std::string_view bytes(reinterpret_cast<const char*>(data) + 1, size - 1);
  for (bool flags : {false, true}) {
    pm::LoadOptions options;
    options.triangulate = flags;
    options.allow_nonorientable = flags;
    try {
      auto surfaces = pm::load_surfaces_from_bytes(bytes, format, options);
      for (const auto& s : surfaces) s.complex.check_invariants();
    } catch (const pm::Error& e) {
      if (e.code() == pm::ErrorCode::internal) __builtin_trap();  // a library invariant broke
    }
  }
  return 0;
}
