// One closed-loop RK4 step as the simulation loop takes it (k2, k3, k4 and f at the step's
// end, the next step's k1), timed on the flight's own states: restarted from x0 every 5 s.
#pragma once

#include <benchmark/benchmark.h>

#include "unthrottled/sim/rk4.h"

namespace unthrottled::bench {

template <class System>
void rk4_step_loop(benchmark::State& st, const System& system, const typename System::Vector& x0,
                   double h) {
  typename System::Vector x = x0;
  double t = 0.0;
  typename System::Vector k1 = system.derivative(t, x);
  for (auto _ : st) {
    x = rk4_step_with_end(system, t, x, h, k1, &k1);
    t += h;
    if (t > 5.0) {
      t = 0.0;
      x = x0;
      k1 = system.derivative(t, x);
    }
    benchmark::DoNotOptimize(x);
  }
}

}  // namespace unthrottled::bench
