// The `window` command as a call: the library's window job (mission/window_run.h; on a
// spatial scenario mission/spatial_window_run.h), its laws planned and flown over the
// scenario's grid of ignition-time and thrust-scale errors on `threads` threads (the cells
// do not depend on the thread count), returning window.json's fields and window.csv's
// columns.
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <string>
#include <vector>

#include "bindings_results.h"
#include "unthrottled/mission/spatial_window_run.h"
#include "unthrottled/mission/window_run.h"

namespace unthrottled::python {
namespace {

// window.csv's columns, the laws' cells one after the other: the shared ones and the
// lander's final-state columns (`state_header`, the values `state_columns(x)` gives).
template <class LawWindow, class StateColumns>
py::dict window_columns(const std::vector<LawWindow>& laws, const std::string& state_header,
                        StateColumns state_columns) {
  std::vector<std::string> law, stop, state_names;
  for (std::size_t a = 0, b; a <= state_header.size(); a = b + 1) {
    b = std::min(state_header.find(',', a), state_header.size());
    state_names.push_back(state_header.substr(a, b - a));
  }
  std::vector<double> ignition_error, thrust_scale, landed, t_stop, position_error, speed, tilt;
  std::vector<std::vector<double>> state(state_names.size());
  for (const LawWindow& l : laws)
    for (const auto& c : l.cells) {
      law.push_back(l.name);
      stop.push_back(to_string(c.stop_reason));
      ignition_error.push_back(c.ignition_error);
      thrust_scale.push_back(c.thrust_scale);
      landed.push_back(c.landed ? 1.0 : 0.0);
      t_stop.push_back(c.stop_time);
      const auto values = state_columns(c.final_state);
      for (std::size_t k = 0; k < state.size(); ++k) state[k].push_back(values[k]);
      position_error.push_back(c.position_error);
      speed.push_back(c.speed);
      tilt.push_back(c.tilt);
    }
  py::dict d;
  d["law"] = law;
  d["ignition_error_s"] = to_numpy(std::move(ignition_error));
  d["thrust_scale"] = to_numpy(std::move(thrust_scale));
  d["landed"] = to_numpy(std::move(landed));
  d["stop"] = stop;
  d["t_stop"] = to_numpy(std::move(t_stop));
  for (std::size_t k = 0; k < state.size(); ++k) d[py::str(state_names[k])] = to_numpy(std::move(state[k]));
  d["position_error"] = to_numpy(std::move(position_error));
  d["speed"] = to_numpy(std::move(speed));
  d["tilt"] = to_numpy(std::move(tilt));
  return d;
}

py::dict planar_columns(const std::vector<LawWindow>& laws) {
  return window_columns(laws, kPlanarWindowStateColumns, planar_window_state_columns);
}

py::dict spatial_columns(const std::vector<SpatialLawWindow>& laws) {
  return window_columns(laws, kSpatialWindowStateColumns, spatial_window_state_columns);
}

// Plans, flies and reports a planar WindowJob or a SpatialWindowJob alike.
template <class Job, class MakeJob, class Columns>
py::dict run_window(const Scenario& s, int threads, MakeJob make_job, Columns columns) {
  py::dict out;
  Job job;
  {
    py::gil_scoped_release release;
    job = make_job();
  }
  if (!job.ready()) {
    out["failure"] = plan_failure(job.unsolved == 0 ? s : job.plain, job.laws[job.unsolved].plan.result);
    return out;
  }
  {
    py::gil_scoped_release release;
    parallel::RunOptions run;
    run.threads = threads;
    collect_window_cells(*parallel::run_items(window_items(job), run), &job);
  }
  out["fields"] = to_python(window_json(s, job.settings, job.laws));
  out["cells"] = columns(job.laws);
  return out;
}

}  // namespace

void bind_window(py::module_& m) {
  m.def("window",
        [](const Scenario& s, bool verbose, int threads, bool guided, bool oracle,
           bool oracle_after_ignition) {
          const WindowLaws which{.guided = guided, .oracle = oracle, .oracle_after_ignition = oracle_after_ignition};
          if (s.spatial)
            return run_window<SpatialWindowJob>(
                s, threads, [&] { return spatial_window_job(s, which, verbose); }, spatial_columns);
          return run_window<WindowJob>(s, threads, [&] { return window_job(s, which, verbose); }, planar_columns);
        },
        py::arg("scenario"), py::arg("verbose") = false, py::arg("threads") = 0,
        py::arg("guided") = false, py::arg("oracle") = false,
        py::arg("oracle_after_ignition") = false);
}

}  // namespace unthrottled::python
