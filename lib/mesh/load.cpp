// File access and format dispatch.
#include <cctype>
#include <chrono>
#include <cstdio>
#include <memory>
#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#include "mesh/load.hpp"

namespace pm {

std::string read_file_bytes(const std::string& path) {
  std::unique_ptr<FILE, int (*)(FILE*)> file(std::fopen(path.c_str(), "rb"), std::fclose);
  if (!file) throw Error(ErrorCode::io, "cannot open the file", path);
  // One allocation of the file's size (when it has one), then whatever more there is.
  std::string bytes;
  struct stat st {};
  if (fstat(fileno(file.get()), &st) == 0 && S_ISREG(st.st_mode) && st.st_size > 0) {
    bytes.resize(static_cast<std::size_t>(st.st_size));
    bytes.resize(std::fread(bytes.data(), 1, bytes.size(), file.get()));
  }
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

// A regular file mapped read-only (no copy, no zero-filled buffer); empty `bytes` when mapping
// is not possible (then the caller reads the file).
class MappedFile {
 public:
  explicit MappedFile(const std::string& path) {
    const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd < 0) return;
    struct stat st {};
    if (fstat(fd, &st) == 0 && S_ISREG(st.st_mode) && st.st_size > 0) {
      void* p = mmap(nullptr, static_cast<std::size_t>(st.st_size), PROT_READ, MAP_PRIVATE | MAP_POPULATE, fd, 0);
      if (p != MAP_FAILED) {
        data_ = static_cast<const char*>(p);
        size_ = static_cast<std::size_t>(st.st_size);
        madvise(p, size_, MADV_SEQUENTIAL);
      }
    }
    ::close(fd);
  }
  MappedFile(const MappedFile&) = delete;
  MappedFile& operator=(const MappedFile&) = delete;
  ~MappedFile() { release(); }
  void release() {
    if (data_) munmap(const_cast<char*>(data_), size_);
    data_ = nullptr;
    size_ = 0;
  }
  std::string_view bytes() const { return {data_, size_}; }
  bool mapped() const { return data_ != nullptr; }

 private:
  const char* data_ = nullptr;
  std::size_t size_ = 0;
};

PolygonMesh read_welded_stl(std::string_view data, const LoadOptions& options) {
  PolygonMesh m = read_stl(data, options.keep_decimal_text);
  weld_vertices(m, options.weld_tolerance);
  return m;
}

// The raw mesh of an embedded format (what validation takes).
PolygonMesh read_polygons(std::string_view data, MeshFormat format, const LoadOptions& options) {
  switch (format) {
    case MeshFormat::off: return read_off(data, options.keep_decimal_text);
    case MeshFormat::obj: return read_obj(data, options.keep_decimal_text);
    case MeshFormat::ply: return read_ply(data, options.keep_decimal_text);
    case MeshFormat::stl: return read_welded_stl(data, options);
    case MeshFormat::pmi: break;
  }
  throw Error(ErrorCode::internal, "read_polygons: not an embedded format");
}

}  // namespace

std::vector<Surface> load_surfaces_from_bytes(std::string_view data, MeshFormat format, const LoadOptions& options) {
  if (format == MeshFormat::pmi) return surfaces_from_intrinsic(read_pmi(data), options);
  return surfaces_from_polygons(read_polygons(data, format, options), options);
}

std::vector<Surface> load_surfaces(const std::string& path, const LoadOptions& options) {
  auto t0 = std::chrono::steady_clock::now();
  auto stage = [&](std::string_view name) {
    const auto now = std::chrono::steady_clock::now();
    if (options.progress) options.progress(name, std::chrono::duration<double>(now - t0).count());
    t0 = now;
  };
  MappedFile mapped(path);
  std::string read;  // when the file cannot be mapped (empty, a pipe, ...)
  if (!mapped.mapped()) read = read_file_bytes(path);
  const std::string_view data = mapped.mapped() ? mapped.bytes() : std::string_view(read);
  const MeshFormat format = detect_format(path, data);
  std::vector<Surface> surfaces;
  if (format == MeshFormat::pmi) {
    IntrinsicMesh mesh = read_pmi(data);
    stage("read");
    surfaces = surfaces_from_intrinsic(mesh, options);
  } else {
    PolygonMesh mesh = read_polygons(data, format, options);
    mapped.release();  // the text is not needed by validation
    std::string().swap(read);
    stage("read");
    surfaces = surfaces_from_polygons(std::move(mesh), options);
  }
  stage("validate");
  for (std::size_t i = 0; i < surfaces.size(); ++i) surfaces[i].component = static_cast<int>(i);
  return surfaces;
}

std::vector<Error> validate_file(const std::string& path, const LoadOptions& options) {
  try {
    const std::string data = read_file_bytes(path);
    const MeshFormat format = detect_format(path, data);
    if (format == MeshFormat::pmi) return validate_all(read_pmi(data), options);
    LoadOptions with_text = options;  // messages quote coordinates as written
    with_text.keep_decimal_text = true;
    return validate_all(read_polygons(data, format, with_text), with_text);
  } catch (const Error& e) {
    return {e};
  }
}

}  // namespace pm
