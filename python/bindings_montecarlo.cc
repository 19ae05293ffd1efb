// The `montecarlo` command as a call: the library's campaign (mission/montecarlo_run.h) run
// on `threads` threads (a run's draws depend only on the seed and its index, so the result
// does not depend on the thread count), returning summary.json's fields and runs.csv's columns.
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <string>
#include <vector>

#include "bindings_results.h"
#include "unthrottled/mission/montecarlo_run.h"
#include "unthrottled/parallel/item_runner.h"

namespace unthrottled::python {
namespace {

// runs.csv's columns (angles in degrees, as there).
py::dict runs_columns(const std::vector<RunRow>& rows, const MonteCarloJob& job) {
  const RunLaw law = job.law;
  const RunColumns& names = run_columns(job);
  const std::size_t n_draws = names.draws.size(), n_outcome = names.outcome.size();
  std::vector<std::vector<double>> draws(n_draws), outcome(n_outcome);
  std::vector<double> run_index, success, replans, failures;
  std::vector<std::string> stop;
  for (const RunRow& r : rows) {
    for (std::size_t k = 0; k < n_draws; ++k) draws[k].push_back(r.draws[k]);
    for (std::size_t k = 0; k < n_outcome; ++k) outcome[k].push_back(r.outcome[k]);
    run_index.push_back(r.run);
    success.push_back(r.success ? 1.0 : 0.0);
    stop.push_back(to_string(r.stop_reason));
    replans.push_back(r.extra.replans);
    failures.push_back(r.extra.failures);
  }
  py::dict out;
  out["run"] = to_numpy(std::move(run_index));
  for (std::size_t k = 0; k < n_draws; ++k) out[names.draws[k].c_str()] = to_numpy(std::move(draws[k]));
  out["stop_reason"] = stop;
  for (std::size_t k = 0; k < n_outcome; ++k)
    out[names.outcome[k].c_str()] = to_numpy(std::move(outcome[k]));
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
          if (oracle && oracle_after_ignition)
            throw py::value_error("oracle and oracle_after_ignition: choose one oracle");
          const MonteCarloRequest request{
              .runs = runs,
              .seed = seed,
              .oracle = oracle_after_ignition ? std::optional(OracleKnowledge::kAfterIgnition)
                        : oracle              ? std::optional(OracleKnowledge::kBeforeFlight)
                                              : std::nullopt,
              .no_guidance = no_guidance};
          if (const std::string problem = request_problem(request); !problem.empty())
            throw py::value_error(problem);
          py::dict out;
          MonteCarloJob job;
          {
            py::gil_scoped_release release;
            job = montecarlo_job(s, request);
          }
          if (!job.ready()) {
            out["failure"] = job.spatial_plan ? plan_failure(s, job.spatial_plan->result) : plan_failure(s, *job.plan);
            return out;
          }
          std::vector<RunRow> rows;
          MonteCarloTotals totals;
          {
            py::gil_scoped_release release;
            parallel::RunOptions run;
            run.threads = threads;
            const std::optional<parallel::Records> records =
                parallel::run_items(montecarlo_items(job, request), run);
            records->for_each([&](std::int64_t, std::string_view record) {
              rows.push_back(read_run_record(record, job));
              totals.add(rows.back(), job.law);
            });
          }
          out["fields"] = to_python(montecarlo_summary_json(s, job, seed, totals.tally.summary(), totals.extra));
          out["runs"] = runs_columns(rows, job);
          return out;
        },
        py::arg("scenario"), py::arg("runs"), py::arg("seed") = 1, py::arg("oracle") = false,
        py::arg("no_guidance") = false, py::arg("threads") = 0,
        py::arg("oracle_after_ignition") = false);
}

}  // namespace unthrottled::python
