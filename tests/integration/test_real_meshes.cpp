// Real closed meshes of /work/shared/meshes through the whole pipeline (checks: real_meshes.hpp;
// each skips with a message when the file is absent). Measured on the shared 2-core machine under
// load (CLI period --json): eight 0.5 s, elephant 1.4 s, rocker-arm 3.6 s, fertility 14 s, boot 15 s.
// The slow ones (about 30 s or more each) are in test_real_meshes_slow.cpp, test suite "slow".
#include "real_meshes.hpp"

using namespace integration;

TEST_CASE("real mesh eight.off: genus 2, J, energy Omega symmetric with Im > 0, gwy defect reported" * doctest::skip(pm::test::absent(PM_SHARED_DIR "/meshes/eight.off"))) {
  check_real_mesh({"eight.off", 2});
}

TEST_CASE("real mesh elephant.off: genus 3, J, energy Omega symmetric with Im > 0, gwy defect reported" * doctest::skip(pm::test::absent(PM_SHARED_DIR "/meshes/elephant.off"))) {
  check_real_mesh({"elephant.off", 3});
}

TEST_CASE("real mesh rocker-arm.obj: genus 1, J, energy Omega symmetric with Im > 0, gwy defect reported" * doctest::skip(pm::test::absent(PM_SHARED_DIR "/meshes/rocker-arm.obj"))) {
  check_real_mesh({"rocker-arm.obj", 1});
}

TEST_CASE("real mesh fertility.off: genus 4, J, energy Omega symmetric with Im > 0, gwy defect reported" * doctest::skip(pm::test::absent(PM_SHARED_DIR "/meshes/fertility.off"))) {
  check_real_mesh({"fertility.off", 4});
}

TEST_CASE("real mesh boot.obj: genus 12, J, energy Omega symmetric with Im > 0, gwy defect reported" * doctest::skip(pm::test::absent(PM_SHARED_DIR "/meshes/boot.obj"))) {
  check_real_mesh({"boot.obj", 12});
}
