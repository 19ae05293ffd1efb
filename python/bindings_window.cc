// The `window` command as a call: the library's window job (mission/window_run.h), its laws
// planned and flown over the scenario's grid of ignition-time and thrust-scale errors on
// `threads` threads (the cells do not depend on the thread count), returning window.json's
// fields and window.csv's columns.
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <string>
#include <vector>

#include "bindings_results.h"
#include "unthrottled/mission/window_run.h"

namespace unthrottled::python {
namespace {

// window.csv's columns, the laws' cells one after the other.
py::dict window_columns(const std::vector<LawWindow>& laws) {
  std::vector<std::string> law, stop;
  std::vector<double> ignition_error, thrust_scale, landed, t_stop, px, vx, vz, theta,
      position_error, speed, tilt;
  for (const LawWindow& l : laws)
    for (const WindowCell& c : l.cells) {
      law.push_back(l.name);
      stop.push_back(to_string(c.stop_reason));
      ignition_error.push_back(c.ignition_error);
      thrust_scale.push_back(c.thrust_scale);
      landed.push_back(c.landed ? 1.0 : 0.0);
      t_stop.push_back(c.stop_time);
      px.push_back(c.final_state[state::kPx]);
      vx.push_back(c.final_state[state::kVx]);
      vz.push_back(c.final_state[state::kVz]);
      theta.push_back(c.final_state[state::kTheta]);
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
  d["px"] = to_numpy(std::move(px));
  d["vx"] = to_numpy(std::move(vx));
  d["vz"] = to_numpy(std::move(vz));
  d["theta"] = to_numpy(std::move(theta));
  d["position_error"] = to_numpy(std::move(position_error));
  d["speed"] = to_numpy(std::move(speed));
  d["tilt"] = to_numpy(std::move(tilt));
  return d;
}

}  // namespace

void bind_window(py::module_& m) {
  m.def("window",
        [](const Scenario& s, bool verbose, int threads, bool guided, bool oracle,
           bool oracle_after_ignition) {
          require_planar(s, "window");
          py::dict out;
          WindowJob job;
          {
            py::gil_scoped_release release;
            job = window_job(s, {.guided = guided, .oracle = oracle,
                                 .oracle_after_ignition = oracle_after_ignition}, verbose);
          }
          if (!job.ready()) {
            out["failure"] = plan_failure(job.unsolved == 0 ? s : job.plain, job.laws[job.unsolved].plan);
            return out;
          }
          {
            py::gil_scoped_release release;
            parallel::RunOptions run;
            run.threads = threads;
            collect_window_cells(*parallel::run_items(window_items(job), run), &job);
          }
          out["fields"] = to_python(window_json(s, job.settings, job.laws));
          out["cells"] = window_columns(job.laws);
          return out;
        },
        py::arg("scenario"), py::arg("verbose") = false, py::arg("threads") = 0,
        py::arg("guided") = false, py::arg("oracle") = false,
        py::arg("oracle_after_ignition") = false);
}

}  // namespace unthrottled::python
