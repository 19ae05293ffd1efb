// The analyses: hover LQR, Floquet multipliers (one frequency or a parallel sweep) and
// controllability, as the JSON the CLI prints.
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "bindings_results.h"
#include "unthrottled/mission/analysis_json.h"
#include "unthrottled/parallel/worker_pool.h"
#include "unthrottled/scenario/setup.h"

namespace unthrottled::python {
namespace {

struct FloquetArgs {
  FloquetOptions options;
  FlightSetup setup;
  PlantModel model;
};

// As the CLI's `floquet`: the scenario's setpoint held as hover, its RK4 steps per period.
FloquetArgs floquet_args(Scenario s, double nu_hz, const std::string& method,
                         const std::string& model, const std::string& orbit) {
  FloquetArgs a;
  if (!parse_monodromy_method(method, &a.options.method))
    throw py::value_error("method: '" + method + "' is not one of paper, central, variational");
  if (!parse_orbit_search(orbit, &a.options.orbit_search))
    throw py::value_error("orbit: '" + orbit + "' is not one of newton, transient");
  if (!parse_plant_model(model, &a.model))
    throw py::value_error("model: '" + model + "' is not one of full, averaged, actuator");
  if (!(nu_hz >= 0.0 && std::isfinite(nu_hz))) throw py::value_error("nu_hz: must be > 0 (0: the scenario's)");
  a.options.steps_per_period = std::max(8, static_cast<int>(std::lround(s.period() / s.step)));
  s.setpoint = hover_setpoint(s.setpoint);
  if (nu_hz > 0.0) s.controller.nu_hz = nu_hz;
  a.setup = scenario_flight(s, a.model, scenario_law(s, gain_matrix(scenario_lqr(s))));
  return a;
}

}  // namespace

void bind_analyses(py::module_& m) {
  m.def("lqr", [](const Scenario& s) {
    if (s.spatial) return to_python(spatial_lqr_json(s.spatial->vehicle, scenario_spatial_lqr(s)));
    return to_python(lqr_json(scenario_lqr(s)));
  });
  m.def("controllability", [](const Scenario& s) {
    require_planar(s, "controllability");
    return to_python(controllability_json(s, controllability_report(s.vehicle, s.controller.thrust_factor_model)));
  });
  m.def("floquet",
        [](const Scenario& s, double nu_hz, const std::string& method, const std::string& model,
           const std::string& orbit) {
          require_planar(s, "floquet");
          const FloquetArgs a = floquet_args(s, nu_hz, method, model, orbit);
          FloquetResult r;
          {
            py::gil_scoped_release release;
            r = floquet_analysis(a.setup, a.options);
          }
          return to_python(floquet_json(r));
        });
  m.def("floquet_sweep",
        [](const Scenario& s, const std::vector<double>& nu, const std::string& method,
           const std::string& model, const std::string& orbit, int threads) {
          require_planar(s, "floquet");
          const FloquetArgs a = floquet_args(s, 0.0, method, model, orbit);
          for (double f : nu)
            if (!(f > 0.0 && std::isfinite(f))) throw py::value_error("nu_hz: every frequency must be > 0");
          std::vector<FloquetResult> results(nu.size());
          {
            py::gil_scoped_release release;
            parallel::for_each_item(static_cast<std::int64_t>(nu.size()), threads, [&](std::int64_t i) {
              const auto k = static_cast<std::size_t>(i);
              FlightSetup at = a.setup;
              at.law.omega = 2.0 * std::numbers::pi * nu[k];
              results[k] = floquet_analysis(at, a.options);
              results[k].nu_hz = nu[k];
            });
          }
          return to_python(floquet_sweep_json(s, a.model, a.options, results));
        });
}

}  // namespace unthrottled::python
