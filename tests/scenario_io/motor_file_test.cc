// The RASP .eng loader on the three real files of data/motors and on a table of
// malformed variants.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <numbers>
#include <nlohmann/json.hpp>

#include "unthrottled/scenario/input_error.h"
#include "unthrottled/scenario/motor_file.h"
#include "unthrottled/sim/motor.h"
#include "unthrottled/sim/thrust_factor.h"
#include "motor_test_support.h"
#include "test_support.h"

namespace unthrottled {
namespace {
using unthrottled::testing::data_motor;
using unthrottled::testing::run_unthrottled;
using unthrottled::testing::write_temp;

// Stated values: the manufacturers' figures in data/motors/README.md (G25 ~117 N s over
// 5.3 s, G35 ~124 N s over 4.0 s) and the F27 file's ThrustCurveTool metadata (@TI 49.5446
// N s, @Tb 2.049 s, @ThAvg 24.1799 N, @ThMax 36.2491 N). All are compared within 1 %: the
// README values are rounded to 3 digits, and the F27 metadata describe the 1001-point
// measurement of which the file is a 32-point, smoothed (@Sm 5) reduction, so its peak is
// 0.8 % lower than @ThMax.
TEST(MotorFile, ShippedFilesLoadWithStatedImpulseAndBurnTime) {
  const ThrustCurve g25 = load_motor(data_motor("AeroTech_G25.eng"));
  EXPECT_EQ(g25.name, "G25");
  EXPECT_EQ(g25.manufacturer, "AeroTech");
  EXPECT_DOUBLE_EQ(g25.diameter, 0.029);
  EXPECT_DOUBLE_EQ(g25.length, 0.124);
  EXPECT_EQ(g25.delays, (std::vector<double>{5, 10, 15}));
  EXPECT_EQ(g25.points.size(), 32u);
  EXPECT_DOUBLE_EQ(g25.propellant_mass, 0.0625);
  EXPECT_DOUBLE_EQ(g25.loaded_mass, 0.1197);
  EXPECT_NEAR(total_impulse(g25), 117.0, 0.01 * 117.0);
  EXPECT_NEAR(burn_time(g25), 5.3, 0.01 * 5.3);
  EXPECT_EQ(impulse_class(total_impulse(g25)), 'G');

  const ThrustCurve g35 = load_motor(data_motor("Ellis_G35.eng"));
  EXPECT_EQ(g35.name, "G35EM");
  EXPECT_EQ(g35.manufacturer, "Ellis_Mountain");
  EXPECT_EQ(g35.delays, (std::vector<double>{6, 10}));
  EXPECT_EQ(g35.points.size(), 7u);
  EXPECT_NEAR(total_impulse(g35), 124.0, 0.01 * 124.0);
  EXPECT_NEAR(burn_time(g35), 4.0, 0.01 * 4.0);
  EXPECT_NEAR(peak_thrust(g35).thrust, 57.55, 1e-12);
  EXPECT_EQ(impulse_class(total_impulse(g35)), 'G');

  const ThrustCurve f27 = load_motor(data_motor("AeroTech_F27.eng"));
  EXPECT_EQ(f27.name, "F27");
  EXPECT_EQ(f27.delays, (std::vector<double>{4, 8}));  // written "4,8"
  EXPECT_EQ(f27.points.size(), 32u);
  EXPECT_EQ(f27.points.front().time, 0.0);  // explicit first point, no implicit one
  EXPECT_EQ(curve_knots(f27).size(), 32u);
  EXPECT_NEAR(total_impulse(f27), 49.5446, 0.01 * 49.5446);
  // @Tb is the certification burn time (thrust >= 5 % of peak), not the last point (2.425 s).
  const TimeInterval burn = thrust_above_fraction_of_peak(f27, 0.05);
  EXPECT_NEAR(burn.duration(), 2.049, 0.01 * 2.049);
  EXPECT_NEAR((impulse_at(f27, burn.end) - impulse_at(f27, burn.start)) / burn.duration(),
              24.1799, 0.01 * 24.1799);
  EXPECT_NEAR(peak_thrust(f27).thrust, 36.2491, 0.01 * 36.2491);
  EXPECT_EQ(impulse_class(total_impulse(f27)), 'F');
}

TEST(MotorFile, MassAtBurnoutIsLoadedMinusPropellant) {
  for (const char* file : {"AeroTech_G25.eng", "Ellis_G35.eng", "AeroTech_F27.eng"}) {
    const ThrustCurve c = load_motor(data_motor(file));
    EXPECT_NEAR(mass_at(c, c.loaded_mass, burn_time(c)), c.loaded_mass - c.propellant_mass, 1e-9)
        << file;
    EXPECT_NEAR(mass_at(c, 3.0, burn_time(c)), 3.0 - c.propellant_mass, 1e-9) << file;
  }
}

TEST(MotorFile, HoverIntervalsOfRealCurvesAgreeWithDenseSampling) {
  // Independent of the root solve: on a 1e-5 s grid, a sample is inside an interval exactly
  // when 1 < T/W < r there. Samples within 1e-9 s of an interval end are skipped (the ratio
  // there equals a bound to rounding); 3.0 and 3.72 kg are the paper vehicle and one sized
  // so the G25 plateau sits in the band.
  const double r = max_thrust_to_weight(30.0 * std::numbers::pi / 180.0, ThrustFactorModel::kPaper);
  for (const char* file : {"AeroTech_G25.eng", "Ellis_G35.eng", "AeroTech_F27.eng"}) {
    const ThrustCurve c = load_motor(data_motor(file));
    for (double mass : {3.0, 3.72}) {
      const auto hover = thrust_to_weight_intervals(c, mass, 9.81, 1.0, r);
      // One table for the whole grid; m(t) = m0 - m_prop I(t) / I_total by its definition.
      const CurveTable table(c);
      auto thrust_to_weight = [&](double t) {
        const double m = mass - c.propellant_mass * table.impulse(t) / table.total_impulse();
        return table.thrust(t) / (m * 9.81);
      };
      const int n = static_cast<int>(burn_time(c) / 1e-5);
      int mismatches = 0;
      for (int i = 0; i <= n; ++i) {
        const double t = burn_time(c) * i / n;
        bool inside = false, near_end = false;
        for (const TimeInterval& h : hover) {
          inside = inside || (t > h.start && t < h.end);
          near_end = near_end || std::abs(t - h.start) < 1e-9 || std::abs(t - h.end) < 1e-9;
        }
        if (near_end) continue;
        const double tw = thrust_to_weight(t);
        if (inside != (tw > 1.0 && tw < r)) ++mismatches;
      }
      EXPECT_EQ(mismatches, 0) << file << " at " << mass << " kg";
      const RatioRange range = thrust_to_weight_range(c, mass, 9.81, {0.0, burn_time(c)});
      EXPECT_EQ(range.min, 0.0);  // burnout
      EXPECT_NEAR(range.max, peak_thrust(c).thrust / (mass_at(c, mass, peak_thrust(c).time) * 9.81),
                  1e-12);  // at the peak knot: the mass falls < 2 % over these burns
    }
  }
}

TEST(MotorFile, LenientWhereRealFilesAre) {
  // Several motors, CRLF, tabs, blanks, a comment after data, `P` and `0` delays.
  const std::string text =
      "; two motors\r\n"
      "A1 18 70 0 0.003 0.010 Maker\r\n"
      "  0.1\t5.0 \r\n"
      "0.2 0 ; burnout\r\n"
      "\r\n"
      "B2 24 95 P 0.012 0.030 Other \r\n"
      "0.0 3\r\n"
      "0.5 8\r\n"
      "1.0 0\r\n";
  const std::string path = write_temp("two.eng", text);
  const std::vector<ThrustCurve> motors = read_motor_file(path);
  ASSERT_EQ(motors.size(), 2u);
  EXPECT_EQ(motors[0].delays, (std::vector<double>{0}));
  EXPECT_FALSE(motors[0].plugged);
  EXPECT_TRUE(motors[1].plugged);
  EXPECT_TRUE(motors[1].delays.empty());
  EXPECT_EQ(motors[1].manufacturer, "Other");
  EXPECT_EQ(load_motor(path).name, "A1");
  EXPECT_EQ(load_motor(path, "B2").name, "B2");
  EXPECT_EQ(load_motor(path, "b2").name, "B2");
  EXPECT_NEAR(total_impulse(load_motor(path, "B2")), 0.5 * (3 + 8) * 0.5 + 0.5 * 8 * 0.5, 1e-12);
  try {
    load_motor(path, "C3");
    FAIL() << "unknown motor accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("A1, B2"), std::string::npos) << e.what();
  }
}

struct Malformed {
  const char* name;
  const char* text;
  int line;
  const char* what;
};

TEST(MotorFile, MalformedVariantsAreRejectedWithTheirLine) {
  const std::vector<Malformed> table = {
      {"missing_header", "; no header\n0.1 10\n0.2 0\n", 2, "before a motor header"},
      {"empty", "; only a comment\n", 1, "no motor header"},
      {"six_header_fields", "G99 29 124 5-10 0.06 0.12\n0.1 10\n0.2 0\n", 1, "6 fields"},
      {"eight_header_fields", "G99 29 124 5-10 0.06 0.12 Maker Extra\n0.1 10\n0.2 0\n", 1,
       "8 fields"},
      {"non_numeric_length", "G99 29 12x4 5-10 0.06 0.12 Maker\n0.1 10\n0.2 0\n", 1,
       "length '12x4' is not a number"},
      {"non_numeric_mass", "G99 29 124 5-10 0.06 heavy Maker\n0.1 10\n0.2 0\n", 1,
       "total mass 'heavy'"},
      {"non_numeric_delay", "G99 29 124 5-x 0.06 0.12 Maker\n0.1 10\n0.2 0\n", 1, "delay 'x'"},
      {"propellant_over_total", "G99 29 124 5 0.2 0.12 Maker\n0.1 10\n0.2 0\n", 1,
       "exceeds the total mass"},
      {"non_numeric_thrust", "G99 29 124 5-10 0.06 0.12 Maker\n0.1 10\n0.2 1O\n0.3 0\n", 3,
       "thrust '1O' is not a number"},
      {"non_numeric_time", "G99 29 124 5-10 0.06 0.12 Maker\n0.1 10\nO.2 8\n0.3 0\n", 3,
       "time 'O.2' is not a number"},
      {"three_fields_point", "G99 29 124 5-10 0.06 0.12 Maker\n0.1 10 3\n0.2 0\n", 2,
       "expected 'time thrust'"},
      {"repeated_time", "G99 29 124 5-10 0.06 0.12 Maker\n0.1 10\n0.1 12\n0.3 0\n", 3,
       "not after the previous"},
      {"decreasing_time", "G99 29 124 5-10 0.06 0.12 Maker\n0.1 10\n0.2 12\n0.15 8\n0.3 0\n", 4,
       "not after the previous"},
      {"negative_time", "G99 29 124 5-10 0.06 0.12 Maker\n-0.1 10\n0.3 0\n", 2, "negative"},
      {"negative_thrust", "G99 29 124 5-10 0.06 0.12 Maker\n0.1 10\n0.2 -1\n0.3 0\n", 3,
       "thrust -1 N is negative"},
      {"last_thrust_not_zero", "G99 29 124 5-10 0.06 0.12 Maker\n0.1 10\n0.2 12\n0.3 1.5\n", 4,
       "must be 0 (burnout), found 1.5 N"},
      {"first_of_two_not_burnt_out",
       "G99 29 124 5-10 0.06 0.12 Maker\n0.1 10\n0.3 1.5\n; next\nH1 29 124 5 0.06 0.12 M\n"
       "0.1 10\n0.2 0\n",
       3, "motor 'G99' must be 0"},
      {"header_without_points", "G99 29 124 5-10 0.06 0.12 Maker\nH1 29 124 5 0.06 0.12 M\n0.1 1\n"
       "0.2 0\n", 1, "has no thrust points"},
      {"crlf_error_line", "; c\r\n;\r\nG99 29 124 5 0.06 0.12 Maker\r\n0.1 10\r\n0.2 -3\r\n0.3 0\r\n",
       5, "negative"},
  };
  for (const Malformed& m : table) {
    const std::string path = write_temp(std::string(m.name) + ".eng", m.text);
    const std::string prefix = path + ":" + std::to_string(m.line) + ": ";
    try {
      read_motor_file(path);
      ADD_FAILURE() << m.name << " was accepted";
    } catch (const InputError& e) {
      const std::string what = e.what();
      EXPECT_EQ(what.rfind(prefix, 0), 0u) << m.name << ": " << what;
      EXPECT_NE(what.find(m.what), std::string::npos) << m.name << ": " << what;
    }
    // The CLI turns it into one line and exit code 2.
    const auto r = run_unthrottled("motor '" + path + "'");
    EXPECT_EQ(r.exit_code, 2) << m.name << ": " << r.output;
    EXPECT_NE(r.output.find(prefix), std::string::npos) << m.name << ": " << r.output;
  }
}

}  // namespace
}  // namespace unthrottled
