// Pictures of scenarios and plans: the map (terrain, obstacles, roadmaps,
// template placements, the task flow with numbered hand-offs, the robots'
// start footprints, a legend and a scale bar) and the schedule's timeline
// (robots against time, hand-offs and the makespan). SVG is written as text
// with a class on every element; PNG is drawn with cairo.
// Paper: draws what its Figs. 1 and 2 draw (templates tiled into a world, the task flow).
#pragma once

#include <itplan/graph/Roadmap.hpp>
#include <itplan/planner/PlanResult.hpp>
#include <itplan/scenario/Scenario.hpp>

#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace itplan::render {

// What a map shows besides the scenario itself.
struct PlanDrawing {
  struct Leg {
    int type = -1;  // agent type index
    std::string robot;
    std::vector<geometry::Pose2> path;
    std::optional<int> handoff_placement;  // to the next leg
  };
  struct Task {
    std::string name;
    std::vector<Leg> legs;  // empty: not solved
  };
  struct Problem {
    std::optional<geometry::Point2> at;  // where, if the problem has a place
    std::string message;
  };
  std::vector<Task> tasks;
  // Roadmap edges per agent type, in world coordinates; empty for none.
  std::vector<std::vector<std::pair<geometry::Point2, geometry::Point2>>> roadmap;
  std::vector<Problem> problems;  // drawn in red
};

// The plan as planned.
PlanDrawing drawing_of(const scenario::Scenario& scenario, const planner::PlanResult& result);
// The plan as plan.json says; throws InputError naming the file, line and
// column of what does not fit the scenario.
PlanDrawing drawing_from_plan_json(const scenario::Scenario& scenario, const std::string& text,
                                   const std::string& file);
// The scenario with the placements plan.json says it was planned with
// (its `placements`: automatic ones resolved), where they differ from the
// scenario's own, so that hand-offs and docks are drawn where they were
// planned; `note` then says so. Throws InputError at a placement that does
// not fit the scenario (an unknown template, a pose that is not [x, y, theta]).
scenario::Scenario with_plan_placements(const scenario::Scenario& scenario, const std::string& text,
                                        const std::string& file, std::string& note);
// Adds the motion edges of every layer (those not found invalid).
void add_roadmap(PlanDrawing& drawing, const graph::Roadmap& roadmap);

// Where on the map a key path of the scenario is (a robot's start, a task's
// start or goal, a placement, an obstacle, a terrain region, a template's
// participant at its first placement); none for paths without a place.
std::optional<geometry::Point2> place_of(const scenario::Scenario& scenario, const std::string& path);

// The pictures' colours as "#rrggbb" and their task letters, for drawings
// made elsewhere to match them (itplan.plot): a terrain kind of the
// scenario's world, an agent type and a task by index.
std::string terrain_colour_hex(const scenario::Scenario& scenario, const std::string& kind);
std::string type_colour_hex(std::size_t type);
std::string task_colour_hex(std::size_t task);
std::string task_letter(std::size_t task);
std::string handoff_colour_hex();
std::string obstacle_colour_hex();

struct PictureOptions {
  double map_width_px = 1000;  // the world's width on the picture
  bool roadmaps = true;        // draw the roadmap edges the drawing holds
  // The viewer only: a script (with its <script> tags) run before the
  // viewer's own, which may set location.hash first (serve's live following).
  std::string viewer_prelude = {};
};

std::string map_svg(const scenario::Scenario& scenario, const PlanDrawing& drawing, const PictureOptions& options = {});
// The same picture as PNG bytes.
std::string map_png(const scenario::Scenario& scenario, const PlanDrawing& drawing, const PictureOptions& options = {});

// The animated viewer (docs/formats.md section 7): one self-contained HTML
// file with the map, and the robots and payloads of `plan_json` (plan.json's
// text) moving along its schedule. Throws InputError naming `file` when the
// plan's schedule is not as plan.json writes it.
std::string plan_html(const scenario::Scenario& scenario, const PlanDrawing& drawing, const std::string& plan_json,
                      const std::string& file, const PictureOptions& options = {});

// The schedule as a chart of robots against time.
// Events name the scenario's tasks, or those of `tasks` (a query's, PlanResult::queried).
std::string timeline_svg(const scenario::Scenario& scenario, const schedule::Schedule& schedule);
std::string timeline_svg(const scenario::Scenario& scenario, const schedule::Schedule& schedule,
                         const std::vector<scenario::Task>& tasks);
// The same chart as PNG bytes.
std::string timeline_png(const scenario::Scenario& scenario, const schedule::Schedule& schedule,
                         const std::vector<scenario::Task>& tasks);

}  // namespace itplan::render
