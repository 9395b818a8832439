#include <itplan/io/PlanRecord.hpp>
#include <itplan/schedule/PlanFacts.hpp>

#include <itplan/core/Numbers.hpp>
#include <itplan/io/JsonReader.hpp>
#include <itplan/io/PlanText.hpp>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <map>
#include <unordered_map>

namespace itplan::io {
namespace {

using nlohmann::json;

// Reads plan.json's parts, each refusal at its key path in the text.
class Reader {
 public:
  Reader(const scenario::Scenario& s, const std::string& text, const std::string& file) : s_(s), json_(text, file) {}

  [[noreturn]] void reject(const std::string& path, const std::string& message) const { json_.reject(path, message); }
  const json& member(const json& object, const std::string& key, const std::string& path) const {
    return json_.member(object, key, path);
  }
  std::string text(const json& v, const std::string& path) const { return json_.text(v, path); }
  double number(const json& v, const std::string& path, double limit = 1e6) const {
    return json_.number(v, path, limit);
  }
  const json& list(const json& v, const std::string& path, const char* what) const { return json_.list(v, path, what); }
  geometry::Pose2 pose(const json& v, const std::string& path) const { return json_.pose(v, path); }

  const scenario::Robot& robot(const json& v, const std::string& path) const {
    const std::string name = text(v, path);
    for (const auto& r : s_.robots)
      if (r.name == name) return r;
    reject(path, "robot '" + name + "' is not in the scenario" + (s_.name.empty() ? "" : " '" + s_.name + "'"));
  }

  PlanRecord read(const json& plan) const {
    if (!plan.is_object() || plan.value("format", "") != "itplan-plan")
      reject("format", "expected an itplan plan (\"format\": \"itplan-plan\")");
    PlanRecord out;
    if (plan.contains("scenario") && plan["scenario"].is_string()) out.scenario = plan["scenario"].get<std::string>();
    if (plan.contains("seed") && plan["seed"].is_number_unsigned()) out.seed = plan["seed"].get<std::uint64_t>();
    if (plan.contains("stats") && plan["stats"].is_object()) {
      const json& h = plan["stats"].value("schedule_time_step", json());
      if (h.is_number() && h.get<double>() > 0.0) out.schedule_time_step = h.get<double>();
    }
    read_placements(plan, out);
    const json& schedule = member(plan, "schedule", "schedule");
    out.makespan = number(member(schedule, "makespan", "schedule.makespan"), "schedule.makespan", 1e12);
    read_robots(schedule, out);
    read_events(schedule, out);
    read_subtasks(plan, out);
    // What the exports need of the schedule, derived as every reader derives it.
    const schedule::Schedule derived = schedule_of(out);
    out.horizon = schedule::horizon(derived);
    write_holding_times(derived, out);
    return out;
  }

 private:
  void read_placements(const json& plan, PlanRecord& out) const {
    const json& placements = list(member(plan, "placements", "placements"), "placements", "placements");
    for (std::size_t i = 0; i < placements.size(); ++i) {
      const std::string path = "placements[" + std::to_string(i) + "]";
      PlanRecord::Placement p;
      p.template_name = text(member(placements[i], "template", path), path + ".template");
      if (!s_.find_template(p.template_name))
        reject(path + ".template", "template '" + p.template_name + "' is not in the scenario");
      p.pose = pose(member(placements[i], "pose", path), path + ".pose");
      out.placements.push_back(std::move(p));
    }
  }

  void read_robots(const json& schedule, PlanRecord& out) const {
    const json& robots = list(member(schedule, "robots", "schedule"), "schedule.robots", "robots");
    for (std::size_t i = 0; i < robots.size(); ++i) {
      const std::string path = "schedule.robots[" + std::to_string(i) + "]";
      const scenario::Robot& r = robot(member(robots[i], "robot", path), path + ".robot");
      PlanRecord::Robot robot{r.name, r.type, {}};
      const json& samples = list(member(robots[i], "trajectory", path), path + ".trajectory", "[t, x, y, theta]");
      for (std::size_t k = 0; k < samples.size(); ++k) {
        const std::string sp = path + ".trajectory[" + std::to_string(k) + "]";
        const json& v = samples[k];
        if (!v.is_array() || v.size() != 4) reject(sp, "expected a sample [t, x, y, theta]");
        PlanRecord::Sample sample{number(v[0], sp + "[0]", 1e12),
                                  {number(v[1], sp + "[1]"), number(v[2], sp + "[2]"), number(v[3], sp + "[3]")}};
        if (sample.t < 0 || (!robot.trajectory.empty() && sample.t < robot.trajectory.back().t))
          reject(sp + "[0]", "expected a time from 0 that does not go back");
        robot.trajectory.push_back(sample);
      }
      if (std::any_of(out.robots.begin(), out.robots.end(), [&](const auto& o) { return o.name == r.name; }))
        reject(path + ".robot", "robot '" + r.name + "' has two trajectories");
      out.robots.push_back(std::move(robot));
    }
  }

  void read_events(const json& schedule, PlanRecord& out) const {
    const json& events = list(member(schedule, "events", "schedule"), "schedule.events", "events");
    for (std::size_t i = 0; i < events.size(); ++i) {
      const std::string path = "schedule.events[" + std::to_string(i) + "]";
      const json& e = events[i];
      PlanRecord::Event event;
      event.time = number(member(e, "time", path), path + ".time", 1e12);
      // plan.json lists them in time order; the exports' streams rely on it.
      if (!out.events.empty() && event.time < out.events.back().time)
        reject(path + ".time", "expected events in time order: " + core::number_text(event.time) + " s comes after " +
                                   core::number_text(out.events.back().time) + " s");
      event.kind = text(member(e, "event", path), path + ".event");
      if (event.kind != "pickup" && event.kind != "handoff" && event.kind != "dropoff")
        reject(path + ".event", "expected pickup, handoff or dropoff");
      event.task = text(member(e, "task", path), path + ".task");
      event.robot = robot(member(e, "robot", path), path + ".robot").name;
      if (event.kind == "handoff") {
        event.to = robot(member(e, "to", path), path + ".to").name;
        event.duration = number(member(e, "duration", path), path + ".duration", 1e12);
        event.placement = json_.index(member(e, "placement", path), path + ".placement", out.placements.size(),
                                      "one of the plan's placements");
      }
      out.events.push_back(std::move(event));
    }
  }

  // Each subtask's robot holds the payload alone from `start_time` to
  // `end_time` (schedule::holdings), where its task's holdings are one a subtask.
  static void write_holding_times(const schedule::Schedule& schedule, PlanRecord& out) {
    std::vector<std::vector<schedule::Holding>> by_task(out.tasks.size());
    for (const schedule::Holding& h : schedule::holdings(schedule))
      if (h.task >= 0) by_task[static_cast<std::size_t>(h.task)].push_back(h);
    std::map<std::string, std::size_t> subtasks;  // by task name
    for (const auto& s : out.subtasks) ++subtasks[s.task];
    std::map<std::string, std::size_t> task_index;  // the first task of each name, as schedule_of indexes them
    for (std::size_t t = 0; t < out.tasks.size(); ++t) task_index.emplace(out.tasks[t], t);
    for (auto& s : out.subtasks) {
      const std::vector<schedule::Holding>& held = by_task[task_index.at(s.task)];
      if (held.size() != subtasks[s.task]) continue;  // not scheduled
      s.start_time = held[static_cast<std::size_t>(s.index)].from;
      s.end_time = held[static_cast<std::size_t>(s.index)].to;
    }
  }

  void read_subtasks(const json& plan, PlanRecord& out) const {
    const json& tasks = list(member(plan, "tasks", "tasks"), "tasks", "tasks");
    for (std::size_t i = 0; i < tasks.size(); ++i) {
      const std::string tp = "tasks[" + std::to_string(i) + "]";
      const std::string task = text(member(tasks[i], "task", tp), tp + ".task");
      out.tasks.push_back(task);
      const json& subtasks = list(member(tasks[i], "subtasks", tp), tp + ".subtasks", "subtasks");
      for (std::size_t k = 0; k < subtasks.size(); ++k) {
        const std::string sp = tp + ".subtasks[" + std::to_string(k) + "]";
        const json& sub = subtasks[k];
        PlanRecord::Subtask s;
        s.task = task;
        s.index = static_cast<int>(k);
        s.robot = robot(member(sub, "robot", sp), sp + ".robot").name;
        s.agent_type = text(member(sub, "agent_type", sp), sp + ".agent_type");
        if (!s_.find_agent_type(s.agent_type))
          reject(sp + ".agent_type", "agent type '" + s.agent_type + "' is not in the scenario");
        const json& path = list(member(sub, "path", sp), sp + ".path", "poses");
        for (std::size_t p = 0; p < path.size(); ++p)
          s.path.push_back(pose(path[p], sp + ".path[" + std::to_string(p) + "]"));
        s.duration = number(member(sub, "duration", sp), sp + ".duration", 1e12);
        const json& h = member(sub, "handoff", sp);
        if (!h.is_null()) {
          PlanRecord::Handoff handoff;
          handoff.template_name = text(member(h, "template", sp + ".handoff"), sp + ".handoff.template");
          handoff.placement = json_.index(member(h, "placement", sp + ".handoff"), sp + ".handoff.placement",
                                          out.placements.size(), "one of the plan's placements");
          handoff.cost = number(member(h, "cost", sp + ".handoff"), sp + ".handoff.cost", 1e12);
          s.handoff = std::move(handoff);
        }
        out.subtasks.push_back(std::move(s));
      }
    }
  }

  const scenario::Scenario& s_;
  JsonReader json_;
};

}  // namespace

schedule::Schedule schedule_of(const PlanRecord& record) {
  std::unordered_map<std::string, int> robot_index, task_index;
  for (std::size_t i = 0; i < record.robots.size(); ++i)
    robot_index.emplace(record.robots[i].name, static_cast<int>(i));
  for (std::size_t i = 0; i < record.tasks.size(); ++i) task_index.emplace(record.tasks[i], static_cast<int>(i));
  const auto index = [](const std::unordered_map<std::string, int>& of, const std::string& name) {
    const auto found = of.find(name);
    return found == of.end() ? -1 : found->second;
  };
  schedule::Schedule out;
  out.makespan = record.makespan;
  for (const auto& r : record.robots) {
    schedule::Trajectory t;
    if (!r.trajectory.empty()) {
      t = schedule::Trajectory(r.trajectory.front().t, r.trajectory.front().pose);
      for (std::size_t k = 1; k < r.trajectory.size(); ++k) t.append(r.trajectory[k].t, r.trajectory[k].pose);
    }
    out.robots.push_back(std::move(t));
  }
  for (const auto& e : record.events) {
    schedule::ScheduleEvent event;
    event.time = e.time;
    event.task = index(task_index, e.task);
    event.kind = e.kind == "pickup"    ? schedule::EventKind::pickup
                 : e.kind == "handoff" ? schedule::EventKind::handoff
                                       : schedule::EventKind::dropoff;
    event.robot = index(robot_index, e.robot);
    if (e.to) event.to = index(robot_index, *e.to);
    event.duration = e.duration;
    event.placement = e.placement;
    out.events.push_back(event);
  }
  return out;
}

PlanRecord read_plan_record(const scenario::Scenario& scenario, const std::string& text, const std::string& file) {
  const Reader reader(scenario, text, file);
  return reader.read(parse_plan_text(text, file));
}

schedule::Schedule scenario_schedule_of(const PlanRecord& record, const scenario::Scenario& scenario) {
  schedule::Schedule in_record = schedule_of(record);
  std::vector<int> index_of(record.robots.size(), -1);
  schedule::Schedule out;
  out.makespan = in_record.makespan;
  for (std::size_t r = 0; r < scenario.robots.size(); ++r) {
    out.robots.emplace_back(0.0, scenario.robots[r].start);
    for (std::size_t i = 0; i < record.robots.size(); ++i)
      if (record.robots[i].name == scenario.robots[r].name) {
        index_of[i] = static_cast<int>(r);
        if (!in_record.robots[i].empty()) out.robots.back() = in_record.robots[i];
      }
  }
  const auto mapped = [&](int i) { return i >= 0 && i < static_cast<int>(index_of.size()) ? index_of[i] : -1; };
  for (auto e : in_record.events) {
    e.robot = mapped(e.robot);
    e.to = mapped(e.to);
    out.events.push_back(e);
  }
  return out;
}

}  // namespace itplan::io
