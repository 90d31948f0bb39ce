// SummarisePlanEval, its CSVs and its bar chart (plan_evaluation.h).
#include "agpush/pipeline/model/plan_evaluation.h"

#include "agpush/base/files.h"
#include "agpush/base/numbers.h"
#include "agpush/learning/metrics.h"
#include "agpush/learning/plots.h"

#include <map>

namespace agpush::pipeline {
namespace {

bool Reaches(const PlanEvalTrial& trial, int candidate, const std::string& goal) {
  return trial.outcomes[static_cast<std::size_t>(candidate)] != sim::Label::kUnknown &&
         sim::ToString(trial.outcomes[static_cast<std::size_t>(candidate)]) == goal;
}

int OracleSuccesses(const PlanEvalTrial& trial, const std::string& goal) {
  int n = 0;
  for (std::size_t k = 0; k < trial.outcomes.size(); ++k) n += Reaches(trial, static_cast<int>(k), goal);
  return n;
}

void Count(const PlanEvalTrial& trial, std::size_t g, const std::string& goal, PlanEvalRow* row) {
  const bool planned = Reaches(trial, trial.goals[g].planned, goal);
  const bool oracle = OracleSuccesses(trial, goal) > 0;
  ++row->trials;
  row->planned += planned;
  row->random += Reaches(trial, trial.goals[g].random, goal);
  row->oracle += oracle;
  row->planned_when_oracle += planned && oracle;
}

// "rate,lo,hi" of k out of n, or ",," without trials.
std::string RateColumns(int k, int n) {
  if (n == 0) return ",,";
  const learning::ProportionInterval ci = learning::WilsonInterval(k, n);
  return base::FormatFixed4(static_cast<double>(k) / n) + "," + base::FormatFixed4(ci.lo) + "," +
         base::FormatFixed4(ci.hi);
}

double Rate(int k, int n) { return n == 0 ? 0.0 : static_cast<double>(k) / n; }

// The mean over goals of each rate, for one object.
std::string MeanRow(const std::string& object, const std::vector<const PlanEvalRow*>& rows) {
  double planned = 0, random = 0, oracle = 0, given = 0;
  int trials = 0, oracle_trials = 0, given_goals = 0;
  for (const PlanEvalRow* r : rows) {
    planned += Rate(r->planned, r->trials);
    random += Rate(r->random, r->trials);
    oracle += Rate(r->oracle, r->trials);
    trials += r->trials;
    oracle_trials += r->oracle;
    if (r->oracle > 0) {
      given += Rate(r->planned_when_oracle, r->oracle);
      ++given_goals;
    }
  }
  const double n = static_cast<double>(rows.size());
  using base::FormatFixed4;
  return "mean," + object + "," + std::to_string(trials) + "," + FormatFixed4(planned / n) + ",,," +
         FormatFixed4(random / n) + ",,," + FormatFixed4(oracle / n) + ",,," + std::to_string(oracle_trials) + "," +
         (given_goals ? FormatFixed4(given / given_goals) : "") + ",,\n";
}

}  // namespace

std::vector<PlanEvalRow> SummarisePlanEval(const PlanEvalResult& result) {
  std::vector<PlanEvalRow> rows;
  for (std::size_t g = 0; g < result.goals.size(); ++g) {
    const std::string& goal = result.goals[g];
    std::map<std::string, PlanEvalRow> per_object;
    PlanEvalRow all{goal, "all"};
    for (const PlanEvalTrial& trial : result.trials) {
      if (!trial.failure.empty()) continue;
      PlanEvalRow& row = per_object.try_emplace(trial.object, PlanEvalRow{goal, trial.object}).first->second;
      Count(trial, g, goal, &row);
      Count(trial, g, goal, &all);
    }
    for (auto& [object, row] : per_object) rows.push_back(row);
    rows.push_back(all);
  }
  return rows;
}

std::string FormatPlanEvalCsv(const std::vector<PlanEvalRow>& rows) {
  std::string out =
      "goal,object,trials,planned,planned_lo,planned_hi,random,random_lo,random_hi,oracle,oracle_lo,oracle_hi,"
      "oracle_trials,planned_given_oracle,planned_given_oracle_lo,planned_given_oracle_hi\n";
  std::map<std::string, std::vector<const PlanEvalRow*>> by_object;
  std::vector<std::string> objects;  // in the rows' order, "all" last
  for (const PlanEvalRow& r : rows) {
    out += r.goal + "," + r.object + "," + std::to_string(r.trials) + "," + RateColumns(r.planned, r.trials) + "," +
           RateColumns(r.random, r.trials) + "," + RateColumns(r.oracle, r.trials) + "," + std::to_string(r.oracle) +
           "," + RateColumns(r.planned_when_oracle, r.oracle) + "\n";
    if (by_object[r.object].empty()) objects.push_back(r.object);
    by_object[r.object].push_back(&r);
  }
  for (const std::string& o : objects) out += MeanRow(o, by_object[o]);
  return out;
}

std::string FormatPlanEvalTrialsCsv(const PlanEvalResult& result) {
  std::string out =
      "trial,scene,object,failure,candidates,goal,planned_index,planned_p,planned_outcome,random_index,"
      "random_outcome,oracle_successes\n";
  auto outcome = [](const PlanEvalTrial& t, int k) {
    const auto i = static_cast<std::size_t>(k);
    return t.outcomes[i] == sim::Label::kUnknown ? "invalid:" + sim::ToString(t.reasons[i]) : sim::ToString(t.outcomes[i]);
  };
  for (const PlanEvalTrial& t : result.trials) {
    for (std::size_t g = 0; g < result.goals.size(); ++g) {
      out += std::to_string(t.trial) + "," + std::to_string(t.scene) + "," + t.object + "," + t.failure + "," +
             std::to_string(t.candidates.size()) + "," + result.goals[g];
      if (!t.failure.empty()) {
        out += ",,,,,,\n";
        continue;
      }
      const GoalTrial& c = t.goals[g];
      out += "," + std::to_string(t.candidates[static_cast<std::size_t>(c.planned)].index) + "," +
             base::FormatG9(c.planned_probability) + "," + outcome(t, c.planned) + "," +
             std::to_string(t.candidates[static_cast<std::size_t>(c.random)].index) + "," + outcome(t, c.random) + "," +
             std::to_string(OracleSuccesses(t, result.goals[g])) + "\n";
    }
  }
  return out;
}

void WritePlanEvalPng(const std::string& path, const PlanEvalResult& result, const std::vector<PlanEvalRow>& rows) {
  std::vector<std::string> groups;
  learning::BarSeries planned{"planned", {}, {}, {}}, random{"random", {}, {}, {}}, oracle{"oracle", {}, {}, {}};
  learning::BarSeries given{"planned | oracle succeeds", {}, {}, {}};
  auto add = [](learning::BarSeries* s, int k, int n) {
    const learning::ProportionInterval ci = n ? learning::WilsonInterval(k, n) : learning::ProportionInterval{};
    s->values.push_back(Rate(k, n));
    s->lo.push_back(ci.lo);
    s->hi.push_back(ci.hi);
  };
  for (const PlanEvalRow& r : rows) {
    if (r.object != "all") continue;
    groups.push_back(r.goal);
    add(&planned, r.planned, r.trials);
    add(&random, r.random, r.trials);
    add(&oracle, r.oracle, r.trials);
    add(&given, r.planned_when_oracle, r.oracle);
  }
  int scenes = 0;
  for (const PlanEvalTrial& t : result.trials) scenes += t.failure.empty();
  learning::WriteBarChartPng(path,
                             "plan-eval, " + result.descriptor + ": success over " + std::to_string(scenes) +
                                 " scenes (seed " + std::to_string(result.seed) + "), 95% intervals",
                             "success rate", groups, {planned, random, oracle, given});
}

}  // namespace agpush::pipeline
