#include "app/floquet_record.h"

#include <cmath>
#include <cstdio>
#include <sstream>

#include "app/errors.h"
#include "app/output.h"
#include "unthrottled/mission/analysis_json.h"
#include "unthrottled/parallel/record.h"

namespace unthrottled {
namespace {

using parallel::RecordReader;
using parallel::RecordWriter;

void put_real(RecordWriter& w, const Eigen::MatrixXd& m) {
  w.i64(m.rows()).i64(m.cols());
  for (Eigen::Index i = 0; i < m.size(); ++i) w.f64(m.data()[i]);
}

void put_complex(RecordWriter& w, const Eigen::VectorXcd& v) {
  w.i64(v.size());
  for (Eigen::Index i = 0; i < v.size(); ++i) w.f64(v[i].real()).f64(v[i].imag());
}

Eigen::MatrixXd matrix(RecordReader& r) {
  const Eigen::Index rows = r.i64(), cols = r.i64();
  Eigen::MatrixXd m(rows, cols);
  for (Eigen::Index i = 0; i < m.size(); ++i) m.data()[i] = r.f64();
  return m;
}

Eigen::VectorXcd complex_vector(RecordReader& r) {
  Eigen::VectorXcd v(r.i64());
  for (Eigen::Index i = 0; i < v.size(); ++i) {
    const double re = r.f64();
    v[i] = {re, r.f64()};
  }
  return v;
}

}  // namespace

std::string floquet_record(const FloquetResult& r) {
  RecordWriter w;
  w.f64(r.nu_hz).f64(r.period).i64(static_cast<int>(r.model)).i64(static_cast<int>(r.method));
  w.i64(static_cast<int>(r.status)).boolean(r.orbit_exists).i64(static_cast<int>(r.orbit_search));
  w.i64(r.newton_iterations).i64(r.periods_integrated).f64(r.residual);
  put_real(w, r.orbit_point);
  put_real(w, r.peak_to_peak);
  put_real(w, r.orbit_mean);
  put_real(w, r.monodromy);
  put_complex(w, r.multipliers);
  put_complex(w, r.exponents);
  w.f64(r.max_abs_multiplier).boolean(r.stable).f64(r.hover_pz_offset);
  return w.take();
}

namespace {

void read_record(RecordReader& in, FloquetResult& r) {
  r.nu_hz = in.f64();
  r.period = in.f64();
  r.model = static_cast<PlantModel>(in.i64());
  r.method = static_cast<MonodromyMethod>(in.i64());
  r.status = static_cast<OrbitStatus>(in.i64());
  r.orbit_exists = in.boolean();
  r.orbit_search = static_cast<OrbitSearch>(in.i64());
  r.newton_iterations = static_cast<int>(in.i64());
  r.periods_integrated = static_cast<int>(in.i64());
  r.residual = in.f64();
  r.orbit_point = matrix(in);
  r.peak_to_peak = matrix(in);
  r.orbit_mean = matrix(in);
  r.monodromy = matrix(in);
  r.multipliers = complex_vector(in);
  r.exponents = complex_vector(in);
  r.max_abs_multiplier = in.f64();
  r.stable = in.boolean();
  r.hover_pz_offset = in.f64();
}

}  // namespace

FloquetResult floquet_from_record(std::string_view record) {
  RecordReader in(record);
  FloquetResult r;
  read_record(in, r);
  return r;
}

std::string spatial_floquet_record(const spatial::FloquetResult& r) {
  RecordWriter w;
  w.text(floquet_record(r)).i64(r.neutral_multipliers);
  put_complex(w, r.neutral);
  return w.take();
}

spatial::FloquetResult spatial_floquet_from_record(std::string_view record) {
  RecordReader in(record);
  spatial::FloquetResult r;
  RecordReader planar_in(in.text());
  read_record(planar_in, r);
  r.neutral_multipliers = static_cast<int>(in.i64());
  r.neutral = complex_vector(in);
  return r;
}

/// LO:HI:STEP -> LO, LO + STEP, ..., up to HI (inclusive within 1e-9 STEP).
std::vector<double> parse_sweep(const std::string& text) {
  const std::string what = "--sweep: '" + text + "' ";
  std::vector<double> parts;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ':')) {
    std::size_t used = 0;
    double value = 0.0;
    try {
      value = std::stod(item, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used == 0 || used != item.size() || !std::isfinite(value))
      throw CliError(what + "is not LO:HI:STEP (numbers in Hz)");
    parts.push_back(value);
  }
  if (parts.size() != 3) throw CliError(what + "is not LO:HI:STEP (numbers in Hz)");
  const double lo = parts[0], hi = parts[1], step = parts[2];
  if (!(lo > 0.0)) throw CliError(what + "needs LO > 0 Hz");
  if (!(hi >= lo)) throw CliError(what + "needs HI >= LO");
  if (!(step > 0.0)) throw CliError(what + "needs STEP > 0 Hz");
  const double count = std::floor((hi - lo) / step + 1e-9) + 1.0;
  if (count > 1e5) throw CliError(what + "gives more than 100000 frequencies");
  std::vector<double> nu;
  for (long k = 0; k < static_cast<long>(count); ++k) {
    // Round to 12 significant digits so 0.3 + 7 * 0.01 prints as 0.37.
    char text_nu[32];
    std::snprintf(text_nu, sizeof text_nu, "%.12g", lo + k * step);
    nu.push_back(std::stod(text_nu));
  }
  return nu;
}

std::string sweep_csv(const std::vector<FloquetResult>& results) {
  Eigen::Index n = 0;
  for (const auto& r : results) n = std::max(n, r.multipliers.size());
  std::string csv = "nu_hz,orbit_exists,status,max_abs_multiplier,stable,hover_pz_offset_m";
  for (Eigen::Index i = 1; i <= n; ++i) {
    const std::string k = std::to_string(i);
    csv += ",mu" + k + "_re,mu" + k + "_im,mu" + k + "_abs";
  }
  csv += "\n";
  for (const auto& r : results) {
    csv += number_text(r.nu_hz) + "," + (r.orbit_exists ? "1" : "0") + "," + to_string(r.status);
    if (r.orbit_exists) {
      csv += "," + number_text(r.max_abs_multiplier) + "," + (r.stable ? "1" : "0") + "," +
             number_text(r.hover_pz_offset);
      for (Eigen::Index i = 0; i < n; ++i)
        csv += "," + number_text(r.multipliers[i].real()) + "," +
               number_text(r.multipliers[i].imag()) + "," + number_text(std::abs(r.multipliers[i]));
    } else {
      csv += ",,,";
      for (Eigen::Index i = 0; i < n; ++i) csv += ",,,";
    }
    csv += "\n";
  }
  return csv;
}

void print_sweep(const std::string& scenario_name, PlantModel model, MonodromyMethod method,
                 int steps_per_period, const std::vector<FloquetResult>& results, const std::string& out) {
  const FloquetSweepSummary sum = summarize_sweep(results);
  const double lowest = sum.lowest_nu_with_orbit_hz, threshold = sum.orbit_for_all_nu_from_hz;
  const int exists = sum.with_orbit, stable = sum.stable;
  std::printf("Floquet sweep of %s (%s model, monodromy by %s), %zu frequencies %g..%g Hz, %d RK4 steps per period\n",
              scenario_name.c_str(), to_string(model), to_string(method), results.size(),
              results.front().nu_hz, results.back().nu_hz, steps_per_period);
  std::printf("%10s %-15s %14s %8s %16s\n", "nu [Hz]", "orbit", "max |mu|", "stable", "pz offset [m]");
  for (const auto& r : results) {
    if (r.orbit_exists)
      std::printf("%10.4g %-15s %14.8f %8s %+16.6g\n", r.nu_hz, "found", r.max_abs_multiplier,
                  r.stable ? "yes" : "no", r.hover_pz_offset);
    else
      std::printf("%10.4g %-15s %14s %8s %16s\n", r.nu_hz, to_string(r.status), "-", "-", "-");
  }
  std::printf("\n%d of %zu frequencies have a periodic orbit, %d of them stable\n", exists,
              results.size(), stable);
  if (std::isnan(lowest)) std::printf("no swept frequency has a periodic orbit\n");
  else std::printf("lowest nu with a periodic orbit: %g Hz\n", lowest);
  if (!std::isnan(threshold) && threshold != lowest)
    std::printf("every swept nu from %g Hz up has a periodic orbit\n", threshold);
  if (!out.empty()) std::printf("wrote %s\n", out.c_str());
}

}  // namespace unthrottled
