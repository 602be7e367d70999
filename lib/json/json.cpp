// The JSON edge: builds nlohmann::ordered_json from the typed results (members in the schema's
// order) and prints it in the project's layout; reads documents with a SAX handler that keeps the
// source text of every non-integer number.
#include "json/json.hpp"

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "core/error.hpp"

namespace pm {

namespace {

using Json = nlohmann::ordered_json;

// ---- writing ----------------------------------------------------------------------------------

std::string scalar_text(const Json& v) { return v.dump(-1, ' ', false, Json::error_handler_t::replace); }

/// Pretty layout: `indent` spaces per level, one member / element per line, except that an
/// array holding only scalars is written on one line as [a, b, c] (matrices print one row per
/// line); empty containers as [] / {}; no trailing newline.
void write(std::string& out, const Json& v, int level, int indent = 2) {
  auto newline = [&](int lvl) {
    out += '\n';
    out.append(static_cast<std::size_t>(indent) * static_cast<std::size_t>(lvl), ' ');
  };
  if (v.is_array()) {
    if (v.empty()) {
      out += "[]";
      return;
    }
    bool flat = true;
    for (const auto& item : v) flat = flat && !item.is_array() && !item.is_object();
    out += '[';
    bool first = true;
    for (const auto& item : v) {
      if (!first) out += flat ? ", " : ",";
      first = false;
      if (!flat) newline(level + 1);
      write(out, item, level + 1, indent);
    }
    if (!flat) newline(level);
    out += ']';
  } else if (v.is_object()) {
    if (v.empty()) {
      out += "{}";
      return;
    }
    out += '{';
    bool first = true;
    for (const auto& [key, value] : v.items()) {
      if (!first) out += ',';
      first = false;
      newline(level + 1);
      out += scalar_text(Json(key));
      out += ": ";
      write(out, value, level + 1, indent);
    }
    newline(level);
    out += '}';
  } else {
    out += scalar_text(v);
  }
}

std::string print(const Json& v) {
  std::string out;
  write(out, v, 0);
  return out;
}

Json int_rows(const Eigen::Matrix<std::int64_t, Eigen::Dynamic, Eigen::Dynamic>& m) {
  Json rows = Json::array();
  for (Eigen::Index i = 0; i < m.rows(); ++i) {
    Json row = Json::array();
    for (Eigen::Index k = 0; k < m.cols(); ++k) row.push_back(m(i, k));
    rows.push_back(std::move(row));
  }
  return rows;
}

Json text_rows(const std::vector<std::vector<std::string>>& m) {
  Json rows = Json::array();
  for (const auto& r : m) rows.push_back(Json(r));
  return rows;
}

/// {"re", "im"} of decimal text (a DecimalMatrix or a PeriodMatrixText).
template <class Text>
Json re_im(const Text& d) {
  Json j = Json::object();
  j["re"] = text_rows(d.re);
  j["im"] = text_rows(d.im);
  return j;
}

/// Torsion coefficients are printed as bare JSON integers (invariant factors of a surface's
/// homology: 2 at most).
Json torsion_json(const std::array<std::vector<std::string>, 3>& torsion) {
  Json t = Json::array();
  for (const auto& tk : torsion) {
    Json a = Json::array();
    for (const auto& d : tk) a.push_back(std::stoull(d));
    t.push_back(std::move(a));
  }
  return t;
}

void put_counts(Json& j, const Topology& t) {
  j["index"] = t.component;
  j["vertices"] = t.vertices;
  j["edges"] = t.edges;
  j["faces"] = t.faces;
  j["euler_characteristic"] = t.euler_characteristic;
  j["orientable"] = t.orientable;
  if (t.orientable) {
    j["genus"] = t.genus;
  } else {
    j["genus"] = nullptr;
    j["nonorientable_genus"] = t.nonorientable_genus;
  }
  j["boundary_loops"] = t.boundary_loops;
  j["boundary"] = Json(t.boundary);
  j["betti"] = Json(t.betti);
  j["torsion"] = torsion_json(t.torsion);
}

/// Cycles as vertex lists; on a double, [vertex, sheet] pairs.
Json cycles_json(const Topology& t) {
  Json all = Json::array();
  for (std::size_t i = 0; i < t.cycles.size(); ++i) {
    Json a = Json::array();
    for (std::size_t k = 0; k < t.cycles[i].size(); ++k) {
      if (t.cycle_sheets.empty()) a.push_back(t.cycles[i][k]);
      else a.push_back(Json::array({t.cycles[i][k], t.cycle_sheets[i][k]}));
    }
    all.push_back(std::move(a));
  }
  return all;
}

Json topology_object(const Topology& t) {
  Json j = Json::object();
  put_counts(j, t);
  j["cycles"] = cycles_json(t);
  j["intersection_matrix"] = int_rows(t.intersection_matrix);
  j["notes"] = Json(t.notes);
  return j;
}

Json diagnostics_json(const MethodDiagnostics& d) {
  Json j = Json::object();
  if (!d.present) return j;
  const auto& x = d.text;
  j["symmetry_defect"] = x.symmetry_defect;
  j["lambda_min_im"] = x.lambda_min_im;
  j["im_eigenvalues"] = Json(x.im_eigenvalues);
  j["energy_identity_defect"] = x.energy_identity_defect;
  j["covariance_defect"] = x.covariance_defect;
  j["bounds_lower_margin"] = x.bounds_lower_margin;
  j["bounds_upper_margin"] = x.bounds_upper_margin;
  j["s_squared_plus_identity"] = x.s_squared_plus_identity;
  j["wedge_minus_j"] = x.wedge_minus_j;
  j["max_harmonic_residual"] = x.max_harmonic_residual;
  j["negative_weights"] = d.negative_weights;
  j["laplacian_condition_estimate"] = x.laplacian_condition_estimate;
  return j;
}

Json methods_json(const Analysis& a, bool with_diagnostics) {
  Json methods = Json::object();
  for (const MethodPeriods& m : a.methods) {
    Json mj = Json::object();
    mj["period_matrix"] = re_im(m.decimal);
    if (with_diagnostics) mj["diagnostics"] = diagnostics_json(m.diagnostics);
    methods[method_name(m.method)] = std::move(mj);
  }
  return methods;
}

Json error_estimate_json(const ErrorEstimateSummary& e) {
  Json j = Json::object();
  j["h_error"] = e.h_error_text;
  j["omega_error"] = e.omega_error_text;
  j["correct_digits"] = e.correct_digits;
  j["residual_term"] = e.residual_term_text;
  j["rounding_term"] = e.rounding_term_text;
  j["extraction_rounding"] = e.extraction_rounding_text;
  j["lambda2_estimate"] = e.lambda2_estimate_text;
  j["how"] = e.how;
  return j;
}

Json verify_json(const Verification& v) {
  Json j = Json::object();
  j["bits"] = v.bits;
  j["solver"] = v.solver;
  Json digits = Json::object();
  for (const auto& [name, d] : v.agreeing_digits) digits[name] = agreeing_digits_text(d);
  j["agreeing_digits"] = std::move(digits);
  j["min_agreeing_digits"] = agreeing_digits_text(v.min_agreeing_digits);
  j["statement"] = v.statement;
  j["seconds"] = to_decimal(v.seconds, 3);
  return j;
}

Json certify_json(const Certificate& c) {
  Json j = Json::object();
  Json diag = Json::array();
  for (const auto& [lower, upper] : c.im_diagonal) {
    Json o = Json::object();
    o["lower"] = lower;
    o["upper"] = upper;
    diag.push_back(std::move(o));
  }
  j["im_diagonal"] = std::move(diag);
  j["bits"] = c.bits;
  j["statement"] = c.statement;
  j["seconds"] = to_decimal(c.seconds, 3);
  return j;
}

Json exact_json(const ExactPeriods& e) {
  Json j = Json::object();
  j["H"] = text_rows(e.H);
  j["W"] = text_rows(e.W);
  j["S"] = text_rows(e.S);
  j["W_equals_J"] = e.W_equals_J;
  j["evaluation_bits"] = e.evaluation_bits;
  if (e.has_tau) {
    Json t = Json::object();
    t["text"] = e.tau_text;
    t["re"] = e.tau_re;
    t["im"] = e.tau_im;
    j["tau"] = std::move(t);
  }
  j["factor_nonzeros"] = e.factor_nonzeros;
  j["max_entry_bits"] = e.max_entry_bits;
  return j;
}

std::string seconds_text(double s) { return to_decimal(s, 3); }

/// timings.stages: every stage's own seconds in pipeline order ("read", "validate", "homology",
/// "basis", "geometry", "factor", "solves", "condition", "periods", ...), then load_s (reading and
/// validation of the file), analyze_s and wall_s = load_s + analyze_s.
void put_stage_timings(Json& timing, const Timings& t) {
  Json stages = Json::object();
  for (const StageTime& st : t.stages) stages[st.name] = seconds_text(st.seconds);
  timing["stages"] = std::move(stages);
  timing["load_s"] = seconds_text(t.load_s);
  timing["analyze_s"] = seconds_text(t.analyze_s);
  timing["wall_s"] = seconds_text(t.load_s + t.analyze_s);
}

/// The numeric members of a component at a floating precision.
void put_numeric(Json& j, const Analysis& a) {
  j["period_matrix"] = re_im(a.omega_decimal(a.default_method));
  j["methods"] = methods_json(a, true);
  Json bounds = Json::object();
  bounds["im_lower"] = text_rows(a.bounds.im_lower_text);
  bounds["im_upper"] = text_rows(a.bounds.im_upper_text);
  bounds["width"] = a.bounds.width_text;
  bounds["statement"] = "H_bb^-1 <= Im Omega_poly <= H_aa - H_ab H_bb^-1 H_ba (Loewner order)";
  j["bounds"] = std::move(bounds);
  Json solve = Json::object();
  solve["method"] = a.solver.method;
  solve["iterations"] = a.solver.iterations;
  solve["relative_residual"] = to_decimal(a.solver.relative_residual, 3);
  solve["converged"] = a.solver.converged;
  if (!a.solver.note.empty()) solve["note"] = a.solver.note;
  solve["threads"] = a.threads;            // the library's own loops (fixed-order reductions)
  solve["blas_threads"] = a.blas_threads;  // CHOLMOD's BLAS: its count changes the last bits
  solve["deterministic"] = a.deterministic;
  j["solver"] = std::move(solve);
  Json disc = Json::object();
  disc["negative_weights_input"] = a.negative_weights_input;
  disc["intrinsic_delaunay"] = a.intrinsic_delaunay;
  disc["flips"] = a.flips;
  disc["star_wedge_defect"] = a.star_wedge_defect_text;
  j["discretisation"] = std::move(disc);
  if (a.error_estimate) j["error_estimate"] = error_estimate_json(*a.error_estimate);
  if (a.verification) j["verify"] = verify_json(*a.verification);
  if (a.certificate) j["certify"] = certify_json(*a.certificate);
  Json timing = Json::object();
  timing["topology_s"] = seconds_text(a.timings.topology_s);
  timing["geometry_s"] = seconds_text(a.timings.geometry_s);
  timing["harmonic_s"] = seconds_text(a.timings.harmonic_s);
  timing["periods_s"] = seconds_text(a.timings.periods_s);
  timing["total_s"] = seconds_text(a.timings.total_s);
  put_stage_timings(timing, a.timings);
  j["timings"] = std::move(timing);
}

Json analysis_object(const Analysis& a) {
  if (!a.orientable)
    throw Error(ErrorCode::non_orientable,
                "a non-orientable surface is not a Riemann surface and has no period matrix "
                "(`periodmatrix topology` reports its homology)",
                ErrorElement::component(a.component));
  Json j = Json::object();
  put_counts(j, a);
  if (a.double_genus >= 0) j["double_genus"] = a.double_genus;
  j["precision"] = a.precision_name;
  const bool genus0 = a.methods.empty() || a.methods.front().omega.rows() == 0;
  if (genus0) {
    j["cycles"] = Json::array();
    j["intersection_matrix"] = Json::array();
    j["period_matrix"] = re_im(DecimalMatrix{});
    j["methods"] = methods_json(a, true);
    j["notes"] = Json(a.notes);
    return j;
  }
  if (a.double_genus >= 0) {
    j["real_structure_K"] = int_rows(a.real_structure_K);
    j["real_structure_K_rank_mod2"] = a.real_structure_K_rank_mod2;
  }
  j["cycles"] = cycles_json(a);
  j["intersection_matrix"] = int_rows(a.intersection_matrix);
  if (a.exact) {
    j["exact"] = exact_json(*a.exact);
    j["period_matrix"] = re_im(a.omega_decimal(a.default_method));
    j["methods"] = methods_json(a, false);
    Json timing = Json::object();
    timing["topology_s"] = seconds_text(a.timings.topology_s);
    put_stage_timings(timing, a.timings);
    j["timings"] = std::move(timing);
  } else {
    put_numeric(j, a);
  }
  if (a.double_genus >= 0) j["max_abs_re_minus_half_K"] = to_decimal(a.max_abs_re_minus_half_K, 3);
  j["notes"] = Json(a.notes);
  return j;
}

Json document(const std::string& input, Json components) {
  Json doc = Json::object();
  doc["schema"] = kSchemaVersion;
  doc["input"] = input;
  doc["components"] = std::move(components);
  return doc;
}

// ---- reading ----------------------------------------------------------------------------------

/// Builds an ordered_json; non-integer numbers (and integers beyond 64 bits) are stored as their
/// source text, so no digit is lost through a double. Rejects duplicate keys and deep nesting.
class TextKeepingSax {
 public:
  TextKeepingSax(Json& root, const std::string& text, const JsonLimits& limits)
      : root_(root), text_(text), limits_(limits) {}

  bool null() { return put(Json(nullptr)); }
  bool boolean(bool b) { return put(Json(b)); }
  bool number_integer(Json::number_integer_t v) { return put(Json(v)); }
  bool number_unsigned(Json::number_unsigned_t v) { return put(Json(v)); }
  bool number_float(Json::number_float_t, const std::string& s) { return put(Json(s)); }
  bool string(std::string& s) { return put(Json(s)); }
  bool binary(Json::binary_t&) { return false; }
  bool start_object(std::size_t) { return open(Json::object()); }
  bool key(std::string& k) {
    Json& obj = *stack_.back();
    if (obj.contains(k)) fail("JSON: duplicate key \"" + k + "\"");
    key_ = k;
    return true;
  }
  bool end_object() { return close(); }
  bool start_array(std::size_t) { return open(Json::array()); }
  bool end_array() { return close(); }
  bool parse_error(std::size_t position, const std::string&, const nlohmann::detail::exception& ex) {
    position_ = position;
    std::string what = ex.what();
    auto colon = what.rfind(": ");
    fail("JSON: " + (colon == std::string::npos ? what : what.substr(colon + 2)));
    return false;
  }
  void set_position(std::size_t p) { position_ = p; }

 private:
  [[noreturn]] void fail(const std::string& message) const {
    // 1-based line and column (columns count bytes) of the byte where parsing stopped.
    std::size_t line = 1, col = 1, end = std::min(position_ > 0 ? position_ - 1 : 0, text_.size());
    for (std::size_t i = 0; i < end; ++i) {
      if (text_[i] == '\n') {
        ++line;
        col = 1;
      } else {
        ++col;
      }
    }
    throw Error(ErrorCode::bad_token, message, "line " + std::to_string(line) + " col " + std::to_string(col));
  }
  bool put(Json v) {
    if (stack_.empty()) {
      root_ = std::move(v);
      return true;
    }
    Json& top = *stack_.back();
    if (top.is_array()) top.push_back(std::move(v));
    else top[key_] = std::move(v);
    return true;
  }
  bool open(Json v) {
    if (static_cast<int>(stack_.size()) >= limits_.max_depth)
      fail("JSON: nesting deeper than " + std::to_string(limits_.max_depth));
    Json* slot;
    if (stack_.empty()) {
      root_ = std::move(v);
      slot = &root_;
    } else if (stack_.back()->is_array()) {
      stack_.back()->push_back(std::move(v));
      slot = &stack_.back()->back();
    } else {
      Json& parent = *stack_.back();
      parent[key_] = std::move(v);
      slot = &parent[key_];
    }
    stack_.push_back(slot);
    return true;
  }
  bool close() {
    stack_.pop_back();
    return true;
  }

  Json& root_;
  const std::string& text_;
  const JsonLimits& limits_;
  std::vector<Json*> stack_;
  std::string key_;
  std::size_t position_ = 0;
};

Json parse_text(const std::string& text, const JsonLimits& limits) {
  if (text.size() > limits.max_bytes)
    throw Error(ErrorCode::bad_token,
                "JSON: input of " + std::to_string(text.size()) + " bytes exceeds the limit of " +
                    std::to_string(limits.max_bytes));
  Json root;
  TextKeepingSax sax(root, text, limits);
  Json::sax_parse(text, &sax, nlohmann::detail::input_format_t::json, true);
  return root;
}

std::string read_text_file(const std::string& path, const JsonLimits& limits) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(ErrorCode::io, "cannot open the JSON file", path);
  in.seekg(0, std::ios::end);
  std::streamoff size = in.tellg();
  if (size < 0) throw Error(ErrorCode::io, "cannot read the JSON file", path);
  if (static_cast<unsigned long long>(size) > limits.max_bytes)
    throw Error(ErrorCode::bad_token,
                "JSON: file of " + std::to_string(size) + " bytes exceeds the limit of " +
                    std::to_string(limits.max_bytes),
                path);
  in.seekg(0, std::ios::beg);
  std::ostringstream buffer;
  buffer << in.rdbuf();
  if (!in && !in.eof()) throw Error(ErrorCode::io, "cannot read the JSON file", path);
  return buffer.str();
}

Json parse_file(const std::string& path, const JsonLimits& limits) {
  std::string text = read_text_file(path, limits);
  try {
    return parse_text(text, limits);
  } catch (const Error& e) {
    throw Error(e.code(), e.message(), path + " " + e.element());  // "<path> line L col C"
  }
}

const Json* member(const Json& o, const char* key) {
  if (!o.is_object()) return nullptr;
  auto it = o.find(key);
  return it == o.end() ? nullptr : &*it;
}

std::string number_or_string(const Json& v, const std::string& path) {
  if (v.is_string()) return v.get<std::string>();
  if (v.is_number_integer()) return v.dump();
  throw Error(ErrorCode::bad_token, "expected a decimal string or number", path);
}

std::vector<std::vector<std::string>> read_square(const Json& v, const std::string& path) {
  if (!v.is_array()) throw Error(ErrorCode::bad_token, "expected an array of rows", path);
  const std::size_t g = v.size();
  if (g == 0 || g > 64) throw Error(ErrorCode::bad_token, "a period matrix must have 1..64 rows", path);
  std::vector<std::vector<std::string>> out;
  for (std::size_t i = 0; i < g; ++i) {
    std::string rp = path + "[" + std::to_string(i) + "]";
    if (!v[i].is_array()) throw Error(ErrorCode::bad_token, "expected a row array", rp);
    const Json& row = v[i];
    if (row.size() != g) throw Error(ErrorCode::bad_token, "the matrix is not square", rp);
    std::vector<std::string> r;
    for (std::size_t k = 0; k < g; ++k) r.push_back(number_or_string(row[k], rp + "[" + std::to_string(k) + "]"));
    out.push_back(std::move(r));
  }
  return out;
}

PeriodMatrixText read_re_im(const Json& pm, const std::string& path) {
  if (!pm.is_object()) throw Error(ErrorCode::bad_token, "expected an object {re, im}", path);
  const Json* re = member(pm, "re");
  const Json* im = member(pm, "im");
  if (!re || !im) throw Error(ErrorCode::bad_token, "missing \"re\" or \"im\"", path);
  PeriodMatrixText t;
  t.re = read_square(*re, path + ".re");
  t.im = read_square(*im, path + ".im");
  if (t.re.size() != t.im.size()) throw Error(ErrorCode::bad_token, "\"re\" and \"im\" have different sizes", path);
  return t;
}

PeriodMatrixText period_matrix_of(const Json& doc, int component) {
  if (!doc.is_object()) throw Error(ErrorCode::bad_token, "expected a JSON object", "$");
  if (const Json* pm = member(doc, "period_matrix")) {
    if (component != 0)
      throw Error(ErrorCode::usage, "the document holds a single period matrix", ErrorElement::component(component));
    return read_re_im(*pm, "$.period_matrix");
  }
  if (const Json* comps = member(doc, "components")) {
    if (!comps->is_array()) throw Error(ErrorCode::bad_token, "\"components\" must be an array", "$.components");
    if (component < 0 || static_cast<std::size_t>(component) >= comps->size())
      throw Error(ErrorCode::usage, "component out of range (the document has " + std::to_string(comps->size()) + ")",
                  ErrorElement::component(component));
    std::string path = "$.components[" + std::to_string(component) + "]";
    const Json* pm = member((*comps)[component], "period_matrix");
    if (!pm) throw Error(ErrorCode::bad_token, "missing \"period_matrix\"", path);
    return read_re_im(*pm, path + ".period_matrix");
  }
  if (member(doc, "re") && member(doc, "im")) {
    if (component != 0)
      throw Error(ErrorCode::usage, "the document holds a single period matrix", ErrorElement::component(component));
    return read_re_im(doc, "$");
  }
  throw Error(ErrorCode::bad_token, "no \"period_matrix\", \"components\" or {\"re\", \"im\"} in the document", "$");
}

}  // namespace

std::string to_json(const Analysis& analysis) { return print(analysis_object(analysis)); }

std::string to_json(const std::vector<Analysis>& analyses, const std::string& input) {
  Json comps = Json::array();
  for (const Analysis& a : analyses) comps.push_back(analysis_object(a));
  return print(document(input, std::move(comps)));
}

std::string to_json(const Topology& topology) { return print(topology_object(topology)); }

std::string to_json(const std::vector<Topology>& topologies, const std::string& input) {
  Json comps = Json::array();
  for (const Topology& t : topologies) comps.push_back(topology_object(t));
  return print(document(input, std::move(comps)));
}

template <class T>
std::string to_json(const CompareResult<T>& r, int digits) {
  Json out = Json::object();
  out["equivalent"] = r.equivalent;
  out["mirror"] = r.mirror;
  Json rows = Json::array();
  for (Eigen::Index i = 0; i < r.transform.rows(); ++i) {
    Json row = Json::array();
    for (Eigen::Index k = 0; k < r.transform.cols(); ++k) row.push_back(static_cast<long long>(r.transform(i, k)));
    rows.push_back(std::move(row));
  }
  out["transform"] = std::move(rows);
  out["distance"] = to_decimal(r.distance, digits);
  out["distance_is_lower_bound"] = r.distance_is_lower_bound;
  out["direct_distance"] = to_decimal(r.direct_distance, digits);
  out["direct_distance_is_lower_bound"] = r.direct_lower_bound;
  out["mirror_distance"] = to_decimal(r.mirror_distance, digits);
  out["mirror_distance_is_lower_bound"] = r.mirror_lower_bound;
  out["genus"] = r.genus;
  out["scalar"] = ScalarTraits<T>::name();
  out["precision_bits"] = ScalarTraits<T>::bits();
  if (r.has_j) {
    auto pair = [&](const ComplexScalar<T>& z) { return Json::array({to_decimal(z.re, digits), to_decimal(z.im, digits)}); };
    out["j1"] = pair(r.j1);
    out["j2"] = pair(r.j2);
    out["j_difference"] = to_decimal(r.j_difference, digits);
    out["mirror_j_difference"] = to_decimal(r.mirror_j_difference, digits);
  }
  return print(out);
}

namespace {

Json mpfr_re_im(const ComplexMatrix<Mpfr>& m, int digits) {
  auto part = [&](const RealMatrix<Mpfr>& x) {
    Json rows = Json::array();
    for (int i = 0; i < x.rows(); ++i) {
      Json row = Json::array();
      for (int k = 0; k < x.cols(); ++k) row.push_back(to_decimal(x(i, k), digits));
      rows.push_back(std::move(row));
    }
    return rows;
  };
  Json o = Json::object();
  o["re"] = part(m.re);
  o["im"] = part(m.im);
  return o;
}

Json order_json(double p) {
  if (!std::isfinite(p)) return Json(nullptr);
  return Json(std::round(p * 1000) / 1000);
}

}  // namespace

std::string to_json(const ExtrapolationResult<Mpfr>& r, const std::string& precision, int digits) {
  Json doc = Json::object();
  doc["schema"] = kSchemaVersion;
  doc["kind"] = "extrapolation";
  doc["precision"] = precision;
  doc["period_matrix"] = mpfr_re_im(r.omega, digits);
  doc["error_estimate"] = to_decimal(r.error_estimate, 6);
  Json orders = Json::array();
  for (double p : r.orders) orders.push_back(order_json(p));
  doc["orders"] = std::move(orders);
  doc["orders_estimated"] = r.orders_estimated;
  Json observed = Json::array();
  for (const auto& col : r.observed_orders) {
    Json c = Json::array();
    for (double p : col) c.push_back(order_json(p));
    observed.push_back(std::move(c));
  }
  doc["observed_orders"] = std::move(observed);
  doc["reliable"] = r.reliable;
  doc["warnings"] = Json(r.warnings);
  doc["notes"] = Json(r.notes);
  doc["weight_sum"] = to_decimal(r.weight_sum, 6);
  Json levels = Json::array();
  for (const auto& L : r.levels) {
    Json o = Json::object();
    o["input"] = L.input;
    o["faces"] = L.faces;
    o["period_matrix"] = mpfr_re_im(L.omega, digits);
    Json t = Json::array();
    for (Eigen::Index i = 0; i < L.transform.rows(); ++i) {
      Json row = Json::array();
      for (Eigen::Index k = 0; k < L.transform.cols(); ++k) row.push_back(static_cast<long long>(L.transform(i, k)));
      t.push_back(std::move(row));
    }
    o["transform"] = std::move(t);
    o["transform_from"] = L.transform_from_compare ? "compare" : "identity";
    o["distance_to_finer"] = to_decimal(L.distance_to_finer, 6);
    levels.push_back(std::move(o));
  }
  doc["levels"] = std::move(levels);
  return print(doc);
}

PeriodMatrixText read_period_matrix_json(const std::string& text, int component, const JsonLimits& limits) {
  return period_matrix_of(parse_text(text, limits), component);
}

PeriodMatrixText read_period_matrix_file(const std::string& path, int component, const JsonLimits& limits) {
  return period_matrix_of(parse_file(path, limits), component);
}

std::vector<ReferenceCurve> read_reference_curves(const std::string& path) {
  Json doc = parse_file(path, JsonLimits{});
  const Json* curves = member(doc, "curves");
  if (!curves || !curves->is_object()) throw Error(ErrorCode::bad_token, "missing \"curves\" object", path + " $.curves");
  std::vector<ReferenceCurve> out;
  for (const auto& [name, curve] : curves->items()) {
    ReferenceCurve c;
    c.name = name;
    const std::string at = path + " $.curves." + name;
    const Json* g = member(curve, "genus");
    if (!g || !g->is_number_integer()) throw Error(ErrorCode::bad_token, "missing integer \"genus\"", at);
    c.genus = g->get<int>();
    const Json* m = member(curve, "riemann_matrix");
    if (!m) throw Error(ErrorCode::bad_token, "missing \"riemann_matrix\"", at);
    c.riemann_matrix = read_re_im(*m, "$.curves." + name + ".riemann_matrix");
    if (const Json* j = member(curve, "j_invariant_exact"); j && j->is_string()) c.j_invariant_exact = j->get<std::string>();
    out.push_back(std::move(c));
  }
  return out;
}

namespace {

/// The member `key` of the object `o` (at JSON path `at`), or Error(bad_token, ..., "<file> <at>.<key>").
const Json& required(const Json& o, const char* key, const std::string& file, const std::string& at) {
  const Json* v = member(o, key);
  if (!v) throw Error(ErrorCode::bad_token, std::string("missing \"") + key + "\"", file + " " + at);
  return *v;
}

std::string string_of(const Json& o, const char* key, const std::string& file, const std::string& at) {
  const Json& v = required(o, key, file, at);
  if (!v.is_string()) throw Error(ErrorCode::bad_token, "expected a string", file + " " + at + "." + key);
  return v.get<std::string>();
}

long long integer_of(const Json& v, const std::string& file, const std::string& at) {
  if (!v.is_number_integer() || (v.is_number_unsigned() && v.get<std::uint64_t>() > INT32_MAX) ||
      (!v.is_number_unsigned() && (v.get<std::int64_t>() < INT32_MIN || v.get<std::int64_t>() > INT32_MAX)))
    throw Error(ErrorCode::bad_token, "expected an integer of at most 31 bits", file + " " + at);
  return v.get<long long>();
}

template <class T, class Read>
std::vector<T> array_of(const Json& v, const std::string& file, const std::string& at, Read read) {
  if (!v.is_array()) throw Error(ErrorCode::bad_token, "expected an array", file + " " + at);
  std::vector<T> out;
  for (std::size_t i = 0; i < v.size(); ++i) out.push_back(read(v[i], at + "[" + std::to_string(i) + "]"));
  return out;
}

std::vector<std::string> strings_of(const Json& v, const std::string& file, const std::string& at) {
  return array_of<std::string>(v, file, at, [&](const Json& x, const std::string& p) {
    if (!x.is_string()) throw Error(ErrorCode::bad_token, "expected a string", file + " " + p);
    return x.get<std::string>();
  });
}

PeriodMatrixText matrix_of(const Json& o, const std::string& file, const std::string& at) {
  try {
    return read_re_im(required(o, "period_matrix", file, at), at + ".period_matrix");
  } catch (const Error& e) {
    if (e.element().rfind(file + " ", 0) == 0) throw;
    throw Error(e.code(), e.message(), file + " " + e.element());
  }
}

ReferenceTableEntry reference_entry(const Json& e, const std::string& file, const std::string& at) {
  ReferenceTableEntry r;
  r.id = string_of(e, "id", file, at);
  r.description = string_of(e, "description", file, at);
  r.genus = static_cast<int>(integer_of(required(e, "genus", file, at), file, at + ".genus"));
  r.command = strings_of(required(e, "command", file, at), file, at + ".command");
  r.command_text = string_of(e, "command_text", file, at);
  r.faces = integer_of(required(e, "faces", file, at), file, at + ".faces");
  const std::string d = at + ".discrete";
  const Json& disc = required(e, "discrete", file, at);
  r.precision_bits = static_cast<int>(integer_of(required(disc, "precision_bits", file, d), file, d + ".precision_bits"));
  r.verified_digits = static_cast<int>(integer_of(required(disc, "verified_digits", file, d), file, d + ".verified_digits"));
  r.discrete = matrix_of(disc, file, d);
  if (const Json* lim = member(e, "limit")) {
    const std::string l = at + ".limit";
    ReferenceTableEntry::Limit L;
    L.family = array_of<std::vector<std::string>>(required(*lim, "family", file, l), file, l + ".family",
                                                  [&](const Json& c, const std::string& p) { return strings_of(c, file, p); });
    auto integers = [&](const char* key) {
      return array_of<long long>(required(*lim, key, file, l), file, l + "." + key,
                                 [&](const Json& x, const std::string& p) { return integer_of(x, file, p); });
    };
    L.faces = integers("faces");
    L.orders = integers("orders");
    L.period_matrix = matrix_of(*lim, file, l);
    L.error_estimate = string_of(*lim, "error_estimate", file, l);
    const Json& reliable = required(*lim, "reliable", file, l);
    if (!reliable.is_boolean()) throw Error(ErrorCode::bad_token, "expected true or false", file + " " + l + ".reliable");
    L.reliable = reliable.get<bool>();
    L.warnings = strings_of(required(*lim, "warnings", file, l), file, l + ".warnings");
    if (member(*lim, "error_vs_exact")) L.error_vs_exact = string_of(*lim, "error_vs_exact", file, l);
    r.limit = std::move(L);
  }
  if (const Json* ex = member(e, "exact")) {
    const std::string x = at + ".exact";
    ReferenceTableEntry::Exact X;
    X.source = string_of(*ex, "source", file, x);
    X.period_matrix = matrix_of(*ex, file, x);
    if (member(e, "distance_discrete_exact")) X.distance_discrete_exact = string_of(e, "distance_discrete_exact", file, at);
    r.exact = std::move(X);
  }
  return r;
}

}  // namespace

std::string to_json(const ReferenceTable& table) {
  Json entries = Json::array();
  for (const ReferenceTableEntry& e : table.entries) {
    Json o = Json::object();
    o["id"] = e.id;
    o["description"] = e.description;
    o["genus"] = e.genus;
    o["command"] = Json(e.command);
    o["command_text"] = e.command_text;
    o["faces"] = e.faces;
    Json disc = Json::object();
    disc["precision_bits"] = e.precision_bits;
    disc["verified_digits"] = e.verified_digits;
    disc["period_matrix"] = re_im(e.discrete);
    o["discrete"] = std::move(disc);
    if (e.limit) {
      const ReferenceTableEntry::Limit& L = *e.limit;
      Json lim = Json::object();
      lim["family"] = Json(L.family);
      lim["faces"] = Json(L.faces);
      lim["orders"] = Json(L.orders);
      lim["period_matrix"] = re_im(L.period_matrix);
      lim["error_estimate"] = L.error_estimate;
      lim["reliable"] = L.reliable;
      lim["warnings"] = Json(L.warnings);
      if (!L.error_vs_exact.empty()) lim["error_vs_exact"] = L.error_vs_exact;
      o["limit"] = std::move(lim);
    }
    if (e.exact) {
      Json ex = Json::object();
      ex["source"] = e.exact->source;
      ex["period_matrix"] = re_im(e.exact->period_matrix);
      o["exact"] = std::move(ex);
      if (!e.exact->distance_discrete_exact.empty()) o["distance_discrete_exact"] = e.exact->distance_discrete_exact;
    }
    entries.push_back(std::move(o));
  }
  Json doc = Json::object();
  doc["schema"] = kReferenceSchemaVersion;
  doc["conventions"] = table.conventions;
  doc["entries"] = std::move(entries);
  return print(doc);
}

ReferenceTable read_reference_table(const std::string& path) {
  Json doc = parse_file(path, JsonLimits{});
  if (!doc.is_object()) throw Error(ErrorCode::bad_token, "expected a JSON object", path + " $");
  if (string_of(doc, "schema", path, "$") != kReferenceSchemaVersion)
    throw Error(ErrorCode::bad_token, std::string("not a reference table (schema ") + kReferenceSchemaVersion + ")",
                path + " $.schema");
  ReferenceTable t;
  t.conventions = string_of(doc, "conventions", path, "$");
  t.entries = array_of<ReferenceTableEntry>(required(doc, "entries", path, "$"), path, "$.entries",
                                            [&](const Json& e, const std::string& at) { return reference_entry(e, path, at); });
  return t;
}

#define PM_X(T) template std::string to_json<T>(const CompareResult<T>&, int);
PM_INSTANTIATE_FLOAT_SCALARS(PM_X)
#undef PM_X

}  // namespace pm
