// Helpers shared by the doctest suites: skips for data that lives outside the repository
// (../shared).
#pragma once
#include <doctest/doctest.h>

#include <filesystem>
#include <string>

namespace pm::test {

/// True when `path` does not exist. For a decorator, so that doctest reports the test as
/// skipped (and ctest does not list it) instead of passing without checking anything:
///   TEST_CASE("..." * doctest::skip(pm::test::absent(PM_SHARED_DIR "/meshes/x.off")))
inline bool absent(const std::string& path) { return !std::filesystem::exists(path); }

}  // namespace pm::test
