#include "app/plan_files.h"

#include <filesystem>

#include "app/errors.h"
#include "app/output.h"

namespace unthrottled {

namespace {

void refuse_unsolved(const Scenario& s, const PlanSummary& summary, const std::string& dir) {
  if (summary.status == PlanStatus::kSolved) return;
  // No reference may survive a failed solve, not even one from an earlier run.
  std::error_code ec;
  std::filesystem::remove(dir + "/reference.csv", ec);
  std::filesystem::remove(dir + "/plan.json", ec);
  throw CliError(plan_failure(s, summary), 3);
}

void write_plan_files(const std::string& dir, const std::string& csv, const std::string& summary) {
  make_directories(dir);
  write_file_atomic(dir + "/reference.csv", csv);
  write_file_atomic(dir + "/plan.json", summary);
}

}  // namespace

void require_solved(const Scenario& s, const PlanRun& run, const std::string& dir) {
  refuse_unsolved(s, run.result, dir);
}

void require_solved(const Scenario& s, const SpatialPlanRun& run, const std::string& dir) {
  refuse_unsolved(s, run.result, dir);
}

std::string reference_csv(const PlanRun& run) {
  const PlannedSamples p = planned_samples(run);
  std::string out = "t,px,pz,vx,vz,theta,q,delta_bar,dT,A";
  out += p.motor ? ",tau,T,m\n" : "\n";
  for (std::size_t i = 0; i < p.t.size(); ++i) {
    out += number_text(p.t[i]);
    for (int k = 0; k < kStateDim; ++k) out += "," + number_text(p.x[i][k]);
    out += "," + number_text(p.u[i][input::kDeltaBar]);
    out += "," + number_text(p.u[i][input::kThrustIncrement]);
    out += "," + number_text(p.amplitude[i]);
    if (p.motor) {
      out += "," + number_text(p.tau[i]);
      out += "," + number_text(p.thrust[i]);
      out += "," + number_text(p.mass[i]);
    }
    out += "\n";
  }
  return out;
}

void write_plan(const std::string& dir, const Scenario& s, const PlanRun& run) {
  write_plan_files(dir, reference_csv(run), json_text(plan_json(s, run)));
}

void write_plan(const std::string& dir, const Scenario& s, const SpatialPlanRun& run) {
  write_plan_files(dir, spatial_reference_csv(run), json_text(spatial_plan_json(s, run)));
}

}  // namespace unthrottled
