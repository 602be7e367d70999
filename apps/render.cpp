// periodmatrix CLI: the human-readable report, rendered from the typed results.
#include <algorithm>
#include <cstdio>
#include <sstream>
#include <vector>

#include "cli.hpp"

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

std::string homology_line(const Topology& t) {
  std::ostringstream os;
  for (int k = 0; k < 3; ++k) {
    os << (k ? ", " : "") << "H" << k << " = ";
    std::vector<std::string> parts;
    int b = t.betti[k];
    if (b == 1) parts.push_back("Z");
    else if (b > 1) parts.push_back("Z^" + std::to_string(b));
    for (const auto& d : t.torsion[k]) parts.push_back("Z/" + d);
    if (parts.empty()) parts.push_back("0");
    for (size_t i = 0; i < parts.size(); ++i) os << (i ? " + " : "") << parts[i];
  }
  return os.str();
}

void header(std::ostringstream& os, const Topology& t) {
  os << "component " << t.component << ": V = " << t.vertices << ", E = " << t.edges << ", F = " << t.faces
     << ", chi = " << t.euler_characteristic;
  if (t.orientable)
    os << ", orientable, genus " << t.genus;
  else
    os << ", NON-orientable, non-orientable genus " << t.nonorientable_genus;
  os << ", " << t.boundary_loops << " boundary loop(s)\n";
  os << "  homology: " << homology_line(t) << "\n";
  for (const auto& s : t.notes) os << "  note: " << s << "\n";
}

void matrix_block(std::ostringstream& os, const std::string& label, const std::vector<std::vector<std::string>>& rows,
                  int digits) {
  std::vector<std::vector<std::string>> cells;
  size_t width = 0;
  for (const auto& r : rows) {
    cells.emplace_back();
    for (const auto& x : r) {
      cells.back().push_back(shorten(x, digits));
      width = std::max(width, cells.back().back().size());
    }
  }
  for (size_t i = 0; i < cells.size(); ++i) {
    os << (i == 0 ? label : std::string(label.size(), ' ')) << "[ ";
    for (const auto& s : cells[i]) os << std::string(width - s.size(), ' ') << s << "  ";
    os << "]\n";
  }
}

std::string seconds(double s) { return to_decimal(s, 3); }

/// A diagnostics field's text by the JSON key it has.
const std::string& diagnostic_text(const MethodDiagnostics& d, const std::string& key) {
  const auto& x = d.text;
  if (key == "symmetry_defect") return x.symmetry_defect;
  if (key == "lambda_min_im") return x.lambda_min_im;
  if (key == "energy_identity_defect") return x.energy_identity_defect;
  if (key == "covariance_defect") return x.covariance_defect;
  if (key == "bounds_lower_margin") return x.bounds_lower_margin;
  return x.bounds_upper_margin;
}

void render_component(std::ostringstream& os, const Analysis& c, const std::string& method) {
  header(os, c);
  if (c.double_genus >= 0) os << "  doubled surface: genus " << c.double_genus << "\n";
  if (c.methods.empty() || c.methods.front().omega.rows() == 0) {
    os << "  period matrix: empty (genus 0)\n";
    return;
  }
  os << "  precision: " << c.precision_name;
  if (!c.exact)
    os << ", solver: " << c.solver.method << " (relative residual " << to_decimal(c.solver.relative_residual, 3) << ")";
  os << "\n";
  // The two extractions are always reported side by side; --method picks the one shown first.
  std::vector<Method> names;
  if (method == "all") names = {Method::energy, Method::gwy, Method::gwy_reading2};
  else if (method == "gwy") names = {Method::gwy, Method::energy};
  else names = {Method::energy, Method::gwy};
  for (Method m : names) {
    const MethodPeriods& r = c.method_result(m);
    os << "\n  Omega (" << method_name(m) << (m == Method::energy ? ", default" : "") << "):\n";
    matrix_block(os, "    Re = ", r.decimal.re, 8);
    matrix_block(os, "    Im = ", r.decimal.im, 8);
    if (r.diagnostics.present) {
      os << "    eigenvalues of Im:";
      for (const auto& e : r.diagnostics.text.im_eigenvalues) os << " " << shorten(e, 8);
      os << "\n";
    }
  }
  if (c.exact) {
    os << "  exact mode: H, W and S are exact rationals (see --json); W = J: " << (c.exact->W_equals_J ? "true" : "false")
       << "\n";
    if (c.exact->has_tau) os << "  tau (closed form): " << c.exact->tau_text << "\n";
    return;
  }
  os << "\n  diagnostics                  ";
  for (Method m : names) {
    std::string n = method_name(m);
    os << n << std::string(16 - std::min<size_t>(15, n.size()), ' ');
  }
  os << "\n";
  for (const char* key : {"symmetry_defect", "lambda_min_im", "energy_identity_defect", "covariance_defect",
                          "bounds_lower_margin", "bounds_upper_margin"}) {
    std::string k = key;
    os << "    " << k << std::string(26 - k.size(), ' ');
    for (Method m : names) {
      const std::string& v = diagnostic_text(c.method_result(m).diagnostics, k);
      os << v << std::string(16 - std::min<size_t>(15, v.size()), ' ');
    }
    os << "\n";
  }
  const MethodDiagnostics& d0 = c.method_result(Method::energy).diagnostics;
  os << "    |S^2 + I| = " << d0.text.s_squared_plus_identity << ", |W - J| = " << d0.text.wedge_minus_j
     << ", harmonic residual = " << d0.text.max_harmonic_residual << ", negative weights = " << d0.negative_weights
     << ", cond(L) ~ " << d0.text.laplacian_condition_estimate << "\n";
  if (const auto& ee = c.error_estimate)
    os << "  correct digits of the discrete Omega (energy): " << ee->correct_digits << " (estimated error "
       << ee->omega_error_text << "; " << ee->how << ")\n";
  if (const auto& v = c.verification)
    os << "  --verify at " << v->bits << " bits: min agreeing digits " << agreeing_digits_text(v->min_agreeing_digits)
       << "\n";
  if (const auto& cert = c.certificate) {
    os << "  --certify (rigorous, polyhedral surface): diag Im Omega in";
    for (const auto& [lower, upper] : cert->im_diagonal) os << " [" << lower << ", " << upper << "]";
    os << "\n";
  }
  os << "  enclosure of Im Omega of the polyhedral surface (Loewner order): width " << c.bounds.width_text << "\n";
  matrix_block(os, "    lower = ", c.bounds.im_lower_text, 8);
  matrix_block(os, "    upper = ", c.bounds.im_upper_text, 8);
  if (c.double_genus >= 0)
    os << "  real structure of the double: max |Re Omega - K/2| = " << to_decimal(c.max_abs_re_minus_half_K, 3)
       << " (K in --json)\n";
  os << "  time: " << seconds(c.timings.load_s + c.timings.analyze_s) << " s:";
  for (std::size_t k = 0; k < c.timings.stages.size(); ++k)
    os << (k ? ", " : " ") << c.timings.stages[k].name << " " << seconds(c.timings.stages[k].seconds);
  os << " (s)\n";
}

}  // namespace

std::string render_topology(const std::vector<Topology>& components) {
  std::ostringstream os;
  for (const Topology& c : components) {
    header(os, c);
    if (!c.cycles.empty()) {
      int g = static_cast<int>(c.cycles.size()) / 2;
      os << "  canonical symplectic basis (a_i . b_j = delta_ij), vertex walks:\n";
      for (size_t i = 0; i < c.cycles.size(); ++i) {
        os << "    " << (static_cast<int>(i) < g ? "a" : "b") << (i % g + 1) << " (" << c.cycles[i].size() - 1
           << " edges):";
        size_t k = 0;
        for (auto v : c.cycles[i]) {
          if (k++ == 12) {
            os << " ...";
            break;
          }
          os << " " << v;
        }
        os << "\n";
      }
    }
  }
  return os.str();
}

std::string render_period(const std::vector<Analysis>& components, const std::string& method) {
  std::ostringstream os;
  for (const Analysis& c : components) render_component(os, c, method);
  return os.str();
}

}  // namespace pm::cli
