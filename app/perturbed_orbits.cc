#include "app/perturbed_orbits.h"

#include <stdexcept>
#include <vector>

#include "app/output.h"
#include "unthrottled/analysis/periodic_orbit.h"
#include "unthrottled/controller/closed_loop.h"
#include "unthrottled/controller/integral_action.h"

namespace unthrottled {
namespace {

template <class System>
std::string orbits_csv(const System& system, const FloquetResult& r, const PeriodGrid& grid,
                       int periods, double eps, const std::string& header) {
  using Vector = typename System::Vector;
  const Vector point = r.orbit_point;
  std::string csv = header;
  for (int orbit = 0; orbit <= System::kDim; ++orbit) {
    Vector x = point;
    if (orbit > 0) x[orbit - 1] += eps * r.peak_to_peak[orbit - 1];
    std::vector<Vector> samples;
    for (int k = 0; k < periods; ++k) {
      const Vector end = stroboscopic_map(system, grid, x, &samples);
      for (int j = 0; j < grid.steps; ++j) {
        csv += std::to_string(orbit) + "," + number_text((k * grid.steps + j) * grid.step());
        for (int c = 0; c < System::kDim; ++c) csv += "," + number_text(samples[j][c]);
        csv += "\n";
      }
      x = end;
    }
    csv += std::to_string(orbit) + "," + number_text(periods * grid.period);
    for (int c = 0; c < System::kDim; ++c) csv += "," + number_text(x[c]);
    csv += "\n";
  }
  return csv;
}

}  // namespace

std::string perturbed_orbits_csv(const FlightSetup& setup, const FloquetResult& r,
                                 int steps_per_period, int periods, double eps) {
  if (setup.model != PlantModel::kFull)
    throw std::invalid_argument("perturbed orbits: full model only");
  if (!r.orbit_exists) throw std::invalid_argument("perturbed orbits: no periodic orbit");
  if (periods < 1) throw std::invalid_argument("perturbed orbits: periods must be >= 1");
  const PeriodGrid grid{r.period, steps_per_period};
  std::string header = "orbit,t";
  for (const char* name : kStateNames) header += std::string(",") + name;
  if (setup.integral) {
    const IntegralClosedLoop loop{setup.plant, setup.law, setup.reference, *setup.integral};
    return orbits_csv(loop, r, grid, periods, eps, header + ",xi_px,xi_pz\n");
  }
  return orbits_csv(full_closed_loop(setup), r, grid, periods, eps, header + "\n");
}

}  // namespace unthrottled
