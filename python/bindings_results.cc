#include "bindings_results.h"

#include <memory>
#include <string>
#include <utility>

namespace unthrottled::python {

py::object to_python(const nlohmann::ordered_json& j) {
  switch (j.type()) {
    case nlohmann::ordered_json::value_t::null: return py::none();
    case nlohmann::ordered_json::value_t::boolean: return py::bool_(j.get<bool>());
    case nlohmann::ordered_json::value_t::number_integer: return py::int_(j.get<long long>());
    case nlohmann::ordered_json::value_t::number_unsigned: return py::int_(j.get<unsigned long long>());
    case nlohmann::ordered_json::value_t::number_float: return py::float_(j.get<double>());
    case nlohmann::ordered_json::value_t::string: return py::str(j.get<std::string>());
    case nlohmann::ordered_json::value_t::array: {
      py::list list;
      for (const auto& item : j) list.append(to_python(item));
      return list;
    }
    case nlohmann::ordered_json::value_t::object: {
      py::dict dict;
      for (const auto& [key, value] : j.items()) dict[py::str(key)] = to_python(value);
      return dict;
    }
    default: return py::none();
  }
}

namespace {

// A YAML scalar as the value a scenario file means: boolean, integer, number or text.
py::object scalar(const YAML::Node& node) {
  const std::string text = node.Scalar();
  if (node.Tag() == "!") return py::str(text);  // quoted
  bool b = false;
  if (YAML::convert<bool>::decode(node, b)) return py::bool_(b);
  long long i = 0;
  if (YAML::convert<long long>::decode(node, i)) return py::int_(i);
  double d = 0.0;
  if (YAML::convert<double>::decode(node, d)) return py::float_(d);
  return py::str(text);
}

template <typename Vector>
py::array_t<double> owned_array(Vector&& storage, std::vector<py::ssize_t> shape) {
  auto* owner = new Vector(std::move(storage));
  py::capsule free_owner(owner, [](void* p) { delete static_cast<Vector*>(p); });
  const double* data = owner->empty() ? nullptr : reinterpret_cast<const double*>(owner->data());
  std::vector<py::ssize_t> strides;
  py::ssize_t stride = sizeof(double);
  for (auto it = shape.rbegin(); it != shape.rend(); ++it) {
    strides.insert(strides.begin(), stride);
    stride *= *it;
  }
  return py::array_t<double>(shape, strides, data, free_owner);
}

}  // namespace

py::object to_python(const YAML::Node& node) {
  if (node.IsMap()) {
    py::dict dict;
    for (const auto& kv : node) dict[py::str(kv.first.Scalar())] = to_python(kv.second);
    return dict;
  }
  if (node.IsSequence()) {
    py::list list;
    for (const auto& item : node) list.append(to_python(item));
    return list;
  }
  if (node.IsScalar()) return scalar(node);
  return py::none();
}

py::array_t<double> to_numpy(std::vector<double> v) {
  const auto n = static_cast<py::ssize_t>(v.size());
  return owned_array(std::move(v), {n});
}

template <int K>
py::array_t<double> to_numpy(std::vector<Eigen::Matrix<double, K, 1>> rows) {
  // Eigen's fixed-size vectors of doubles have no padding: the rows are one (n, K) block.
  static_assert(sizeof(Eigen::Matrix<double, K, 1>) == K * sizeof(double));
  const auto n = static_cast<py::ssize_t>(rows.size());
  return owned_array(std::move(rows), {n, K});
}
template py::array_t<double> to_numpy<kStateDim>(std::vector<State>);
template py::array_t<double> to_numpy<kInputDim>(std::vector<Input>);

py::dict samples_dict(PlannedSamples s) {
  py::dict d;
  d["t"] = to_numpy(std::move(s.t));
  d["x"] = to_numpy<kStateDim>(std::move(s.x));
  d["u"] = to_numpy<kInputDim>(std::move(s.u));
  d["A"] = to_numpy(std::move(s.amplitude));
  if (s.motor) {
    d["tau"] = to_numpy(std::move(s.tau));
    d["T"] = to_numpy(std::move(s.thrust));
    d["m"] = to_numpy(std::move(s.mass));
  }
  return d;
}

py::dict flight_dict(const FlightRecord& flight) {
  std::vector<Eigen::Matrix<double, 4, 1>> control;
  control.reserve(flight.control.size());
  for (const ControlSample& c : flight.control)
    control.emplace_back(c.delta, c.delta_bar, c.thrust_increment, c.amplitude);
  py::dict d;
  d["t"] = to_numpy(flight.t);
  d["x"] = to_numpy<kStateDim>(flight.x);
  d["control"] = to_numpy<4>(std::move(control));
  return d;
}

template py::array_t<double> to_numpy<3>(std::vector<Eigen::Matrix<double, 3, 1>>);
template py::array_t<double> to_numpy<4>(std::vector<Eigen::Matrix<double, 4, 1>>);
template py::array_t<double> to_numpy<7>(std::vector<Eigen::Matrix<double, 7, 1>>);
template py::array_t<double> to_numpy<13>(std::vector<Eigen::Matrix<double, 13, 1>>);

}  // namespace unthrottled::python
