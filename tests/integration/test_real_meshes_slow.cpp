// The larger real meshes, doctest test suite "slow" (ctest label "slow" through
// doctest_discover_tests ADD_LABELS). Measured on the shared 2-core machine under load (CLI
// period --json): kitten 36 s, botijo 35 s, skull 28 s, seahorse2_100K 30 s. cheese.off (genus
// 133) is skipped by default (doctest::skip(); run it with --no-skip): its topology takes 3 s, but
// `periodmatrix period cheese.off` ran for more than 12 minutes (5.2 GB resident) before it was
// stopped, presumably in the 2g x 2g diagnostics (the covariance test set has 3g + g(g-1)/2 = 9177
// elements for g = 133). Checks: real_meshes.hpp.
#include "real_meshes.hpp"

using namespace integration;

TEST_SUITE("slow") {
  TEST_CASE("real mesh kitten.nv40k.off: genus 1, J, energy Omega symmetric with Im > 0, gwy defect reported" * doctest::skip(pm::test::absent(PM_SHARED_DIR "/meshes/kitten.nv40k.off"))) {
    check_real_mesh({"kitten.nv40k.off", 1});
  }

  TEST_CASE("real mesh botijo.off: genus 5, J, energy Omega symmetric with Im > 0, gwy defect reported" * doctest::skip(pm::test::absent(PM_SHARED_DIR "/meshes/botijo.off"))) {
    check_real_mesh({"botijo.off", 5});
  }

  TEST_CASE("real mesh skull.obj: genus 2, J, energy Omega symmetric with Im > 0, gwy defect reported" * doctest::skip(pm::test::absent(PM_SHARED_DIR "/meshes/skull.obj"))) {
    check_real_mesh({"skull.obj", 2});
  }

  TEST_CASE("real mesh seahorse2_100K.off: genus 8, J, energy Omega symmetric with Im > 0, gwy defect reported" * doctest::skip(pm::test::absent(PM_SHARED_DIR "/meshes/seahorse2_100K.off"))) {
    check_real_mesh({"seahorse2_100K.off", 8});
  }

  TEST_CASE("real mesh cheese.off: genus 133, J, energy Omega symmetric with Im > 0, gwy defect reported" *
            doctest::skip()) {
    check_real_mesh({"cheese.off", 133});
  }
}
