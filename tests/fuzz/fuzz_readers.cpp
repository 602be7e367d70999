// libFuzzer target over every mesh reader and validation. The first byte selects the format
// (value % 5: OFF, OBJ, PLY, PMI, STL); the rest is the file. Every input must either load, with
// every Surface satisfying the mesh invariants (mesh_invariants.hpp), or throw a pm::Error that
// is not `internal`; anything else (crash, sanitizer report, other exception, hang) is a bug.
//
// Build: cmake -DPM_BUILD_FUZZ=ON, target fuzz_readers (tests/fuzz/CMakeLists.txt); run:
//   build/bin/fuzz_readers -max_len=4096 -timeout=10 -rss_limit_mb=2048 CORPUS_DIR tests/data/broken/fuzz
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "core/error.hpp"
#include "mesh/load.hpp"
#include "mesh_invariants.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const pm::MeshFormat formats[5] = {pm::MeshFormat::off, pm::MeshFormat::obj, pm::MeshFormat::ply,
                                     pm::MeshFormat::pmi, pm::MeshFormat::stl};
  const pm::MeshFormat format = formats[data[0] % 5];
  const std::string_view bytes(reinterpret_cast<const char*>(data) + 1, size - 1);
  for (int variant = 0; variant < 2; ++variant) {
    pm::LoadOptions options;
    options.triangulate = variant == 1;
    options.allow_nonorientable = variant == 1;
    options.weld_tolerance = variant == 1 ? 1e-3 : 0;
    try {
      auto surfaces = pm::load_surfaces_from_bytes(bytes, format, options);
      for (const auto& s : surfaces)
        if (!pm_fuzz::mesh_invariant_violation(s).empty()) __builtin_trap();
    } catch (const pm::Error& e) {
      if (e.code() == pm::ErrorCode::internal) __builtin_trap();  // a library invariant broke
    }
  }
  return 0;
}
