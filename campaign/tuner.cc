#include "unthrottled/campaign/tuner.h"

#include <nlopt.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>

#include "unthrottled/parallel/worker_pool.h"

namespace unthrottled {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

double safe(const std::function<double(double)>& f, double nu) {
  double v = kInf;
  try {
    v = f(nu);
  } catch (const std::exception&) {
    v = kInf;
  }
  return std::isfinite(v) ? v : kInf;
}

const char* result_name(nlopt::result r) {
  switch (r) {
    case nlopt::SUCCESS: return "success";
    case nlopt::STOPVAL_REACHED: return "stopval_reached";
    case nlopt::FTOL_REACHED: return "ftol_reached";
    case nlopt::XTOL_REACHED: return "xtol_reached";
    case nlopt::MAXEVAL_REACHED: return "maxeval_reached";
    case nlopt::MAXTIME_REACHED: return "maxtime_reached";
    default: return "failure";
  }
}

}  // namespace

TunerResult tune_frequency(const std::function<double(double nu_hz)>& objective,
                           const TunerOptions& o) {
  if (!(o.nu_min > 0.0 && o.nu_max > o.nu_min && std::isfinite(o.nu_max)))
    throw std::invalid_argument("tune_frequency: need 0 < nu_min < nu_max");
  if (o.sweep_points < 2) throw std::invalid_argument("tune_frequency: sweep_points must be >= 2");
  TunerResult r;
  const int n = o.sweep_points;
  const double cell = (o.nu_max - o.nu_min) / (n - 1);
  r.sweep.resize(n);
  for (int i = 0; i < n; ++i) r.sweep[i].nu_hz = i + 1 == n ? o.nu_max : o.nu_min + i * cell;
  parallel::for_each_item(n, std::max(1, o.threads), [&](std::int64_t i) {
    r.sweep[i].value = safe(objective, r.sweep[i].nu_hz);
  });
  r.evaluations = n;

  std::vector<int> order(n);
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
                   [&](int a, int b) { return r.sweep[a].value < r.sweep[b].value; });
  r.nu_hz = r.sweep[order[0]].nu_hz;
  r.value = r.sweep[order[0]].value;
  r.nlopt_status = "sweep";
  if (!std::isfinite(r.value)) return r;
  r.found = true;

  for (int s = 0; s < std::min(o.starts, n); ++s) {
    const int i = order[s];
    if (!std::isfinite(r.sweep[i].value)) break;
    const double lo = std::max(o.nu_min, r.sweep[i].nu_hz - cell);
    const double hi = std::min(o.nu_max, r.sweep[i].nu_hz + cell);
    nlopt::opt opt(nlopt::LN_BOBYQA, 1);
    opt.set_lower_bounds(std::vector<double>{lo});
    opt.set_upper_bounds(std::vector<double>{hi});
    opt.set_xtol_abs(o.x_tolerance);
    opt.set_maxeval(o.max_evaluations);
    opt.set_initial_step(std::vector<double>{0.25 * cell});
    int evaluations = 0;
    double best_nu = r.sweep[i].nu_hz, best = r.sweep[i].value;
    auto f = [&](const std::vector<double>& x) {
      ++evaluations;
      const double v = safe(objective, x[0]);
      if (v < best) {
        best = v;
        best_nu = x[0];
      }
      // BOBYQA needs finite values: a failed nu is a large penalty.
      return std::isfinite(v) ? v : 1e6;
    };
    using F = decltype(f);
    opt.set_min_objective(
        [](unsigned, const double* x, double*, void* data) {
          return (*static_cast<F*>(data))(std::vector<double>{x[0]});
        },
        &f);
    std::vector<double> x{r.sweep[i].nu_hz};
    double value = 0.0;
    nlopt::result status = nlopt::FAILURE;
    try {
      status = opt.optimize(x, value);
    } catch (const std::exception&) {
      status = nlopt::FAILURE;
    }
    r.evaluations += evaluations;
    if (best < r.value) {
      r.value = best;
      r.nu_hz = best_nu;
      r.nlopt_status = result_name(status);
    }
  }
  return r;
}

}  // namespace unthrottled
