#include "solve/threads.hpp"

#include <dlfcn.h>

#include <cstdlib>
#include <exception>
#include <string>
#include <thread>
#include <vector>

#include "solve/scalar.hpp"

namespace pm {

namespace {

int env_threads(const char* name) {
  const char* v = std::getenv(name);
  if (!v || !*v) return 0;
  char* end = nullptr;
  long n = std::strtol(v, &end, 10);
  if (*end != '\0' || n < 1) return 0;
  return n > 256 ? 256 : static_cast<int>(n);
}

using GetFn = int (*)();
using SetFn = void (*)(int);

GetFn blas_get() {
  static GetFn f = reinterpret_cast<GetFn>(dlsym(RTLD_DEFAULT, "openblas_get_num_threads"));
  return f;
}
SetFn blas_set() {
  static SetFn f = reinterpret_cast<SetFn>(dlsym(RTLD_DEFAULT, "openblas_set_num_threads"));
  return f;
}

}  // namespace

int resolved_threads(const SolverOptions& options) {
  if (options.threads > 0) return options.threads > 256 ? 256 : options.threads;
  if (int n = env_threads("PM_THREADS")) return n;
  if (int n = env_threads("OPENBLAS_NUM_THREADS")) return n;
  unsigned hw = std::thread::hardware_concurrency();
  return hw == 0 ? 1 : static_cast<int>(hw > 256 ? 256 : hw);
}

int resolved_blas_threads(const SolverOptions& options) {
  return options.deterministic ? 1 : resolved_threads(options);
}

int blas_threads() {
  GetFn g = blas_get();
  return g ? g() : 0;
}

int set_blas_threads(int n) {
  GetFn g = blas_get();
  SetFn s = blas_set();
  if (!g || !s || n < 1) return 0;
  int previous = g();
  if (previous != n) s(n);
  return previous;
}

void parallel_for(int count, int threads, const std::function<void(int)>& body) {
  if (count <= 0) return;
  if (threads > count) threads = count;
  if (threads <= 1) {
    for (int i = 0; i < count; ++i) body(i);
    return;
  }
  std::vector<std::exception_ptr> errors(count);
  // Static interleaved assignment: thread t runs i = t, t + threads, ... (the results' placement
  // is by index, so the assignment never shows in the output).
  const unsigned long mpfr_bits = mpfr_thread_bits();  // the workers compute at the caller's
  auto run = [&](int t) {
    set_mpfr_thread_bits(mpfr_bits);
    for (int i = t; i < count; i += threads) {
      try {
        body(i);
      } catch (...) {
        errors[i] = std::current_exception();
      }
    }
  };
  std::vector<std::thread> pool;
  pool.reserve(threads - 1);
  for (int t = 1; t < threads; ++t) pool.emplace_back(run, t);
  run(0);
  for (auto& th : pool) th.join();
  for (auto& e : errors)
    if (e) std::rethrow_exception(e);
}

}  // namespace pm
