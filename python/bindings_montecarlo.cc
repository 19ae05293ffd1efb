// The `montecarlo` command as a call: N dispersed landings of a scenario on `threads`
// threads (a run's draws depend only on the seed and its index, so the result does not
// depend on the thread count), returning summary.json's fields and runs.csv's columns.
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <string>
#include <vector>

#include "bindings_results.h"
#include "unthrottled/mission/montecarlo_run.h"
#include "unthrottled/parallel/worker_pool.h"

namespace unthrottled::python {
namespace {

// runs.csv's columns (angles in degrees, as there).
py::dict run_columns(const std::vector<MonteCarloRun>& runs, RunLaw law) {
  std::vector<std::vector<double>> draws(kRunDrawColumns), outcome(kRunOutcomeColumns);
  std::vector<double> run_index, success, replans, failures;
  std::vector<std::string> stop;
  for (const MonteCarloRun& r : runs) {
    const RunOutcome& o = r.outcome;
    const auto d = run_draw_values(o.draw);
    for (int k = 0; k < kRunDrawColumns; ++k) draws[k].push_back(d[k]);
    const auto v = run_outcome_values(o);
    for (int k = 0; k < kRunOutcomeColumns; ++k) outcome[k].push_back(v[k]);
    run_index.push_back(o.run);
    success.push_back(o.success ? 1.0 : 0.0);
    stop.push_back(to_string(o.flight.stop_reason));
    replans.push_back(r.extra.replans);
    failures.push_back(r.extra.failures);
  }
  py::dict out;
  out["run"] = to_numpy(std::move(run_index));
  for (int k = 0; k < kRunDrawColumns; ++k) out[kRunDrawColumnNames[k]] = to_numpy(std::move(draws[k]));
  out["stop_reason"] = stop;
  for (int k = 0; k < kRunOutcomeColumns; ++k)
    out[kRunOutcomeColumnNames[k]] = to_numpy(std::move(outcome[k]));
  out["success"] = to_numpy(std::move(success));
  if (law == RunLaw::kGuided) {
    out["replans"] = to_numpy(std::move(replans));
    out["replan_failures"] = to_numpy(std::move(failures));
  }
  if (oracle_knowledge(law)) {
    for (double& f : failures) f = f == 0.0 ? 1.0 : 0.0;
    out["oracle_plan_solved"] = to_numpy(std::move(failures));
  }
  return out;
}

}  // namespace

void bind_montecarlo(py::module_& m) {
  m.def("montecarlo",
        [](const Scenario& s, int runs, std::uint64_t seed, bool oracle, bool no_guidance,
           int threads, bool oracle_after_ignition) {
          require_planar(s, "montecarlo");
          if (runs < 1 || runs > 10000000) throw py::value_error("runs: must be in [1, 1e7]");
          if (oracle && oracle_after_ignition)
            throw py::value_error("oracle and oracle_after_ignition: choose one oracle");
          py::dict out;
          MonteCarloJob job;
          {
            py::gil_scoped_release release;
            job = montecarlo_job(s,
                                 oracle_after_ignition ? std::optional(OracleKnowledge::kAfterIgnition)
                                 : oracle              ? std::optional(OracleKnowledge::kBeforeFlight)
                                                       : std::nullopt,
                                 no_guidance);
          }
          if (!job.ready()) {
            out["failure"] = plan_failure(s, *job.plan);
            return out;
          }
          std::vector<MonteCarloRun> results(static_cast<std::size_t>(runs));
          CampaignTally tally;
          ExtraTally extra;
          {
            py::gil_scoped_release release;
            parallel::for_each_item(runs, threads, [&](std::int64_t i) {
              results[static_cast<std::size_t>(i)] = fly_montecarlo_run(job, seed, static_cast<int>(i));
            });
            for (const MonteCarloRun& r : results) {  // in run order, as the CLI's records
              tally.add(r.outcome);
              if (job.law == RunLaw::kOpenLoop) continue;
              extra.replans += r.extra.replans;
              extra.failures += r.extra.failures;
              extra.runs_with_failures += r.extra.failures > 0;
              for (int it : r.extra.iterations) extra.iterations.push_back(it);
              for (double ms : r.extra.solve_ms) extra.solve_ms.push_back(ms);
            }
          }
          out["fields"] = to_python(montecarlo_summary_json(s, job, seed, tally.summary(), extra));
          out["runs"] = run_columns(results, job.law);
          return out;
        },
        py::arg("scenario"), py::arg("runs"), py::arg("seed") = 1, py::arg("oracle") = false,
        py::arg("no_guidance") = false, py::arg("threads") = 0,
        py::arg("oracle_after_ignition") = false);
}

}  // namespace unthrottled::python
