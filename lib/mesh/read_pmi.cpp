// Reader of the intrinsic format .pmi (docs/intrinsic-format.md).
#include <climits>
#include <cmath>

#include "mesh/exact_geometry.hpp"
#include "mesh/load.hpp"
#include "mesh/text_scan.hpp"

namespace pm {

using mesh_detail::TextScanner;

IntrinsicMesh read_pmi(std::string_view data) {
  TextScanner in(data, '#');
  std::string_view t = in.token();
  if (t.empty()) throw Error(ErrorCode::empty_file, "the PMI file has no content");
  if (t != "PMI") in.bad(t, "the magic 'PMI'");
  t = in.token_on_line();
  if (t != "1") throw Error(ErrorCode::unsupported_format, "unsupported PMI version '" + std::string(t.substr(0, 20)) + "'", in.where());
  if (!in.at_line_end()) in.bad(in.token_on_line(), "end of the header line");
  std::int64_t counts[3];
  const char* names[3] = {"vertex count", "edge count", "face count"};
  for (int k = 0; k < 3; ++k) {
    t = in.token();
    if (t.empty()) throw Error(ErrorCode::truncated_file, std::string("file ends before the ") + names[k], in.where());
    if (!mesh_detail::parse_int(t, counts[k]) || counts[k] < 0) in.bad(t, std::string("a ") + names[k]);
  }
  const std::int64_t V = counts[0], E = counts[1], F = counts[2];
  if (!in.at_line_end()) in.bad(in.token_on_line(), "end of the counts line");
  // An edge line has 4 tokens, a face line 4 tokens.
  const std::uint64_t tokens = mesh_detail::max_tokens(in.remaining());
  mesh_detail::check_count(4 * (static_cast<unsigned __int128>(E) + static_cast<unsigned __int128>(F)), tokens,
                           std::to_string(E) + " edges and " + std::to_string(F) + " faces");
  if (V > INT_MAX) throw Error(ErrorCode::count_too_large, "more than 2^31-1 vertices", "header");

  IntrinsicMesh m;
  m.num_vertices = V;
  m.edges.resize(E);
  for (std::int64_t e = 0; e < E; ++e) {
    auto next = [&] {
      std::string_view s = in.token_on_line();
      if (s.empty()) {
        if (in.at_end()) throw Error(ErrorCode::truncated_file, "file ends in edge " + std::to_string(e) + " of " + std::to_string(E), "edge " + std::to_string(e));
        throw Error(ErrorCode::bad_token, "edge line " + std::to_string(e) + " is incomplete (e <tail> <head> L=...|L2=...)", in.where());
      }
      return s;
    };
    t = in.token();
    if (t.empty()) throw Error(ErrorCode::truncated_file, "file ends in edge " + std::to_string(e) + " of " + std::to_string(E), "edge " + std::to_string(e));
    if (t != "e") in.bad(t, "'e' starting edge line " + std::to_string(e));
    IntrinsicEdge& edge = m.edges[e];
    t = next();
    if (!mesh_detail::parse_int(t, edge.tail)) in.bad(t, "the tail vertex of edge " + std::to_string(e));
    t = next();
    if (!mesh_detail::parse_int(t, edge.head)) in.bad(t, "the head vertex of edge " + std::to_string(e));
    t = next();
    if (t.substr(0, 2) == "L=") {
      std::string_view value = t.substr(2);
      double l;
      if (!mesh_detail::parse_double(value, l)) in.bad(t, "L=<decimal length> in edge " + std::to_string(e));
      if (!(l > 0) || !std::isfinite(l))
        throw Error(ErrorCode::invalid_length, "length " + std::string(value.substr(0, 40)) + " is not positive and finite", "edge " + std::to_string(e));
      edge.sq_length = l * l;
      edge.sq_length_text = "L:" + std::string(value);
    } else if (t.substr(0, 3) == "L2=") {
      std::string_view value = t.substr(3);
      if (!mesh_detail::parse_exact_number(value, edge.sq_length)) in.bad(t, "L2=<decimal or p/q> in edge " + std::to_string(e));
      edge.sq_length_text = std::string(value);
    } else {
      in.bad(t, "L=<length> or L2=<squared length> in edge " + std::to_string(e));
    }
    if (!in.at_line_end()) in.bad(in.token_on_line(), "end of edge line " + std::to_string(e));
  }
  m.faces.resize(F);
  for (std::int64_t f = 0; f < F; ++f) {
    t = in.token();
    if (t.empty()) throw Error(ErrorCode::truncated_file, "file ends in face " + std::to_string(f) + " of " + std::to_string(F), "face " + std::to_string(f));
    if (t != "f") in.bad(t, "'f' starting face line " + std::to_string(f));
    for (int k = 0; k < 3; ++k) {
      t = in.token_on_line();
      if (t.empty()) {
        if (in.at_end()) throw Error(ErrorCode::truncated_file, "file ends in face " + std::to_string(f) + " of " + std::to_string(F), "face " + std::to_string(f));
        throw Error(ErrorCode::bad_token, "face line " + std::to_string(f) + " needs three signed edge refs", in.where());
      }
      if (t[0] != '+' && t[0] != '-') in.bad(t, "a signed edge ref (+k or -k; the sign is mandatory) in face " + std::to_string(f));
      std::int64_t k_abs;
      std::string_view digits = t.substr(1);
      if (digits.empty() || digits[0] == '+' || digits[0] == '-' || !mesh_detail::parse_int(digits, k_abs))
        in.bad(t, "a signed edge ref in face " + std::to_string(f));
      m.faces[f][k] = EdgeRef{k_abs, t[0] == '-'};
    }
    if (!in.at_line_end()) in.bad(in.token_on_line(), "end of face line " + std::to_string(f));
  }
  t = in.token();
  if (!t.empty()) in.bad(t, "end of file after " + std::to_string(F) + " faces");
  return m;
}

}  // namespace pm
