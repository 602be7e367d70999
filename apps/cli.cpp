#include "cli.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <memory>
#include <mutex>
#include <optional>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <sstream>

#include "doubling/punch.hpp"
#include "solve/threads.hpp"

namespace pm::cli {

namespace {

using Clock = std::chrono::steady_clock;

/// The command's stderr progress: one line per stage, "periodmatrix: [component i: ]STAGE S s (at
/// T s)", S the stage's duration and T the time since loading began. Lines are held back until
/// the run has taken 2 s (PERIODMATRIX_PROGRESS_AFTER seconds when set) and then all printed, so
/// a short run prints none and a long one shows every stage from "read" on.
class Progress {
 public:
  void stage(const std::string& prefix, std::string_view name, double seconds) {
    std::lock_guard<std::mutex> lock(mutex_);  // components may run in parallel
    const double at = std::chrono::duration<double>(Clock::now() - start_).count();
    char buf[64];
    std::snprintf(buf, sizeof buf, " %.2f s (at %.1f s)\n", seconds, at);
    held_ += "periodmatrix: " + prefix + std::string(name) + buf;
    if (at >= after_) {
      std::fputs(held_.c_str(), stderr);
      std::fflush(stderr);
      held_.clear();
    }
  }
  std::vector<StageTime> load_stages;  ///< "read" and "validate" of the last load_input

 private:
  std::mutex mutex_;
  Clock::time_point start_ = Clock::now();
  double after_ = [] {
    const char* env = std::getenv("PERIODMATRIX_PROGRESS_AFTER");
    char* end = nullptr;
    const double v = env ? std::strtod(env, &end) : 2.0;
    return env && end != env && v >= 0 ? v : 2.0;
  }();
  std::string held_;
};

Progress& progress() {
  static Progress p;
  return p;
}

}  // namespace

std::vector<std::vector<std::int64_t>> read_cycles_file(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw Error(ErrorCode::io, "cannot open the cycles file", path);
  std::vector<std::vector<std::int64_t>> cycles;
  std::string line;
  int lineno = 0;
  while (std::getline(in, line)) {
    ++lineno;
    auto hash = line.find('#');
    if (hash != std::string::npos) line.resize(hash);
    std::istringstream is(line);
    std::vector<std::int64_t> c;
    std::string tok;
    while (is >> tok) {
      try {
        size_t pos = 0;
        long long v = std::stoll(tok, &pos);
        if (pos != tok.size() || v < 0) throw std::invalid_argument("");
        c.push_back(v);
      } catch (...) {
        throw Error(ErrorCode::bad_cycles, "not a vertex index",
                    ErrorElement("line", {lineno}, path + " line " + std::to_string(lineno)));
      }
    }
    if (!c.empty()) cycles.push_back(std::move(c));
    if (cycles.size() > 100000) throw Error(ErrorCode::bad_cycles, "too many cycles", path);
  }
  return cycles;
}

std::vector<Surface> load_input(const CmdArgs& a, const std::string& path, bool allow_nonorientable) {
  LoadOptions lo;
  lo.triangulate = a.has("--triangulate");
  lo.allow_nonorientable = allow_nonorientable;
  lo.keep_decimal_text = a.has("--exact-input");  // exact input parses the decimal text
  lo.weld_tolerance = a.number("--weld-tolerance", 0.0);
  Progress& pr = progress();
  pr.load_stages.clear();
  const bool quiet = a.has("--quiet");
  lo.progress = [&pr, quiet](std::string_view stage, double seconds) {
    pr.load_stages.push_back({std::string(stage), seconds});
    if (!quiet) pr.stage("", stage, seconds);
  };
  std::vector<Surface> surfaces = load_surfaces(path, lo);
  if (a.has("--punch")) {
    if (surfaces.size() != 1) throw Error(ErrorCode::usage, "--punch needs a mesh with one component", path);
    std::vector<int> centers;
    for (double v : a.numbers("--punch")) {
      if (v < 0 || v != std::floor(v) || v > std::numeric_limits<int>::max())
        throw Error(ErrorCode::usage, "--punch needs vertex indices", a.get("--punch"));
      centers.push_back(static_cast<int>(v));
    }
    surfaces[0] = punch_holes(surfaces[0], centers, a.number("--punch-radius", 0.0), !a.has("--punch-euclidean"));
  }
  return surfaces;
}

AnalysisOptions analysis_options(const CmdArgs& a, std::size_t components, const std::string& input_name) {
  AnalysisOptions opt;
  opt.precision = parse_precision(a.get("--precision", "double"));
  opt.intrinsic_delaunay = a.has("--intrinsic-delaunay");
  opt.double_open = !a.has("--no-double");
  opt.exact_input = a.has("--exact-input");
  opt.verify = a.has("--verify");
  opt.certify = a.has("--certify");
  opt.error_estimate = !a.has("--no-error-estimate");
  opt.exact_digits = a.small_integer("--digits", 40);
  opt.solver.kind = parse_solver(a.get("--solver", "auto"));
  opt.root_vertex = a.small_integer("--root", 0);
  opt.threads = a.small_integer("--threads", 0);
  if (opt.threads < 0) throw Error(ErrorCode::usage, "--threads must be >= 0", a.get("--threads"));
  opt.deterministic = a.has("--deterministic");
  if (a.has("--cycles")) {
    if (components != 1) throw Error(ErrorCode::usage, "--cycles needs a mesh with one component", input_name);
    opt.cycles = read_cycles_file(a.get("--cycles"));
  }
  opt.keep_forms = a.has("--dump");
  return opt;
}

std::vector<Analysis> analyze_all(const CmdArgs& a, const std::vector<Surface>& surfaces, const AnalysisOptions& options) {
  const bool quiet = a.has("--quiet");
  Progress& pr = progress();
  const int n = static_cast<int>(surfaces.size());
  // Several components: up to `threads` of them at once, each on one thread. The BLAS is set to
  // one thread before they start, so no analysis changes the process-wide BLAS count under
  // another, and every component gets the bits of a --threads 1 run whatever the thread count.
  SolverOptions so;
  so.threads = options.threads;
  const int workers = n > 1 ? std::min(resolved_threads(so), n) : 1;
  std::optional<BlasThreadScope> pinned;
  if (workers > 1) pinned.emplace(1);
  std::vector<std::optional<Analysis>> results(n);
  parallel_for(n, workers, [&](int i) {
    AnalysisOptions o = options;
    if (workers > 1) o.threads = 1;
    if (!quiet) {
      const std::string prefix = n > 1 ? "component " + std::to_string(i) + ": " : "";
      auto last = std::make_shared<double>(0.0);  // analyze() reports times since it began
      o.progress = [&pr, prefix, last](std::string_view stage, double since_start) {
        pr.stage(prefix, stage, since_start - *last);
        *last = since_start;
      };
    }
    Analysis r = analyze(surfaces[i], o);
    if (!r.orientable)
      throw Error(ErrorCode::non_orientable,
                  "a non-orientable surface is not a Riemann surface and has no period matrix "
                  "(`periodmatrix topology` reports its homology)",
                  ErrorElement::component(static_cast<std::int64_t>(i)));
    r.component = i;
    // The file's loading comes first in every component's timings (shared by all components).
    r.timings.stages.insert(r.timings.stages.begin(), pr.load_stages.begin(), pr.load_stages.end());
    r.timings.load_s = 0;
    for (const StageTime& st : pr.load_stages) r.timings.load_s += st.seconds;
    results[i] = std::move(r);
  });
  std::vector<Analysis> out;
  out.reserve(n);
  for (auto& r : results) out.push_back(std::move(*r));
  return out;
}

}  // namespace pm::cli
