// Conversions from the libraries' results to Python objects: JSON (nlohmann) to dicts and
// lists, sample vectors to numpy arrays (moved, not copied, into the array's owner).
#pragma once

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <vector>

#include <nlohmann/json.hpp>
#include <yaml-cpp/yaml.h>

#include "unthrottled/controller/flight.h"
#include "unthrottled/mission/plan_run.h"
#include "unthrottled/sim/state.h"

namespace unthrottled::python {

namespace py = pybind11;

/// JSON values as Python: objects as dicts (key order kept), arrays as lists.
py::object to_python(const nlohmann::ordered_json& j);

/// A YAML mapping (a scenario file) as nested dicts, lists, numbers, booleans and strings.
py::object to_python(const YAML::Node& node);

/// (n,) and (n, k) float64 arrays owning the moved vector's storage.
py::array_t<double> to_numpy(std::vector<double> v);
template <int K>
py::array_t<double> to_numpy(std::vector<Eigen::Matrix<double, K, 1>> rows);

/// The columns of reference.csv: t (n,), x (n, 6), u (n, 2) = delta_bar, dT, A (n,), and
/// with a motor tau, T, m (n,).
py::dict samples_dict(PlannedSamples samples);

/// The columns of trajectory.csv: t (n,), x (n, 6), control (n, 4) = delta, delta_bar, dT, A.
py::dict flight_dict(const FlightRecord& flight);

}  // namespace unthrottled::python
