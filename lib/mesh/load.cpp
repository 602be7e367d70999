// File access and format dispatch.
#include <cctype>
#include <cstdio>
#include <memory>

#include "mesh/load.hpp"

namespace pm {

std::string read_file_bytes(const std::string& path) {
  std::unique_ptr<FILE, int (*)(FILE*)> file(std::fopen(path.c_str(), "rb"), std::fclose);
  if (!file) throw Error(ErrorCode::io, "cannot open the file", path);
  std::string bytes;
  char buffer[1 << 16];
  std::size_t n;
  while ((n = std::fread(buffer, 1, sizeof buffer, file.get())) > 0) bytes.append(buffer, n);
  if (std::ferror(file.get())) throw Error(ErrorCode::io, "cannot read the file", path);
  return bytes;
}

MeshFormat detect_format(const std::string& path, std::string_view data) {
  std::string ext;
  const std::size_t dot = path.rfind('.');
  if (dot != std::string::npos && path.find('/', dot) == std::string::npos)
    for (char c : path.substr(dot + 1)) ext += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (ext == "off") return MeshFormat::off;
  if (ext == "obj") return MeshFormat::obj;
  if (ext == "ply") return MeshFormat::ply;
  if (ext == "pmi") return MeshFormat::pmi;
  if (ext == "stl") return MeshFormat::stl;
  if (data.substr(0, 4) == "ply\n" || data.substr(0, 5) == "ply\r\n") return MeshFormat::ply;
  if (data.substr(0, 3) == "PMI") return MeshFormat::pmi;
  if (data.substr(0, 3) == "OFF") return MeshFormat::off;
  if (data.substr(0, 5) == "solid") return MeshFormat::stl;
  if (data.size() >= 134) {
    const auto* b = reinterpret_cast<const unsigned char*>(data.data() + 80);
    const std::uint64_t n = b[0] | b[1] << 8 | b[2] << 16 | static_cast<std::uint64_t>(b[3]) << 24;
    if (data.size() - 84 == 50 * n) return MeshFormat::stl;
  }
  throw Error(ErrorCode::unsupported_format, "unknown mesh format (extensions: .off .obj .ply .pmi .stl)", path);
}

namespace {
PolygonMesh read_welded_stl(std::string_view data, const LoadOptions& options) {
  PolygonMesh m = read_stl(data);
  weld_vertices(m, options.weld_tolerance);
  return m;
}
}  // namespace

std::vector<Surface> load_surfaces_from_bytes(std::string_view data, MeshFormat format, const LoadOptions& options) {
  switch (format) {
    case MeshFormat::off: return surfaces_from_polygons(read_off(data), options);
    case MeshFormat::obj: return surfaces_from_polygons(read_obj(data), options);
    case MeshFormat::ply: return surfaces_from_polygons(read_ply(data), options);
    case MeshFormat::pmi: return surfaces_from_intrinsic(read_pmi(data), options);
    case MeshFormat::stl: return surfaces_from_polygons(read_welded_stl(data, options), options);
  }
  throw Error(ErrorCode::internal, "unhandled mesh format");
}

std::vector<Surface> load_surfaces(const std::string& path, const LoadOptions& options) {
  const std::string data = read_file_bytes(path);
  return load_surfaces_from_bytes(data, detect_format(path, data), options);
}

std::vector<Error> validate_file(const std::string& path, const LoadOptions& options) {
  try {
    const std::string data = read_file_bytes(path);
    switch (detect_format(path, data)) {
      case MeshFormat::off: return validate_all(read_off(data), options);
      case MeshFormat::obj: return validate_all(read_obj(data), options);
      case MeshFormat::ply: return validate_all(read_ply(data), options);
      case MeshFormat::pmi: return validate_all(read_pmi(data), options);
      case MeshFormat::stl: return validate_all(read_welded_stl(data, options), options);
    }
  } catch (const Error& e) {
    return {e};
  }
  return {};
}

}  // namespace pm
