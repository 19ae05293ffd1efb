// The C++ extension unthrottled._core: scenario loading, planning, flights, comparison and
// the analyses, each returning plain dicts and numpy arrays that unthrottled/__init__.py
// wraps into result objects. Long calls run without the GIL.
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <memory>
#include <string>
#include <vector>

#include "bindings_results.h"
#include "unthrottled/mission/compare.h"
#include "unthrottled/mission/flight_summary.h"
#include "unthrottled/mission/mission.h"
#include "unthrottled/mission/plan_run.h"
#include "unthrottled/mission/spatial_fly.h"
#include "unthrottled/mission/spatial_plan_run.h"
#include "unthrottled/scenario/csv_table.h"
#include "unthrottled/scenario/input_error.h"
#include "unthrottled/scenario/reference_file.h"
#include "unthrottled/scenario/scenario.h"
#include "unthrottled/scenario/yaml_reader.h"

namespace unthrottled::python {
namespace {

using ScenarioPtr = std::shared_ptr<const Scenario>;
using PlanPtr = std::shared_ptr<const PlanRun>;

std::vector<PlantModel> plant_models(const std::vector<std::string>& words) {
  std::vector<PlantModel> models;
  for (const std::string& w : words) {
    PlantModel m;
    if (!parse_plant_model(w, &m))
      throw py::value_error("model: '" + w + "' is not one of full, averaged, actuator");
    models.push_back(m);
  }
  return models;
}

py::dict flight_result(const Scenario& s, const ModelFlight& f) {
  py::dict d = flight_dict(f.record);
  d["summary"] = to_python(flight_summary(s, f.setup, f.record));
  return d;
}

// A spatial flight: t, x (n, 13), control (n, 7) = delta_1, delta_2, delta_bar_1,
// delta_bar_2, dT, A, roll_torque (the columns of trajectory.csv), and summary.json.
py::dict spatial_flight_result(const Scenario& s, const SpatialModelFlight& f) {
  std::vector<Eigen::Matrix<double, 7, 1>> control;
  control.reserve(f.record.control.size());
  for (const spatial::ControlSample& c : f.record.control)
    control.push_back((Eigen::Matrix<double, 7, 1>() << c.delta, c.delta_bar, c.thrust_increment,
                       c.amplitude, c.roll_torque).finished());
  py::dict d;
  d["t"] = to_numpy(f.record.t);
  d["x"] = to_numpy<spatial::kStateDim>(f.record.x);
  d["control"] = to_numpy<7>(std::move(control));
  d["summary"] = to_python(spatial_flight_summary(s, f.setup, f.record));
  return d;
}

py::array_t<double> state_array(const State& x) { return to_numpy(std::vector<double>(x.data(), x.data() + kStateDim)); }

void bind_scenario(py::module_& m) {
  py::class_<Scenario, std::shared_ptr<Scenario>>(m, "Scenario")
      .def_readonly("name", &Scenario::name)
      .def_readonly("file", &Scenario::file)
      .def_readonly("description", &Scenario::description)
      .def_readonly("step_s", &Scenario::step)
      .def_readonly("t_max_s", &Scenario::t_max)
      .def_property_readonly("nu_hz", [](const Scenario& s) { return s.controller.nu_hz; })
      .def_property_readonly("mass_kg", [](const Scenario& s) { return s.vehicle.mass; })
      .def_property_readonly("thrust_n", [](const Scenario& s) { return s.vehicle.thrust; })
      .def_property_readonly("initial_state", [](const Scenario& s) { return state_array(s.initial_state); })
      .def_property_readonly("setpoint", [](const Scenario& s) { return state_array(s.setpoint); })
      .def_property_readonly("has_planner", [](const Scenario& s) { return s.planner.has_value(); })
      .def_property_readonly("has_motor", [](const Scenario& s) { return s.motor.has_value(); })
      .def_property_readonly("has_dispersions", [](const Scenario& s) { return s.dispersions.has_value(); })
      .def_property_readonly("has_window", [](const Scenario& s) { return s.window.has_value(); })
      .def_property_readonly("is_spatial", [](const Scenario& s) { return s.spatial.has_value(); })
      .def("__repr__", [](const Scenario& s) { return "<unthrottled.Scenario " + s.name + " from " + s.file + ">"; });
  m.def("load_scenario", [](const std::string& path) { return std::make_shared<Scenario>(load_scenario(path)); },
        py::arg("path"));
  m.def("parse_scenario",
        [](const std::string& text, const std::string& source) {
          return std::make_shared<Scenario>(parse_scenario(text, source));
        },
        py::arg("text"), py::arg("source"));
  m.def("scenario_dict", [](const std::string& path) { return to_python(load_yaml_file(path)); },
        py::arg("path"));
}

void bind_plan(py::module_& m) {
  py::class_<PlanRun, std::shared_ptr<PlanRun>>(m, "PlanRun")
      .def_property_readonly("solved", &PlanRun::solved);
  m.def("plan",
        [](const Scenario& s, const std::string& warm_start, bool verbose) {
          require_planar(s, "plan");
          py::gil_scoped_release release;
          return std::make_shared<PlanRun>(plan_scenario(s, warm_start, verbose));
        },
        py::arg("scenario"), py::arg("warm_start") = "", py::arg("verbose") = false);
  m.def("plan_json", [](const Scenario& s, const PlanRun& run) { return to_python(plan_json(s, run)); });
  m.def("plan_samples", [](const PlanRun& run) { return samples_dict(planned_samples(run)); });
  m.def("plan_failure", static_cast<std::string (*)(const Scenario&, const PlanRun&)>(&plan_failure));

  py::class_<SpatialPlanRun, std::shared_ptr<SpatialPlanRun>>(m, "SpatialPlanRun")
      .def_property_readonly("solved", &SpatialPlanRun::solved);
  m.def("plan_spatial",
        [](const Scenario& s, bool verbose) {
          py::gil_scoped_release release;
          return std::make_shared<SpatialPlanRun>(plan_spatial_scenario(s, verbose));
        },
        py::arg("scenario"), py::arg("verbose") = false);
  m.def("spatial_plan_json", [](const Scenario& s, const SpatialPlanRun& run) { return to_python(spatial_plan_json(s, run)); });
  // reference.csv's columns: t, x (n, 13), sx, sy, roll, u (n, 3) = delta_bar_1, delta_bar_2, dT, A;
  // with a motor tau, T, m.
  m.def("spatial_plan_samples", [](const SpatialPlanRun& run) {
    SpatialPlannedSamples p = spatial_planned_samples(run);
    std::vector<double> sx, sy, roll;
    std::vector<Eigen::Matrix<double, 3, 1>> u;
    for (std::size_t i = 0; i < p.t.size(); ++i) {
      sx.push_back(p.plan_x[i][spatial::plan_state::kSx]);
      sy.push_back(p.plan_x[i][spatial::plan_state::kSy]);
      roll.push_back(p.plan_x[i][spatial::plan_state::kRoll]);
      u.push_back(p.u[i].head<3>());
    }
    py::dict d;
    d["t"] = to_numpy(std::move(p.t));
    d["x"] = to_numpy<spatial::kStateDim>(std::move(p.x));
    d["sx"] = to_numpy(std::move(sx));
    d["sy"] = to_numpy(std::move(sy));
    d["roll"] = to_numpy(std::move(roll));
    d["u"] = to_numpy<3>(std::move(u));
    d["A"] = to_numpy(std::move(p.amplitude));
    if (p.motor) {
      d["tau"] = to_numpy(std::move(p.tau));
      d["T"] = to_numpy(std::move(p.thrust));
      d["m"] = to_numpy(std::move(p.mass));
    }
    return d;
  });
  m.def("spatial_plan_failure", [](const Scenario& s, const SpatialPlanRun& run) { return plan_failure(s, run.result); });
}

void bind_flights(py::module_& m) {
  m.def("simulate",
        [](const Scenario& s, const std::vector<std::string>& models) {
          if (s.spatial) {
            std::vector<SpatialModelFlight> flights;
            {
              py::gil_scoped_release release;
              flights = simulate_spatial_scenario(s, plant_models(models));
            }
            py::list out;
            for (const SpatialModelFlight& f : flights) out.append(spatial_flight_result(s, f));
            return out;
          }
          std::vector<ModelFlight> flights;
          {
            py::gil_scoped_release release;
            flights = simulate_scenario(s, plant_models(models));
          }
          py::list out;
          for (const ModelFlight& f : flights) out.append(flight_result(s, f));
          return out;
        },
        py::arg("scenario"), py::arg("models"));
  m.def("track_plan",
        [](const Scenario& s, const PlanRun& run, const std::string& model) {
          require_planar(s, "track");
          const PlantModel plant = plant_models({model}).front();
          ModelFlight f;
          {
            py::gil_scoped_release release;
            f = track_reference(s, planned_reference(s, run), plant);
          }
          return flight_result(s, f);
        });
  m.def("track_file",
        [](const Scenario& s, const std::string& reference, const std::string& model) {
          require_planar(s, "track");
          const PlantModel plant = plant_models({model}).front();
          ModelFlight f;
          {
            py::gil_scoped_release release;
            f = track_reference(s, load_reference(reference, s), plant);
          }
          return flight_result(s, f);
        });
  m.def("fly_spatial", [](const Scenario& s, const SpatialPlanRun& run) {
    std::vector<SpatialTrackedFlight> flights;
    {
      py::gil_scoped_release release;
      flights = fly_spatial_plan(s, run);
    }
    const nlohmann::ordered_json fields = spatial_fly_json(s, run, flights);
    py::dict out;
    for (const SpatialTrackedFlight& f : flights) {
      py::dict d = spatial_flight_result(s, f.flight);
      const std::string model = to_string(f.flight.record.model);
      d["comparison"] = to_python(fields["compare"][model]);
      out[model.c_str()] = d;
    }
    return py::make_tuple(out, to_python(fields));
  });
  m.def("fly", [](const Scenario& s, const PlanRun& run) {
    require_planar(s, "fly");
    std::vector<TrackedFlight> flights;
    {
      py::gil_scoped_release release;
      flights = fly_plan(s, run);
    }
    py::dict out;
    for (const TrackedFlight& f : flights) {
      py::dict d = flight_result(s, f.flight);
      d["comparison"] = to_python(comparison_json(f.comparison));
      out[to_string(f.flight.record.model)] = d;
    }
    return py::make_tuple(out, to_python(fly_json(s, run, flights)));
  });
}

// A trajectory for compare from numpy columns: t (n,), x (n, 6), delta (n,) or empty.
TrajectorySamples samples_of(const std::string& source, const std::vector<double>& t,
                             py::array_t<double, py::array::c_style | py::array::forcecast> x,
                             const std::vector<double>& delta) {
  if (x.ndim() != 2 || x.shape(1) != kStateDim || static_cast<std::size_t>(x.shape(0)) != t.size())
    throw py::value_error(source + ": x must have shape (len(t), 6)");
  TrajectorySamples s{source, t, std::vector<State>(t.size()), delta, {}};
  for (std::size_t r = 0; r < t.size(); ++r)
    for (int k = 0; k < kStateDim; ++k) s.x[r][k] = x.at(r, k);
  return s;
}

void bind_compare(py::module_& m) {
  m.def("read_trajectory_csv", [](const std::string& path) {
    TrajectorySamples s = trajectory_samples(read_csv(path));
    py::dict d;
    d["t"] = to_numpy(std::move(s.t));
    d["x"] = to_numpy<kStateDim>(std::move(s.x));
    d["delta"] = to_numpy(std::move(s.delta));
    return d;
  });
  m.def("compare",
        [](const std::vector<double>& tp, py::array_t<double> xp, const std::vector<double>& tf,
           py::array_t<double> xf, const std::vector<double>& delta) {
          const Comparison c = compare_trajectories(samples_of("planned", tp, xp, {}),
                                                    samples_of("flown", tf, xf, delta));
          return to_python(comparison_json(c));
        });
}

}  // namespace

void bind_analyses(py::module_& m);
void bind_motor(py::module_& m);
void bind_window(py::module_& m);
void bind_montecarlo(py::module_& m);

PYBIND11_MODULE(_core, m) {
  m.doc() = "unthrottled's C++ libraries (use the unthrottled package, not this module)";
  // InputError becomes unthrottled.InputError (a ValueError with source, line, key, problem).
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const InputError& e) {
      py::object cls = py::module_::import("unthrottled._errors").attr("InputError");
      PyErr_SetObject(cls.ptr(), py::str(e.what()).ptr());
    }
  });
  bind_scenario(m);
  bind_plan(m);
  bind_flights(m);
  bind_compare(m);
  bind_analyses(m);
  bind_motor(m);
  bind_window(m);
  bind_montecarlo(m);
}

}  // namespace unthrottled::python
