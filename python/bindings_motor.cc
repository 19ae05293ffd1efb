// The `motor` command as a call: a RASP .eng motor's report (motor --json), with a scenario
// also its vehicle's thrust-to-weight range and hover intervals.
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <optional>
#include <string>

#include "bindings_results.h"
#include "unthrottled/mission/motor_report.h"
#include "unthrottled/scenario/motor_file.h"

namespace unthrottled::python {

void bind_motor(py::module_& m) {
  m.def("motor",
        [](const std::string& file, const std::string& name, const Scenario* scenario) {
          const ThrustCurve curve = load_motor(file, name);
          const TimeInterval window = thrust_above_fraction_of_peak(curve, kBurnThresholdFraction);
          std::optional<MotorVehicleAnalysis> vehicle;
          if (scenario) vehicle = analyse_motor_vehicle(curve, *scenario, window);
          return to_python(motor_json(file, curve, window, vehicle ? &*vehicle : nullptr));
        },
        py::arg("file"), py::arg("name") = "", py::arg("scenario") = nullptr);
}

}  // namespace unthrottled::python
