// Helpers shared by the mesh tests.
#pragma once
#include <doctest/doctest.h>

#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>

#include "core/error.hpp"
#include "mesh/load.hpp"

namespace mesh_test {

inline std::string temp_path(const std::string& name) {
  auto dir = std::filesystem::temp_directory_path() / "pm_mesh_tests";
  std::filesystem::create_directories(dir);
  return (dir / name).string();
}

inline std::string write_temp(const std::string& name, const std::string& bytes) {
  std::string p = temp_path(name);
  std::ofstream(p, std::ios::binary) << bytes;
  return p;
}

/// Runs f, requires it to throw pm::Error with `code`, returns the error's element.
template <class F>
std::string expect_error(F&& f, pm::ErrorCode code) {
  try {
    f();
  } catch (const pm::Error& e) {
    INFO(e.what());
    CHECK(std::string(pm::error_code_name(e.code())) == std::string(pm::error_code_name(code)));
    return e.element() + " | " + e.what();
  }
  FAIL("no pm::Error thrown");
  return {};
}

/// Appends the bytes of a value in little- or big-endian order.
template <class T>
void put(std::string& out, T value, bool big_endian) {
  unsigned char b[sizeof(T)];
  std::memcpy(b, &value, sizeof(T));
  const std::uint16_t probe = 1;
  const bool host_little = *reinterpret_cast<const unsigned char*>(&probe) == 1;
  if (host_little == big_endian)
    for (std::size_t i = 0; i < sizeof(T) / 2; ++i) std::swap(b[i], b[sizeof(T) - 1 - i]);
  out.append(reinterpret_cast<const char*>(b), sizeof(T));
}

}  // namespace mesh_test
