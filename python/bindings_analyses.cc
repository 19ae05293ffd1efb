// The analyses: hover LQR, Floquet multipliers (one frequency or a parallel sweep) and
// controllability, as the JSON the CLI prints; planar or spatial scenarios.
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "bindings_results.h"
#include "unthrottled/mission/analysis_json.h"
#include "unthrottled/mission/spatial_analysis_json.h"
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

struct SpatialFloquetArgs {
  spatial::FloquetOptions options;
  spatial::FlightSetup setup;
  PlantModel model;
};

// As the CLI's `floquet` on a spatial scenario: central differences and the transient orbit
// only ("" takes them).
SpatialFloquetArgs spatial_floquet_args(Scenario s, double nu_hz, const std::string& method,
                                        const std::string& model, const std::string& orbit) {
  SpatialFloquetArgs a;
  if (!method.empty() && method != "central")
    throw py::value_error("method: the spatial floquet has central differences only, not '" + method + "'");
  if (!orbit.empty() && orbit != "transient")
    throw py::value_error("orbit: the spatial floquet finds the orbit by transient integration only, not '" + orbit + "'");
  if (!parse_plant_model(model, &a.model))
    throw py::value_error("model: '" + model + "' is not one of full, averaged, actuator");
  if (!(nu_hz >= 0.0 && std::isfinite(nu_hz))) throw py::value_error("nu_hz: must be > 0 (0: the scenario's)");
  a.options.steps_per_period = std::max(8, static_cast<int>(std::lround(s.period() / s.step)));
  if (nu_hz > 0.0) s.controller.nu_hz = nu_hz;
  a.setup = scenario_spatial_hover(s, a.model);
  if (a.setup.integral)
    throw py::value_error(s.file + ": controller.integral: floquet of the spatial law has no integral action yet");
  return a;
}

std::string or_default(const std::string& word, const char* fallback) { return word.empty() ? fallback : word; }

void check_frequencies(const std::vector<double>& nu) {
  for (double f : nu)
    if (!(f > 0.0 && std::isfinite(f))) throw py::value_error("nu_hz: every frequency must be > 0");
}

}  // namespace

void bind_analyses(py::module_& m) {
  m.def("lqr", [](const Scenario& s) {
    if (s.spatial) return to_python(spatial_lqr_json(s.spatial->vehicle, scenario_spatial_lqr(s)));
    return to_python(lqr_json(scenario_lqr(s)));
  });
  m.def("controllability", [](const Scenario& s) {
    if (s.spatial)
      return to_python(spatial_controllability_json(s, spatial::controllability_report(s.spatial->vehicle)));
    return to_python(controllability_json(s, controllability_report(s.vehicle, s.controller.thrust_factor_model)));
  });
  m.def("floquet",
        [](const Scenario& s, double nu_hz, const std::string& method, const std::string& model,
           const std::string& orbit) {
          if (s.spatial) {
            const SpatialFloquetArgs a = spatial_floquet_args(s, nu_hz, method, model, orbit);
            spatial::FloquetResult r;
            {
              py::gil_scoped_release release;
              r = spatial::floquet_analysis(a.setup, a.options);
            }
            return to_python(spatial_floquet_json(r));
          }
          const FloquetArgs a = floquet_args(s, nu_hz, or_default(method, "variational"), model,
                                             or_default(orbit, "newton"));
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
          if (s.spatial) {
            const SpatialFloquetArgs a = spatial_floquet_args(s, 0.0, method, model, orbit);
            check_frequencies(nu);
            std::vector<spatial::FloquetResult> results(nu.size());
            {
              py::gil_scoped_release release;
              parallel::for_each_item(static_cast<std::int64_t>(nu.size()), threads, [&](std::int64_t i) {
                const auto k = static_cast<std::size_t>(i);
                results[k] = spatial::floquet_at_frequency(a.setup, nu[k], a.options);
              });
            }
            return to_python(spatial_floquet_sweep_json(s, a.model, a.options.steps_per_period, results));
          }
          const FloquetArgs a = floquet_args(s, 0.0, or_default(method, "variational"), model,
                                             or_default(orbit, "newton"));
          check_frequencies(nu);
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
