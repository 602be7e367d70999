#include "core/error.hpp"

namespace pm {

const char* error_code_name(ErrorCode code) {
  switch (code) {
    case ErrorCode::internal: return "internal";
    case ErrorCode::usage: return "usage";
    case ErrorCode::io: return "io";
    case ErrorCode::unsupported_format: return "unsupported_format";
    case ErrorCode::empty_file: return "empty_file";
    case ErrorCode::truncated_file: return "truncated_file";
    case ErrorCode::bad_token: return "bad_token";
    case ErrorCode::index_out_of_range: return "index_out_of_range";
    case ErrorCode::non_triangular_face: return "non_triangular_face";
    case ErrorCode::repeated_index: return "repeated_index";
    case ErrorCode::duplicate_face: return "duplicate_face";
    case ErrorCode::non_finite_coordinate: return "non_finite_coordinate";
    case ErrorCode::degenerate_face: return "degenerate_face";
    case ErrorCode::non_manifold_edge: return "non_manifold_edge";
    case ErrorCode::non_manifold_vertex: return "non_manifold_vertex";
    case ErrorCode::non_orientable: return "non_orientable";
    case ErrorCode::count_too_large: return "count_too_large";
    case ErrorCode::invalid_length: return "invalid_length";
    case ErrorCode::bad_cycles: return "bad_cycles";
    case ErrorCode::not_rational: return "not_rational";
    case ErrorCode::boundary_not_simple: return "boundary_not_simple";
    case ErrorCode::open_surface: return "open_surface";
    case ErrorCode::numerical_failure: return "numerical_failure";
    case ErrorCode::unsupported_precision: return "unsupported_precision";
  }
  return "unknown";
}

static std::string element_text(const std::string& kind, const std::vector<std::int64_t>& ix) {
  if (kind == "edge" && ix.size() == 2) return "edge (" + std::to_string(ix[0]) + ", " + std::to_string(ix[1]) + ")";
  std::string s(kind);
  for (auto i : ix) s.append(1, ' ').append(std::to_string(i));
  return s;
}

ErrorElement::ErrorElement(std::string k, std::vector<std::int64_t> ix, std::string text)
    : std::string(std::move(text)), kind(std::move(k)), indices(std::move(ix)) {}

ErrorElement ErrorElement::with_indices(std::vector<std::int64_t> ix) const {
  std::string text = element_text(kind, ix);
  return ErrorElement(kind, std::move(ix), std::move(text));
}

ErrorElement ErrorElement::face(std::int64_t f) { return ErrorElement("face", {}, "").with_indices({f}); }
ErrorElement ErrorElement::vertex(std::int64_t v) { return ErrorElement("vertex", {}, "").with_indices({v}); }
ErrorElement ErrorElement::edge(std::int64_t u, std::int64_t v) { return ErrorElement("edge", {}, "").with_indices({u, v}); }
ErrorElement ErrorElement::line(std::int64_t n) { return ErrorElement("line", {}, "").with_indices({n}); }
ErrorElement ErrorElement::component(std::int64_t c) { return ErrorElement("component", {}, "").with_indices({c}); }
ErrorElement ErrorElement::cycle(std::int64_t i) { return ErrorElement("cycle", {}, "").with_indices({i}); }

static std::string compose(ErrorCode code, const std::string& message, const std::string& element) {
  std::string s = std::string(error_code_name(code)) + ": " + message;
  if (!element.empty()) s += " [" + element + "]";
  return s;
}

Error::Error(ErrorCode code, std::string message, ErrorElement element)
    : std::runtime_error(compose(code, message, element)),
      code_(code),
      message_(std::move(message)),
      element_(std::move(element)) {}

}  // namespace pm
