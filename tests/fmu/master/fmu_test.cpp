#include "fmu.hpp"
#include "temp_dir.hpp"
#include "zip_archive.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

using namespace aerowrench::cosim;

TEST(FileUri, PercentEncodesEverythingButUnreservedAndSlash) {
  EXPECT_EQ(file_uri("/tmp/a b/r%s/ü"), "file:///tmp/a%20b/r%25s/%C3%BC");
  EXPECT_EQ(file_uri("/x/y-z_1.~"), "file:///x/y-z_1.~");
}

TEST(ZipArchive, ExtractsTheTestFmu) {
  TempDir dir;
  EXPECT_TRUE(is_zip_file(AW_TEST_FMU));
  extract_zip(AW_TEST_FMU, dir.path());
  EXPECT_TRUE(std::filesystem::is_regular_file(dir.path() / "modelDescription.xml"));
  EXPECT_TRUE(std::filesystem::is_regular_file(dir.path() / "binaries/linux64/AwTestLag.so"));
  EXPECT_FALSE(is_zip_file(dir.path() / "modelDescription.xml"));
  EXPECT_THROW(extract_zip(dir.path() / "modelDescription.xml", dir.path() / "x"),
               std::runtime_error);
}

TEST(TempDir, IsRemovedWithItsContents) {
  std::filesystem::path kept;
  {
    TempDir dir("aw-test-");
    kept = dir.path();
    std::ofstream(kept / "f") << "x";
    EXPECT_TRUE(std::filesystem::is_directory(kept));
  }
  EXPECT_FALSE(std::filesystem::exists(kept));
}

// The call sequence on one instance: instantiate, set a parameter, initialise, step, read.
TEST(FmuInstance, StepsTheTestFmuExactly) {
  auto fmu = std::make_shared<Fmu>(AW_TEST_FMU);
  EXPECT_EQ(fmu->model().co_simulation.model_identifier, "AwTestLag");
  EXPECT_EQ(fmu->resource_uri().rfind("file:///", 0), 0u);
  FmuInstance lag(fmu, "lag", LogOptions{});
  lag.setup_experiment(0.0, 1.0);
  const fmi2ValueReference u = 0, y = 1, tau = 3, steps = 6, mode = 8;
  const double tau_value = 0.25, u_value = 2.0;
  lag.set_real(&tau, 1, &tau_value);
  lag.set_real(&u, 1, &u_value);
  lag.enter_initialization_mode();
  lag.exit_initialization_mode();
  for (int k = 0; k < 4; ++k) lag.do_step(0.1 * k, 0.1);
  double y_value = 0.0;
  int steps_value = 0;
  lag.get_real(&y, 1, &y_value);
  lag.get_integer(&steps, 1, &steps_value);
  EXPECT_NEAR(y_value, 2.0 * (1.0 - std::exp(-0.4 / 0.25)), 1e-14);
  EXPECT_EQ(steps_value, 4);
  EXPECT_EQ(lag.get_string(mode), "lag");
  lag.terminate();
}

TEST(FmuInstance, ErrorStatusThrowsWithTheLoggedMessage) {
  auto fmu = std::make_shared<Fmu>(AW_TEST_FMU);
  FmuInstance lag(fmu, "lag", LogOptions{});
  const fmi2ValueReference tau = 3;
  const double bad = -1.0;
  try {
    lag.set_real(&tau, 1, &bad);
    FAIL() << "no exception";
  } catch (const FmuCallError& e) {
    EXPECT_EQ(e.status(), fmi2Error);
    EXPECT_STREQ(e.what(), "lag: fmi2SetReal returned fmi2Error: tau must be > 0, got -1");
  }
}

TEST(Fmu, MissingOrBrokenFilesAreReported) {
  EXPECT_THROW(Fmu("/nonexistent.fmu"), std::runtime_error);
  try {
    Fmu fmu(AW_TEST_SSP);
    FAIL() << "an .ssp is not an FMU";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("has no modelDescription.xml"), std::string::npos);
  }
}
