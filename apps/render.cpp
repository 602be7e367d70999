#include "render.hpp"

#include <algorithm>
#include <cstdio>
#include <sstream>
#include <vector>

namespace pm::cli {

namespace {

std::string shorten(const std::string& decimal, int digits) {
  double v = std::stod(decimal);
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  std::string s = buf;
  if (s == "-0." + std::string(digits, '0')) s = s.substr(1);
  return s;
}

std::string text_of(const JsonValue& v) {
  if (v.is_string()) return v.as_string();
  if (v.is_number()) return v.number_text();
  if (v.is_bool()) return v.as_bool() ? "true" : "false";
  if (v.is_null()) return "null";
  return "?";
}

std::string homology_line(const JsonValue& c) {
  const auto& betti = c.at("betti").as_array();
  const auto& torsion = c.at("torsion").as_array();
  std::ostringstream os;
  for (int k = 0; k < 3; ++k) {
    os << (k ? ", " : "") << "H" << k << " = ";
    std::vector<std::string> parts;
    int b = std::stoi(betti[k].number_text());
    if (b == 1) parts.push_back("Z");
    else if (b > 1) parts.push_back("Z^" + std::to_string(b));
    for (const auto& t : torsion[k].as_array()) parts.push_back("Z/" + t.number_text());
    if (parts.empty()) parts.push_back("0");
    for (size_t i = 0; i < parts.size(); ++i) os << (i ? " + " : "") << parts[i];
  }
  return os.str();
}

void header(std::ostringstream& os, const JsonValue& c) {
  os << "component " << text_of(c.at("index")) << ": V = " << text_of(c.at("vertices"))
     << ", E = " << text_of(c.at("edges")) << ", F = " << text_of(c.at("faces"))
     << ", chi = " << text_of(c.at("euler_characteristic"));
  if (c.at("orientable").as_bool())
    os << ", orientable, genus " << text_of(c.at("genus"));
  else
    os << ", NON-orientable, non-orientable genus " << text_of(c.at("nonorientable_genus"));
  os << ", " << text_of(c.at("boundary_loops")) << " boundary loop(s)\n";
  os << "  homology: " << homology_line(c) << "\n";
  if (const JsonValue* n = c.find("notes"))
    for (const auto& s : n->as_array()) os << "  note: " << s.as_string() << "\n";
}

void matrix_block(std::ostringstream& os, const std::string& label, const JsonValue& m, int digits) {
  const auto& rows = m.as_array();
  std::vector<std::vector<std::string>> cells;
  size_t width = 0;
  for (const auto& r : rows) {
    cells.emplace_back();
    for (const auto& x : r.as_array()) {
      cells.back().push_back(shorten(x.as_string(), digits));
      width = std::max(width, cells.back().back().size());
    }
  }
  for (size_t i = 0; i < cells.size(); ++i) {
    os << (i == 0 ? label : std::string(label.size(), ' ')) << "[ ";
    for (const auto& s : cells[i]) os << std::string(width - s.size(), ' ') << s << "  ";
    os << "]\n";
  }
}

}  // namespace

std::string render_topology(const JsonValue& doc) {
  std::ostringstream os;
  for (const auto& c : doc.at("components").as_array()) {
    header(os, c);
    const auto& cycles = c.at("cycles").as_array();
    if (!cycles.empty()) {
      int g = static_cast<int>(cycles.size()) / 2;
      os << "  canonical symplectic basis (a_i . b_j = delta_ij), vertex walks:\n";
      for (size_t i = 0; i < cycles.size(); ++i) {
        os << "    " << (static_cast<int>(i) < g ? "a" : "b") << (i % g + 1) << " (" << cycles[i].as_array().size() - 1 << " edges):";
        size_t k = 0;
        for (const auto& v : cycles[i].as_array()) {
          if (k++ == 12) { os << " ..."; break; }
          os << " " << text_of(v);
        }
        os << "\n";
      }
    }
  }
  return os.str();
}

std::string render_period(const JsonValue& doc, const std::string& method) {
  std::ostringstream os;
  for (const auto& c : doc.at("components").as_array()) {
    header(os, c);
    if (const JsonValue* dg = c.find("double_genus")) os << "  doubled surface: genus " << text_of(*dg) << "\n";
    const auto& methods = c.at("methods");
    if (c.at("period_matrix").at("re").as_array().empty()) {
      os << "  period matrix: empty (genus 0)\n";
      continue;
    }
    os << "  precision: " << c.at("precision").as_string();
    if (const JsonValue* solver = c.find("solver"))
      os << ", solver: " << solver->at("method").as_string() << " (relative residual "
         << solver->at("relative_residual").as_string() << ")";
    os << "\n";
    // The two extractions are always reported side by side; --method picks the one shown first.
    std::vector<std::string> names;
    if (method == "all") names = {"energy", "gwy", "gwy_reading2"};
    else if (method == "gwy") names = {"gwy", "energy"};
    else names = {"energy", "gwy"};
    for (const auto& name : names) {
      const JsonValue& m = methods.at(name);
      os << "\n  Omega (" << name << (name == "energy" ? ", default" : "") << "):\n";
      matrix_block(os, "    Re = ", m.at("period_matrix").at("re"), 8);
      matrix_block(os, "    Im = ", m.at("period_matrix").at("im"), 8);
      if (const JsonValue* diag = m.find("diagnostics")) {
        os << "    eigenvalues of Im:";
        for (const auto& e : diag->at("im_eigenvalues").as_array()) os << " " << shorten(e.as_string(), 8);
        os << "\n";
      }
    }
    if (const JsonValue* exact = c.find("exact")) {
      os << "  exact mode: H, W and S are exact rationals (see --json); W = J: "
         << text_of(exact->at("W_equals_J")) << "\n";
      if (const JsonValue* tau = exact->find("tau")) os << "  tau (closed form): " << tau->at("text").as_string() << "\n";
      continue;
    }
    os << "\n  diagnostics                  ";
    for (const auto& n : names) os << n << std::string(16 - std::min<size_t>(15, n.size()), ' ');
    os << "\n";
    for (const char* key : {"symmetry_defect", "lambda_min_im", "energy_identity_defect", "covariance_defect",
                            "bounds_lower_margin", "bounds_upper_margin"}) {
      std::string k = key;
      os << "    " << k << std::string(26 - k.size(), ' ');
      for (const auto& n : names) {
        std::string v = text_of(methods.at(n).at("diagnostics").at(key));
        os << v << std::string(16 - std::min<size_t>(15, v.size()), ' ');
      }
      os << "\n";
    }
    const JsonValue& d0 = methods.at("energy").at("diagnostics");
    os << "    |S^2 + I| = " << text_of(d0.at("s_squared_plus_identity")) << ", |W - J| = "
       << text_of(d0.at("wedge_minus_j")) << ", harmonic residual = " << text_of(d0.at("max_harmonic_residual"))
       << ", negative weights = " << text_of(d0.at("negative_weights")) << ", cond(L) ~ "
       << text_of(d0.at("laplacian_condition_estimate")) << "\n";
    if (const JsonValue* ee = c.find("error_estimate"))
      os << "  correct digits of the discrete Omega (energy): " << text_of(ee->at("correct_digits"))
         << " (estimated error " << text_of(ee->at("omega_error")) << "; " << text_of(ee->at("how")) << ")\n";
    if (const JsonValue* v = c.find("verify"))
      os << "  --verify at " << text_of(v->at("bits")) << " bits: min agreeing digits "
         << text_of(v->at("min_agreeing_digits")) << "\n";
    if (const JsonValue* cert = c.find("certify")) {
      os << "  --certify (rigorous, polyhedral surface): diag Im Omega in";
      for (const auto& iv : cert->at("im_diagonal").as_array())
        os << " [" << iv.at("lower").as_string() << ", " << iv.at("upper").as_string() << "]";
      os << "\n";
    }
    const JsonValue& b = c.at("bounds");
    os << "  enclosure of Im Omega of the polyhedral surface (Loewner order): width " << text_of(b.at("width")) << "\n";
    matrix_block(os, "    lower = ", b.at("im_lower"), 8);
    matrix_block(os, "    upper = ", b.at("im_upper"), 8);
    if (const JsonValue* r = c.find("max_abs_re_minus_half_K"))
      os << "  real structure of the double: max |Re Omega - K/2| = " << text_of(*r) << " (K in --json)\n";
    const JsonValue& t = c.at("timings");
    os << "  time: topology " << text_of(t.at("topology_s")) << " s, harmonic forms " << text_of(t.at("harmonic_s"))
       << " s, periods " << text_of(t.at("periods_s")) << " s\n";
  }
  return os.str();
}

}  // namespace pm::cli
