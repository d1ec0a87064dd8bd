// What a run says about the binary that made it (scenarios/writers/summary_writer.cpp,
// app/cli/main.cpp): the SIMD instruction set it was compiled for, in summary.json and --version,
// so that a timing can be traced to a native or a portable build.
#include <doctest/doctest.h>

#include "kernels/simd.hpp"
#include "support/command.hpp"

TEST_CASE("summary.json and --version name the build's SIMD level and the pair batch width") {
  const auto s = sph::test::run_summary("run still-drop --dim 2 --set t_end=1e-5", "build-info");
  // The test binary is compiled with the same flags as sphdrop, so it knows the level to expect.
  CHECK(s["build"]["simd"].get<std::string>() == sph::kernels::simd_instruction_set());
  CHECK(s["build"]["pair_batch_lanes"].get<int>() == sph::kernels::batch_lanes);
  const auto r = sph::test::sphdrop("--version");
  CHECK(r.exit_code == 0);
  CHECK(r.out.find(std::string("SIMD: ") + sph::kernels::simd_instruction_set()) != std::string::npos);
}
