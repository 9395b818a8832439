// `itplan bench` and `itplan plan --method` as a user runs them.
#include "support/Command.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <sstream>
#include <vector>

namespace itplan::test {
namespace {

using Row = std::vector<std::string>;

std::vector<Row> read_csv(const std::string& text) {
  std::vector<Row> rows;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    Row row;
    std::istringstream fields(line);
    for (std::string f; std::getline(fields, f, ',');) row.push_back(f);
    if (!line.empty() && line.back() == ',') row.emplace_back();
    rows.push_back(row);
  }
  return rows;
}

// The columns that do not measure time.
Row without_times(const Row& header, const Row& row) {
  Row out;
  for (std::size_t i = 0; i < row.size(); ++i)
    if (header[i].size() < 2 || header[i].substr(header[i].size() - 2) != "_s") out.push_back(row[i]);
  return out;
}

TEST(CliBench, OneRowPerTrialEachWithItsOwnSeed) {
  const std::string csv = temp_path("itplan-bench-river.csv").string();
  fs::remove(csv);
  const CommandRun r = itplan("bench " + kExamples + "river.yaml --trials 3 --method tmp --out " + csv);
  ASSERT_EQ(r.status, 0) << r.err;
  const auto rows = read_csv(slurp(csv));
  ASSERT_EQ(rows.size(), 4u);
  const Row& header = rows[0];
  const Row first{"seed",     "method", "solved",         "preprocessing_s", "planning_s",
                  "makespan", "cost",   "motion_queries", "handoffs"};
  ASSERT_GE(header.size(), first.size());
  EXPECT_TRUE(std::equal(first.begin(), first.end(), header.begin()));  // the contract's columns, in its order
  for (std::size_t i = 1; i < rows.size(); ++i) {
    ASSERT_EQ(rows[i].size(), header.size()) << i;
    EXPECT_EQ(rows[i][0], std::to_string(6 + i));  // the scenario's seed 7, then 8 and 9
    EXPECT_EQ(rows[i][1], "tmp");
    EXPECT_EQ(rows[i][2], "1");
    EXPECT_GT(std::stod(rows[i][5]), std::stod(rows[i][6]) - 1e-9);  // the makespan covers the payload's way
    EXPECT_GT(std::stoi(rows[i][7]), 1);                             // the baseline asks many motion queries
    EXPECT_EQ(rows[i][8], "2");                                      // the river needs both hand-offs
  }
  EXPECT_NE(r.out.find("river, method tmp: 3/3 trials solved"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("motion queries"), std::string::npos);

  // Trial i of a run is the plan of `itplan plan --seed 6+i`.
  const fs::path dir = temp_path("itplan-bench-plan");
  ASSERT_EQ(itplan("plan " + kExamples + "river.yaml --method tmp --seed 8 --out " + dir.string()).status, 0);
  const auto plan = nlohmann::json::parse(slurp(dir / "plan.json"));
  EXPECT_NEAR(plan["schedule"]["makespan"].get<double>(), std::stod(rows[2][5]), 1e-6);
  EXPECT_NEAR(plan["tasks"][0]["cost"].get<double>(), std::stod(rows[2][6]), 1e-6);
  EXPECT_EQ(plan["stats"]["motion_queries"].get<int>(), std::stoi(rows[2][7]));
  EXPECT_EQ(plan["method"], "tmp");
  fs::remove_all(dir);
}

TEST(CliBench, SameSeedsSameRowsApartFromTimes) {
  const std::string a = temp_path("itplan-bench-a.csv").string();
  const std::string b = temp_path("itplan-bench-b.csv").string();
  ASSERT_EQ(itplan("bench " + kExamples + "lake.yaml --trials 2 --seed 40 --out " + a).status, 0);
  ASSERT_EQ(itplan("bench " + kExamples + "lake.yaml --trials 2 --seed 40 --method it --out " + b).status, 0);
  const auto ra = read_csv(slurp(a)), rb = read_csv(slurp(b));
  ASSERT_EQ(ra.size(), 3u);
  ASSERT_EQ(rb.size(), 3u);
  for (std::size_t i = 1; i < ra.size(); ++i) EXPECT_EQ(without_times(ra[0], ra[i]), without_times(rb[0], rb[i]));
  EXPECT_EQ(ra[1][0], "40");
  EXPECT_EQ(ra[1][1], "it");
}

TEST(CliBench, BothMethodsSeedBySeed) {
  const std::string csv = temp_path("itplan-bench-both.csv").string();
  const CommandRun r = itplan("bench " + kExamples + "field.yaml --trials 2 --method both --seed 3 --out " + csv);
  ASSERT_EQ(r.status, 0) << r.err;
  const auto rows = read_csv(slurp(csv));
  ASSERT_EQ(rows.size(), 5u);
  const std::vector<std::pair<std::string, std::string>> expected{{"3", "it"}, {"3", "tmp"}, {"4", "it"}, {"4", "tmp"}};
  for (std::size_t i = 0; i < expected.size(); ++i) {
    EXPECT_EQ(rows[i + 1][0], expected[i].first);
    EXPECT_EQ(rows[i + 1][1], expected[i].second);
  }
  EXPECT_NE(r.out.find("field, method it: 2/2"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("field, method tmp: 2/2"), std::string::npos) << r.out;
}

TEST(CliBench, AnUnsolvedTrialLeavesMakespanAndCostEmpty) {
  std::string text = slurp(kExamples + "river.yaml");
  text.erase(text.find("  - {name: boat1"),
             text.find('\n', text.find("  - {name: boat1")) - text.find("  - {name: boat1") + 1);
  const std::string scenario = write_temp("itplan-bench-noboat.yaml", text);
  const std::string csv = temp_path("itplan-bench-noboat.csv").string();
  const CommandRun r = itplan("bench " + scenario + " --trials 1 --out " + csv);
  EXPECT_EQ(r.status, 0) << r.err;  // a trial's outcome is data, not an error
  const auto rows = read_csv(slurp(csv));
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[1][2], "0");
  EXPECT_EQ(rows[1][5], "");
  EXPECT_EQ(rows[1][6], "");
  EXPECT_EQ(rows[1][13], "infeasible");
  EXPECT_EQ(rows[1].back(), "");  // makespan_lower_bound
  EXPECT_NE(r.out.find("0/1 trials solved"), std::string::npos) << r.out;
}

TEST(CliBench, BadInputIsExitTwoAndWritesNothing) {
  const std::string csv = temp_path("itplan-bench-bad.csv").string();
  fs::remove(csv);
  EXPECT_EQ(itplan("bench " + kExamples + "river.yaml --trials 0 --out " + csv).status, 2);
  EXPECT_EQ(itplan("bench " + kExamples + "river.yaml --trials 2 --method fast --out " + csv).status, 2);
  EXPECT_EQ(itplan("bench " + kExamples + "river.yaml --out " + csv).status, 2);  // --trials is required
  const std::string broken = write_temp("itplan-bench-broken.yaml", "version: 1\nworld: {bounds: [0, 0]}\n");
  const CommandRun r = itplan("bench " + broken + " --trials 2 --out " + csv);
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("itplan-bench-broken.yaml:2:"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(csv));

  // A template that cannot be built: reported at its participant, as `plan` does.
  std::string text = slurp(kExamples + "river.yaml");
  const std::string from = "{type: truck, start: [-8, 0, 0],      goal: [-1.8, 0, 0]}";
  ASSERT_NE(text.find(from), std::string::npos);
  text.replace(text.find(from), from.size(), "{type: truck, start: [2.0, 0, 0],     goal: [-1.8, 0, 0]}");
  const std::string blocked = write_temp("itplan-bench-template.yaml", text);
  const CommandRun t = itplan("bench " + blocked + " --trials 2 --method both --out " + csv);
  EXPECT_EQ(t.status, 2);
  EXPECT_NE(t.err.find("error: templates.dock.participants[0]"), std::string::npos) << t.err;
  EXPECT_FALSE(fs::exists(csv));
}

TEST(CliPlan, MethodTmpIsTheBaselineAndSaysSo) {
  const fs::path dir = temp_path("itplan-plan-tmp");
  const CommandRun r = itplan("plan " + kExamples + "lake.yaml --method tmp --out " + dir.string());
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("lake: solved (seed 7, task-and-motion baseline)"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("task-and-motion search: "), std::string::npos) << r.out;
  const auto plan = nlohmann::json::parse(slurp(dir / "plan.json"));
  EXPECT_EQ(plan["method"], "tmp");
  EXPECT_GT(plan["stats"]["tmp"]["states_expanded"].get<int>(), 0);
  EXPECT_EQ(itplan("plan " + kExamples + "lake.yaml --method fast --out " + dir.string()).status, 2);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace itplan::test
