// plan.html: the map as plan.svg draws it, with the schedule played over it
// by a small script. One file: script, style and data inline, no network.
#include <itplan/core/Numbers.hpp>
#include <itplan/io/JsonReader.hpp>
#include <itplan/io/PlanText.hpp>
#include "../picture/MapFrame.hpp"
#include "../picture/Palette.hpp"
#include "ViewerAssets.hpp"

#include <itplan/geometry/Footprint.hpp>
#include <itplan/io/Diagnostic.hpp>
#include <itplan/render/Picture.hpp>

#include <nlohmann/json.hpp>

#include <cmath>
#include <map>

namespace itplan::render {
namespace {

using nlohmann::json;

// JSON inside <script>: "</script" would end the element early and "<!--"
// would put the HTML tokenizer in its double-escaped state, where the real
// end tag no longer ends it. Outside strings JSON has no '<' or '>', and
// inside them "\u003c" reads the same.
std::string script_safe(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (const char c : text) {
    if (c == '<')
      out += "\\u003c";
    else if (c == '>')
      out += "\\u003e";
    else
      out += c;
  }
  return out;
}

std::string html_escape(const std::string& text) { return picture::xml_escape(text); }

bool known_robot(const scenario::Scenario& s, const std::string& name) {
  for (const auto& robot : s.robots)
    if (robot.name == name) return true;
  return false;
}

bool finite_numbers(const json& v, std::size_t n) {
  if (!v.is_array() || v.size() != n) return false;
  for (const auto& x : v)
    if (!x.is_number() || !std::isfinite(x.get<double>())) return false;
  return true;
}

// What the script reads of plan.json, checked so that it never meets a
// shape it does not expect (render takes plan.json from anywhere).
void check_schedule(const scenario::Scenario& s, const json& plan, const std::string& text, const std::string& file) {
  const io::JsonReader read(text, file);
  const auto reject = [&](const std::string&, const std::string& path, const std::string& message) {
    read.reject(path, message);
  };
  if (!plan.contains("schedule")) return;
  const json& sc = plan["schedule"];
  if (!sc.is_object() || !sc.contains("robots") || !sc["robots"].is_array() || !sc.contains("events") ||
      !sc["events"].is_array())
    reject(file, "schedule", "expected {makespan, robots, events}");
  if (sc.contains("makespan")) read.seconds(sc["makespan"], "schedule.makespan");
  for (std::size_t i = 0; i < sc["robots"].size(); ++i) {
    const json& r = sc["robots"][i];
    const std::string path = "schedule.robots[" + std::to_string(i) + "]";
    if (!r.is_object() || !r.contains("robot") || !r["robot"].is_string() || !r.contains("trajectory") ||
        !r["trajectory"].is_array())
      reject(file, path, "expected {robot, trajectory}");
    if (!known_robot(s, r["robot"].get<std::string>()))
      reject(file, path + ".robot", "unknown robot '" + r["robot"].get<std::string>() + "'");
    for (std::size_t k = 0; k < r["trajectory"].size(); ++k)
      if (!finite_numbers(r["trajectory"][k], 4))
        reject(file, path + ".trajectory[" + std::to_string(k) + "]", "expected [t, x, y, theta]");
  }
  for (std::size_t i = 0; i < sc["events"].size(); ++i) {
    const json& e = sc["events"][i];
    const std::string path = "schedule.events[" + std::to_string(i) + "]";
    if (!e.is_object() || !e.contains("time") || !e["time"].is_number() || !e.contains("event") ||
        !e["event"].is_string() || !e.contains("robot") || !e["robot"].is_string() || !e.contains("task") ||
        !e["task"].is_string())
      reject(file, path, "expected {time, task, event, robot}");
    read.seconds(e["time"], path + ".time");
    if (e.contains("duration")) read.seconds(e["duration"], path + ".duration");
    if (!known_robot(s, e["robot"].get<std::string>()))
      reject(file, path + ".robot", "unknown robot '" + e["robot"].get<std::string>() + "'");
    if (e["event"] == "handoff" && (!e.contains("to") || !e["to"].is_string() || !e.contains("duration")))
      reject(file, path, "expected a hand-off's 'to' and 'duration'");
    if (e.contains("to") && (!e["to"].is_string() || !known_robot(s, e["to"].get<std::string>())))
      reject(file, path + ".to", "expected the name of a robot of the scenario");
  }
}

json scene_of(const scenario::Scenario& s, const picture::MapFrame& f, double horizon) {
  json types = json::array();
  for (std::size_t t = 0; t < s.agent_types.size(); ++t) {
    const auto& type = s.agent_types[t];
    json j{{"name", type.name},
           {"colour", picture::type_colour(t).hex()},
           {"radius", geometry::bounding_radius(type.footprint)}};
    if (const auto* c = std::get_if<geometry::CircleFootprint>(&type.footprint)) {
      j["circle"] = c->radius;
    } else {
      json polygon = json::array();
      for (const auto& p : geometry::world_vertices(type.footprint, {0, 0, 0})) polygon.push_back({p.x(), p.y()});
      j["polygon"] = polygon;
    }
    types.push_back(j);
  }
  json robots = json::array();
  for (const auto& r : s.robots) robots.push_back({{"name", r.name}, {"type", s.agent_type_index(r.type)}});
  json colours = json::array();
  for (std::size_t k = 0; k < picture::kTaskColours; ++k) colours.push_back(picture::task_colour(k).hex());
  return {{"frame",
           {{"left", f.left},
            {"top", f.top},
            {"scale", f.scale},
            {"xmin", f.xmin},
            {"ymax", f.ymax},
            {"width", f.width},
            {"height", f.height}}},
          {"types", types},
          {"robots", robots},
          {"task_colours", colours},
          // Played in about 30 s whatever the makespan, never slower than real time.
          {"speed", std::max(1.0, horizon / 30.0)}};
}

std::string event_text(const json& e, std::map<std::string, int>& handoffs,
                       const std::map<std::string, std::size_t>& letters) {
  const std::string time = core::fixed_text(e["time"].get<double>(), 2) + " s";
  const std::string task = e["task"].get<std::string>();
  const auto letter = letters.find(task);
  const std::string tag = letter == letters.end() ? "" : picture::task_letter(letter->second);
  const std::string kind = e["event"].get<std::string>();
  std::string out = std::string(time) + " " + tag + " " + task + ": ";
  if (kind == "handoff")
    return out + "hand-off " + tag + std::to_string(++handoffs[task]) + ", " + e["robot"].get<std::string>() + " to " +
           e["to"].get<std::string>();
  return out + kind + " by " + e["robot"].get<std::string>();
}

}  // namespace

std::string plan_html(const scenario::Scenario& s, const PlanDrawing& drawing, const std::string& plan_text,
                      const std::string& file, const PictureOptions& options) {
  const json plan = io::parse_plan_text(plan_text, file);
  check_schedule(s, plan, plan_text, file);
  const picture::MapFrame frame = picture::map_frame(s, drawing, options);
  std::string svg = map_svg(s, drawing, options);
  if (svg.starts_with("<?xml")) svg = svg.substr(svg.find('\n') + 1);

  double horizon = 0;
  std::string events;
  if (plan.contains("schedule")) {
    horizon = plan["schedule"].value("makespan", 0.0);
    std::map<std::string, std::size_t> letters;
    if (plan.contains("tasks") && plan["tasks"].is_array())
      for (std::size_t k = 0; k < plan["tasks"].size(); ++k)
        if (plan["tasks"][k].is_object() && plan["tasks"][k].contains("task") && plan["tasks"][k]["task"].is_string())
          letters.emplace(plan["tasks"][k]["task"].get<std::string>(), k);
    // The horizon as schedule::horizon and the script define it: robots
    // still drive to where they stay after the last event.
    for (const auto& r : plan["schedule"]["robots"])
      if (!r["trajectory"].empty()) horizon = std::max(horizon, r["trajectory"].back()[0].get<double>());
    std::map<std::string, int> handoffs;
    for (const auto& e : plan["schedule"]["events"]) {
      horizon = std::max(horizon, e["time"].get<double>() + e.value("duration", 0.0));
      events += "<li>" + html_escape(event_text(e, handoffs, letters)) + "</li>\n";
    }
  }
  const std::string title = "itplan: " + (s.name.empty() ? std::string("scenario") : s.name);
  const std::string width = core::number_text(frame.width), height = core::number_text(frame.height);
  const std::string size =
      "width=\"" + width + "\" height=\"" + height + "\" viewBox=\"0 0 " + width + " " + height + "\"";
  std::string out;
  out += "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>" + html_escape(title) +
         "</title>\n<style>\n" + viewer::kStyle + "</style>\n</head>\n<body>\n";
  out += options.viewer_prelude;
  out +=
      "<div id=\"controls\"><button id=\"play\" type=\"button\">Play</button>"
      "<select id=\"speed\" aria-label=\"speed\"><option value=\"auto\">auto</option><option value=\"1\">1x</option>"
      "<option value=\"10\">10x</option><option value=\"60\">60x</option><option value=\"600\">600x</option>"
      "</select>"
      "<input id=\"slider\" type=\"range\" min=\"0\" max=\"1\" step=\"0.01\" value=\"0\" aria-label=\"time\">"
      "<span id=\"clock\">0.00 s</span>"
      "<button id=\"zoom-in\" type=\"button\" title=\"zoom in\">+</button>"
      "<button id=\"zoom-out\" type=\"button\" title=\"zoom out\">&#8722;</button>"
      "<button id=\"fit\" type=\"button\" title=\"the whole map\">Fit</button>"
      "<select id=\"follow\" aria-label=\"follow a robot\"><option value=\"\">follow: none</option></select>"
      "<span id=\"title\">" +
      html_escape(title) + "</span></div>\n";
  out += "<div id=\"main\">\n<div id=\"stage\">\n";
  out += "<div id=\"base\">" + svg + "</div>\n<svg id=\"live\" xmlns=\"http://www.w3.org/2000/svg\" " + size +
         "></svg>\n<div id=\"scalebar\"></div>\n<div id=\"tip\" hidden></div>\n</div>\n";
  out += "<div id=\"side\"><ol id=\"events\">\n" + events + "</ol></div>\n</div>\n";
  out += "<svg id=\"strip\" xmlns=\"http://www.w3.org/2000/svg\" aria-label=\"timeline\"></svg>\n";
  out += "<script id=\"plan\" type=\"application/json\">" + script_safe(plan.dump()) + "</script>\n";
  out += "<script id=\"scene\" type=\"application/json\">" + script_safe(scene_of(s, frame, horizon).dump()) +
         "</script>\n";
  out += "<script>\n" + std::string(viewer::kScript) + "</script>\n</body>\n</html>\n";
  return out;
}

}  // namespace itplan::render
