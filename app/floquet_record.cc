#include "app/floquet_record.h"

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

}  // namespace unthrottled
