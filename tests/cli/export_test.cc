// `unthrottled export`: the four files of a law, and one-line errors without partial output.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "test_support.h"

namespace unthrottled {
namespace {

TEST(AppExport, WritesHeaderSourceExampleAndReadmeAtTheControlRate) {
  testing::TempDir dir;
  const std::string out = (dir / "law").string();
  const auto r = testing::run_unthrottled("export scenarios/paper_landing.yaml --out " + out);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  for (const char* f : {"unthrottled_law.h", "unthrottled_law.c", "main.c", "README.md"})
    EXPECT_TRUE(std::filesystem::exists(out + "/" + f)) << f;
  // No controller.rate_hz: the RK4 step rate, 3 Hz x 200 steps per period.
  EXPECT_NE(testing::read_file(out + "/unthrottled_law.h").find("#define UT_CONTROL_RATE_HZ 600.0"),
            std::string::npos);
  EXPECT_NE(testing::read_file(out + "/unthrottled_law.h").find("typedef double ut_real;"),
            std::string::npos);
}

TEST(AppExport, BesselFactorIsRefusedInOneLineWithoutOutput) {
  testing::TempDir dir;
  std::string text = testing::read_file(testing::kSource + "/scenarios/hover.yaml");
  text.replace(text.find("thrust_factor: paper"), 20, "thrust_factor: bessel");
  std::ofstream(dir / "bessel.yaml") << text;
  const std::string out = (dir / "law").string();
  const auto r = testing::run_unthrottled("export " + (dir / "bessel.yaml").string() + " --out " + out);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("bessel is not exportable"), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find('\n'), r.output.size() - 1) << r.output;
  EXPECT_FALSE(std::filesystem::exists(out));
}

}  // namespace
}  // namespace unthrottled
