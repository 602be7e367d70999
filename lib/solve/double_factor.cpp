#include "solve/double_factor.hpp"

#include <Eigen/Sparse>
#include <chrono>

#ifdef PM_HAVE_CHOLMOD
#include <Eigen/CholmodSupport>
#endif

#include "core/error.hpp"
#include "solve/nested_dissection.hpp"
#include "solve/threads.hpp"

namespace pm {

using SparseD = Eigen::SparseMatrix<double, Eigen::ColMajor, int>;

namespace {

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

/// Lower triangle (diagonal first in each column, rows ascending, multi-edges merged) of the
/// pinned Laplacian, in compressed columns, in O(E + n): one counting pass, one fill pass, and an
/// insertion sort of each column (a column holds the vertex's later neighbours: a handful).
SparseD pinned_lower_triangle(int num_vertices, const std::vector<std::array<int, 2>>& edges,
                              const std::vector<double>& weights, int pinned,
                              const std::vector<int>& position) {
  const int m = num_vertices - 1;
  auto reduced = [&position](int v) { return position[v]; };
  SparseD A(m, m);
  std::vector<int> next(m + 1, 0);
  std::size_t off = 0;
  for (const auto& [u, v] : edges)
    if (u != pinned && v != pinned) {
      ++next[std::min(reduced(u), reduced(v))];
      ++off;
    }
  A.resizeNonZeros(static_cast<Eigen::Index>(off + m));
  int* outer = A.outerIndexPtr();
  int* inner = A.innerIndexPtr();
  double* val = A.valuePtr();
  outer[0] = 0;
  for (int j = 0; j < m; ++j) {
    outer[j + 1] = outer[j] + 1 + next[j];
    inner[outer[j]] = j;
    val[outer[j]] = 0;
    next[j] = outer[j] + 1;
  }
  for (std::size_t e = 0; e < edges.size(); ++e) {
    const auto [u, v] = edges[e];
    const double w = weights[e];
    if (u != pinned) val[outer[reduced(u)]] += w;
    if (v != pinned) val[outer[reduced(v)]] += w;
    if (u != pinned && v != pinned) {
      const int a = reduced(u), b = reduced(v);
      const int lo = std::min(a, b), hi = std::max(a, b);
      const int pos = next[lo]++;
      inner[pos] = hi;
      val[pos] = -w;
    }
  }
  // Sort each column's off-diagonal rows, merge duplicates, compact in place.
  int write = 0;
  for (int j = 0; j < m; ++j) {
    const int begin = outer[j], end = outer[j + 1];
    outer[j] = write;
    inner[write] = j;
    val[write] = val[begin];
    ++write;
    for (int k = begin + 2; k < end; ++k) {  // insertion sort of [begin + 1, end)
      const int r = inner[k];
      const double x = val[k];
      int i = k - 1;
      while (i > begin && inner[i] > r) {
        inner[i + 1] = inner[i];
        val[i + 1] = val[i];
        --i;
      }
      inner[i + 1] = r;
      val[i + 1] = x;
    }
    for (int k = begin + 1; k < end; ++k) {
      if (write > outer[j] + 1 && inner[write - 1] == inner[k]) {
        val[write - 1] += val[k];
      } else {
        inner[write] = inner[k];
        val[write] = val[k];
        ++write;
      }
    }
  }
  outer[m] = write;
  A.resizeNonZeros(write);
  return A;
}

#ifdef PM_HAVE_CHOLMOD
/// The ordering `automatic` picks for the pinned Laplacian of a surface mesh: the one with the
/// least measured analyse + factor time (bench/RESULTS.md, "Orderings": BFS nested dissection won
/// at 106k and 1.66M faces; METIS and NESDIS order 3-10x slower, AMD fills 1.2x more).
FillOrdering automatic_ordering(int /*n*/) { return FillOrdering::bfs_nd; }

const char* ordering_name(int cholmod_ordering) {
  switch (cholmod_ordering) {
    case CHOLMOD_NATURAL: return "natural";
    case CHOLMOD_GIVEN: return "given";
    case CHOLMOD_AMD: return "amd";
    case CHOLMOD_METIS: return "metis";
    case CHOLMOD_NESDIS: return "nesdis";
    case CHOLMOD_COLAMD: return "colamd";
    case CHOLMOD_POSTORDERED: return "postordered";
    default: return "?";
  }
}
#endif

}  // namespace

struct DoubleLaplacianFactor::Impl {
  std::unique_ptr<Eigen::SimplicialLDLT<SparseD, Eigen::Lower, Eigen::AMDOrdering<int>>> ldlt;
#ifdef PM_HAVE_CHOLMOD
  std::unique_ptr<Eigen::CholmodSupernodalLLT<SparseD, Eigen::Lower>> cholmod;
#endif
};

DoubleLaplacianFactor::DoubleLaplacianFactor() : impl_(std::make_unique<Impl>()) {}
DoubleLaplacianFactor::~DoubleLaplacianFactor() = default;

bool DoubleLaplacianFactor::factor(int num_vertices, const std::vector<std::array<int, 2>>& edges,
                                   const std::vector<double>& weights, int pinned,
                                   int cholmod_threshold) {
  DoubleFactorOptions o;
  o.cholmod_threshold = cholmod_threshold;
  return factor(num_vertices, edges, weights, pinned, o);
}

bool DoubleLaplacianFactor::factor(int num_vertices, const std::vector<std::array<int, 2>>& edges,
                                   const std::vector<double>& weights, int pinned,
                                   const DoubleFactorOptions& options) {
  if (num_vertices < 1 || pinned < 0 || pinned >= num_vertices || weights.size() != edges.size())
    throw Error(ErrorCode::usage, "DoubleLaplacianFactor::factor: bad sizes or pinned vertex");
  num_vertices_ = num_vertices;
  pinned_ = pinned;
  blas_threads_ = options.blas_threads;
  impl_ = std::make_unique<Impl>();
  method_.clear();
  ordering_.clear();
  factor_flops_ = 0;
  const int m = num_vertices - 1;
  auto t0 = std::chrono::steady_clock::now();
  position_.resize(num_vertices);
  for (int v = 0; v < num_vertices; ++v) position_[v] = v < pinned ? v : v == pinned ? -1 : v - 1;
  FillOrdering ord = options.ordering;
#ifdef PM_HAVE_CHOLMOD
  const bool use_cholmod = num_vertices > options.cholmod_threshold;
  if (ord == FillOrdering::automatic) ord = automatic_ordering(m);
#else
  const bool use_cholmod = false;
#endif
  double nd_seconds = 0;
  if (use_cholmod && ord == FillOrdering::bfs_nd) {
    // Our own ordering: rows permuted before assembly, CHOLMOD told to keep the order.
    std::vector<int> start(m + 1, 0), adj;
    for (const auto& [u, v] : edges)
      if (u != pinned && v != pinned) {
        ++start[position_[u] + 1];
        ++start[position_[v] + 1];
      }
    for (int i = 0; i < m; ++i) start[i + 1] += start[i];
    adj.resize(start[m]);
    std::vector<int> next(start.begin(), start.end() - 1);
    for (const auto& [u, v] : edges)
      if (u != pinned && v != pinned) {
        adj[next[position_[u]]++] = position_[v];
        adj[next[position_[v]]++] = position_[u];
      }
    std::vector<int> order = bfs_nested_dissection(m, start, adj);
    std::vector<int> rank(m);
    for (int k = 0; k < m; ++k) rank[order[k]] = k;
    for (int v = 0; v < num_vertices; ++v)
      if (position_[v] >= 0) position_[v] = rank[position_[v]];
    nd_seconds = seconds_since(t0);
    t0 = std::chrono::steady_clock::now();
  }
  SparseD A = pinned_lower_triangle(num_vertices, edges, weights, pinned, position_);
  assemble_seconds_ = seconds_since(t0);

#ifdef PM_HAVE_CHOLMOD
  if (use_cholmod) {
    BlasThreadScope blas(blas_threads_);
    impl_->cholmod = std::make_unique<Eigen::CholmodSupernodalLLT<SparseD, Eigen::Lower>>();
    cholmod_common& c = impl_->cholmod->cholmod();
    if (ord != FillOrdering::cholmod_default) {
      c.nmethods = 1;
      c.method[0].ordering = ord == FillOrdering::amd      ? CHOLMOD_AMD
                             : ord == FillOrdering::metis  ? CHOLMOD_METIS
                             : ord == FillOrdering::nesdis ? CHOLMOD_NESDIS
                                                           : CHOLMOD_NATURAL;
      c.postorder = 1;
    }
    t0 = std::chrono::steady_clock::now();
    impl_->cholmod->analyzePattern(A);
    analyse_seconds_ = seconds_since(t0) + nd_seconds;
    t0 = std::chrono::steady_clock::now();
    impl_->cholmod->factorize(A);
    numeric_seconds_ = seconds_since(t0);
    if (impl_->cholmod->info() == Eigen::Success) {
      method_ = "cholmod-supernodal";
      ordering_ = ord == FillOrdering::bfs_nd
                      ? "bfs-nd"
                      : ordering_name(c.selected >= 0 ? c.method[c.selected].ordering : c.method[0].ordering);
      factor_nonzeros_ = static_cast<long>(c.lnz);
      factor_flops_ = c.fl;
      return true;
    }
    impl_->cholmod.reset();
    if (ord == FillOrdering::bfs_nd)  // back to the natural numbering for SimplicialLDLT
      for (int v = 0; v < num_vertices; ++v) position_[v] = v < pinned ? v : v == pinned ? -1 : v - 1;
    A = pinned_lower_triangle(num_vertices, edges, weights, pinned, position_);
  }
#endif
  impl_->ldlt =
      std::make_unique<Eigen::SimplicialLDLT<SparseD, Eigen::Lower, Eigen::AMDOrdering<int>>>();
  t0 = std::chrono::steady_clock::now();
  impl_->ldlt->compute(A);
  numeric_seconds_ = seconds_since(t0);
  analyse_seconds_ = 0;
  if (impl_->ldlt->info() != Eigen::Success || (m > 0 && !(impl_->ldlt->vectorD().minCoeff() > 0))) {
    impl_->ldlt.reset();
    return false;
  }
  method_ = "simplicial-ldlt";
  ordering_ = "amd";
  factor_nonzeros_ = impl_->ldlt->matrixL().nestedExpression().nonZeros() + m;
  return true;
}

void DoubleLaplacianFactor::solve(Eigen::VectorXd& rhs) const {
  Eigen::Map<Eigen::MatrixXd> m(rhs.data(), rhs.rows(), 1);
  Eigen::MatrixXd block = m;
  solve(block);
  rhs = block.col(0);
}

void DoubleLaplacianFactor::solve(Eigen::MatrixXd& rhs) const {
  const int m = num_vertices_ - 1;
  if (rhs.rows() != num_vertices_)
    throw Error(ErrorCode::usage, "DoubleLaplacianFactor::solve: wrong number of rows");
  Eigen::MatrixXd reduced(m, rhs.cols());
  for (Eigen::Index c = 0; c < rhs.cols(); ++c) {
    const double* in = rhs.col(c).data();
    double* out = reduced.col(c).data();
    for (int v = 0; v < num_vertices_; ++v)
      if (position_[v] >= 0) out[position_[v]] = in[v];
  }
  Eigen::MatrixXd y;
#ifdef PM_HAVE_CHOLMOD
  if (impl_->cholmod) {
    BlasThreadScope blas(blas_threads_);
    y = impl_->cholmod->solve(reduced);
  }
#endif
  if (impl_->ldlt) y = impl_->ldlt->solve(reduced);
  if (y.rows() != m || y.cols() != rhs.cols())
    throw Error(ErrorCode::internal, "DoubleLaplacianFactor::solve before factor");
  for (Eigen::Index c = 0; c < rhs.cols(); ++c) {
    const double* in = y.col(c).data();
    double* out = rhs.col(c).data();
    for (int v = 0; v < num_vertices_; ++v) out[v] = position_[v] >= 0 ? in[position_[v]] : 0.0;
  }
}

}  // namespace pm
