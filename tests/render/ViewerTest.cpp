// plan.html as a file: self-contained, its data safe inside <script>, and a
// plan whose schedule is not as plan.json writes it refused by name. (What it
// shows is checked in a real browser: tests/io/check_viewer.py.)
#include "support/Planning.hpp"

#include <itplan/render/Picture.hpp>
#include <itplan/schedule/PlanFacts.hpp>

#include <gtest/gtest.h>

#include <array>
#include <cmath>

namespace itplan::test {
namespace {

TEST(ReservationView, OneFileWithTheMapTheDataAndTheScript) {
  const Planned p = plan_scenario(example("river"));
  const render::PlanDrawing drawing = render::drawing_of(p.loaded.scenario, p.result);
  const std::string html = render::plan_html(p.loaded.scenario, drawing, p.text, "plan.json");
  EXPECT_TRUE(html.starts_with("<!DOCTYPE html>"));
  EXPECT_NE(html.find("<svg xmlns=\"http://www.w3.org/2000/svg\""), std::string::npos);  // the map, inline
  EXPECT_EQ(html.find("<?xml"), std::string::npos);
  EXPECT_EQ(html.find(" src="), std::string::npos);
  EXPECT_EQ(html.find("<link"), std::string::npos);
  // One list item per event, in the schedule's order, hand-offs named per task.
  std::size_t items = 0;
  for (std::size_t at = html.find("<li>"); at != std::string::npos; at = html.find("<li>", at + 1)) ++items;
  EXPECT_EQ(items, p.json["schedule"]["events"].size());
  EXPECT_NE(html.find("A package: hand-off A1, truck1 to boat1"), std::string::npos);
}

// Ten payloads on the harbour had A and I in one colour: sixteen apart now
// (over 70 in RGB each pair), before the letters alone tell them apart.
TEST(ReservationView, SixteenTasksHaveSixteenColoursWellApart) {
  const Planned p = plan_scenario(example("river"));
  const std::string html =
      render::plan_html(p.loaded.scenario, render::drawing_of(p.loaded.scenario, p.result), p.text, "p");
  const std::string open = "<script id=\"scene\" type=\"application/json\">";
  const auto from = html.find(open) + open.size();
  const auto scene = nlohmann::json::parse(html.substr(from, html.find("</script>", from) - from));
  const auto& colours = scene["task_colours"];
  ASSERT_EQ(colours.size(), 16u);
  const auto rgb = [](const std::string& hex) {
    const unsigned v = std::stoul(hex.substr(1), nullptr, 16);
    return std::array<double, 3>{double(v >> 16 & 255), double(v >> 8 & 255), double(v & 255)};
  };
  for (std::size_t a = 0; a < colours.size(); ++a)
    for (std::size_t b = a + 1; b < colours.size(); ++b) {
      const auto x = rgb(colours[a].get<std::string>()), y = rgb(colours[b].get<std::string>());
      EXPECT_GT(std::hypot(x[0] - y[0], x[1] - y[1], x[2] - y[2]), 70.0) << colours[a] << " " << colours[b];
    }
}

TEST(ReservationView, NamesThatWouldCloseTheScriptAreEscaped) {
  const Planned p = plan_scenario(replaced(example("river"), "name: package", "name: \"</script><b>x\""));
  const std::string html =
      render::plan_html(p.loaded.scenario, render::drawing_of(p.loaded.scenario, p.result), p.text, "p");
  // Exactly the three script elements end: the plan's data, the scene's and the viewer's.
  std::size_t ends = 0;
  for (std::size_t at = html.find("</script>"); at != std::string::npos; at = html.find("</script>", at + 1)) ++ends;
  EXPECT_EQ(ends, 3u);
  EXPECT_NE(html.find("\\u003c/script\\u003e\\u003cb\\u003ex"), std::string::npos);
  EXPECT_NE(html.find("&lt;/script&gt;&lt;b&gt;x"), std::string::npos);  // in the event list, as text
}

// "<!--<script>" inside a script element puts the HTML tokenizer in its
// double-escaped state, where the real end tag no longer ends the element:
// the viewer's own script would become JSON text. No '<' is left in the data.
TEST(ReservationView, NoNameCanPutTheDataScriptInTheDoubleEscapedState) {
  std::string text = replaced(example("river"), "\nname: river", "\nname: \"river<!--<script>\"");
  text =
      replaced(replaced(text, "name: package", "name: \"p<!--<script>\""), "name: truck1", "name: \"t<!--<script>1\"");
  const Planned p = plan_scenario(text);
  const std::string html =
      render::plan_html(p.loaded.scenario, render::drawing_of(p.loaded.scenario, p.result), p.text, "p");
  for (const std::string id : {"plan", "scene"}) {
    const std::string open = "<script id=\"" + id + "\" type=\"application/json\">";
    const std::size_t start = html.find(open);
    ASSERT_NE(start, std::string::npos) << id;
    const std::size_t end = html.find("</script>", start);
    const std::string data = html.substr(start + open.size(), end - start - open.size());
    EXPECT_EQ(data.find('<'), std::string::npos) << id;
    EXPECT_EQ(data.find('>'), std::string::npos) << id;
    // Still the same names once read, as the browser's JSON.parse reads them.
    const auto parsed = nlohmann::json::parse(data);
    EXPECT_EQ(id == "plan" ? parsed["scenario"] : parsed["robots"][0]["name"],
              id == "plan" ? "river<!--<script>" : "t<!--<script>1");
  }
  EXPECT_NE(html.find("t\\u003c!--\\u003cscript\\u003e1"), std::string::npos);
}

// The playback speed follows the plan's horizon as the script and
// schedule::horizon define it: a robot still driving after the last event counts.
TEST(ReservationView, ThePlaybackSpeedCountsRobotsThatDriveOnAfterTheLastEvent) {
  const Planned p = plan_scenario(example("river"));
  const auto speed = [&](const nlohmann::json& plan) {
    const std::string html = render::plan_html(p.loaded.scenario, {}, plan.dump(), "p");
    const std::string open = "<script id=\"scene\" type=\"application/json\">";
    const auto from = html.find(open) + open.size();
    return nlohmann::json::parse(html.substr(from, html.find("</script>", from) - from))["speed"].get<double>();
  };
  nlohmann::json later = p.json;
  auto& trajectory = later["schedule"]["robots"][0]["trajectory"];
  nlohmann::json last = trajectory.back();
  last[0] = 600.0;  // stands where it was until 600 s
  trajectory.push_back(last);
  EXPECT_DOUBLE_EQ(speed(later), 600.0 / 30.0);
  EXPECT_DOUBLE_EQ(speed(p.json), std::max(1.0, schedule::horizon(p.result.schedule) / 30.0));
}

TEST(ReservationView, ASchedulePlanJsonWouldNotWriteIsRefused) {
  const Planned p = plan_scenario(example("river"));
  const auto refused = [&](nlohmann::json plan, const std::string& path) {
    try {
      render::plan_html(p.loaded.scenario, {}, plan.dump(), "bad.json");
    } catch (const io::InputError& e) {
      return e.diagnostics().at(0).path == path;
    }
    return false;
  };
  nlohmann::json short_sample = p.json;
  short_sample["schedule"]["robots"][1]["trajectory"][0] = {1.0, 2.0};
  EXPECT_TRUE(refused(short_sample, "schedule.robots[1].trajectory[0]"));
  nlohmann::json stranger = p.json;
  stranger["schedule"]["robots"][0]["robot"] = "nobody";
  EXPECT_TRUE(refused(stranger, "schedule.robots[0].robot"));
  nlohmann::json no_receiver = p.json;
  for (auto& e : no_receiver["schedule"]["events"])
    if (e["event"] == "handoff") e.erase("to");
  EXPECT_TRUE(refused(no_receiver, "schedule.events[1]"));
  EXPECT_NO_THROW(render::plan_html(p.loaded.scenario, {}, p.text, "plan.json"));
}

}  // namespace
}  // namespace itplan::test
