// The configuration file: the printed defaults are complete and valid and read
// back to the same parameters; a partial file keeps the defaults elsewhere;
// unknown keys, wrong types and out-of-range values are errors naming the
// file, the line and the key path.

#include "handloco/pipe/config.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <functional>
#include <fstream>

#include "core/test_hands.hpp"
#include "handloco/io/input_error.hpp"
#include "support/test_output.hpp"

namespace handloco {
namespace {

std::filesystem::path write(const std::string& name, const std::string& text) {
  const auto path = test::output_dir() / name;
  std::ofstream(path) << text;
  return path;
}

// The message of the InputError that reading `text` throws ("" if none).
std::string error_of(const std::string& text, std::int64_t* line = nullptr) {
  try {
    load_config(write("bad.json", text));
  } catch (const InputError& e) {
    if (line != nullptr) *line = e.line();
    return e.what();
  }
  return "";
}

TEST(Config, PrintedDefaultsReadBackToTheDefaults) {
  const PipelineParams defaults = default_config();
  const std::string text = config_text(defaults);
  const PipelineParams back = load_config(write("defaults.json", text));
  EXPECT_EQ(config_text(back), text);  // every key, every value
  EXPECT_TRUE(back.filter.enabled);
  EXPECT_TRUE(back.smoothing.enabled);
  EXPECT_TRUE(back.comfort.enabled);
}

TEST(Config, PrintedDefaultsNameEveryParameter) {
  const auto j = nlohmann::json::parse(config_text(default_config()));
  for (const char* key : {"format", "hand", "handover_ms", "timing", "quality", "gesture_filter", "smoothing",
                          "locomotion", "comfort"}) {
    EXPECT_TRUE(j.contains(key)) << key;
  }
  EXPECT_EQ(j["format"], "handloco-config/1");
  EXPECT_EQ(j["gesture_filter"].size(), 7u);
  EXPECT_EQ(j["smoothing"]["position"].size(), 3u);
  EXPECT_EQ(j["locomotion"].size(), 16u);
  EXPECT_EQ(j["locomotion"]["fist_mode"], "translate");  // the reference
  EXPECT_EQ(j["locomotion"]["rotation_pivot"], "head");  // the reference
  EXPECT_EQ(j["locomotion"]["orbit"], nlohmann::json::parse(R"({"cone_half_angle_deg": 5.0, "max_range_m": 10.0})"));
  EXPECT_EQ(j["locomotion"]["home"],
            nlohmann::json::parse(R"({"enabled": true, "max_fist_ms": 400.0, "window_ms": 800.0,
                                      "max_wrist_travel_m": 0.03, "glide_ms": 1000.0,
                                      "min_median_fist_probability": 0.9, "view": null,
                                      "target": "view", "robot_behind_m": 1.5, "robot_above_m": 1.6})"));
  EXPECT_EQ(j["locomotion"]["collision"], nlohmann::json::parse(R"({"enabled": true, "radius_m": 0.25, "margin_m": 1.0})"));
  EXPECT_EQ(j["locomotion"]["speed_gain"].size(), 9u);
  // Teleport and ground following: off, as PipelineParams has them (config.cpp says why).
  EXPECT_EQ(j["locomotion"]["teleport"]["enabled"], false);
  EXPECT_EQ(j["locomotion"]["teleport"].size(), 11u);
  EXPECT_EQ(j["locomotion"]["ground"], nlohmann::json::parse(R"({"enabled": false, "eye_height_m": 1.6, "max_step_m": 0.3,
                                      "max_drop_m": 1.0, "rise_rate_mps": 0.5, "descend_rate_mps": 1.0})"));
  EXPECT_EQ(j["locomotion"]["floor"].size(), 5u);
  EXPECT_EQ(j["comfort"].size(), 6u);
  EXPECT_EQ(j["comfort"]["vignette"].size(), 5u);
}

TEST(Config, NonDefaultValuesRoundTrip) {
  PipelineParams p = default_config();
  p.hand = HandChoice::either();
  p.locomotion.direction = Direction::WorldFollowsHand;
  p.locomotion.rotation_frame = RotationFrame::Reference;
  p.locomotion.rotation_axes = RotationAxes::YawPitch;
  p.locomotion.fist_mode = FistMode::TranslateYaw;
  p.orbit = {RotationPivot::Pointed, 3.5, 7.0};
  p.home = {false, 300.0, 700.0, 0.02, 1500.0, 0.8, test::pose_at({1.5, 0.0, -2.0}, Eigen::Quaterniond(0, 0, 1, 0))};
  p.locomotion.translation_gain = 2.5;
  p.locomotion.speed_gain.enabled = true;
  p.locomotion.level_horizon = true;
  p.collision = {false, 0.4, 2.5};
  p.comfort.max_angular_speed_dps = 45.0;
  p.comfort.decelerate_on_stop = false;
  p.filter.dwell_ms = 55.5;
  p.smoothing.position.beta = 3.25;
  p.untracked_wrist_is_low_confidence = true;
  const std::string text = config_text(p);
  EXPECT_NE(text.find("\"fist_mode\": \"translate_yaw\""), std::string::npos);
  EXPECT_EQ(config_text(load_config(write("custom.json", text))), text);
}

TEST(Config, APartialFileKeepsTheOtherDefaults) {
  const PipelineParams p = load_config(write("partial.json", R"({"comfort": {"max_linear_speed_mps": 0.8}, "hand": "left"})"));
  EXPECT_EQ(p.comfort.max_linear_speed_mps, 0.8);
  EXPECT_EQ(p.hand, HandChoice(Hand::Left));
  PipelineParams expected = default_config();
  expected.comfort.max_linear_speed_mps = 0.8;
  expected.hand = Hand::Left;
  EXPECT_EQ(config_text(p), config_text(expected));
  EXPECT_EQ(config_text(load_config(write("empty.json", "{}"))), config_text(default_config()));
}

TEST(Config, UnknownKeyNamesFileLineAndPath) {
  std::int64_t line = 0;
  const std::string what = error_of("{\n  \"comfort\": {\n    \"max_linear_sped_mps\": 1.0\n  }\n}\n", &line);
  EXPECT_EQ(line, 3);
  EXPECT_NE(what.find("bad.json:3: comfort.max_linear_sped_mps: unknown key"), std::string::npos) << what;
  EXPECT_NE(what.find("max_linear_speed_mps"), std::string::npos) << what;  // lists the known keys
  EXPECT_NE(error_of(R"({"colour": 1})").find("colour: unknown key"), std::string::npos);
}

TEST(Config, OutOfRangeAndWrongTypeAreErrors) {
  std::int64_t line = 0;
  std::string what = error_of("{\"comfort\": {\n\"max_linear_speed_mps\": -1}}", &line);
  EXPECT_EQ(line, 2);
  EXPECT_NE(what.find("comfort.max_linear_speed_mps: must be > 0 and <= 100, got -1"), std::string::npos) << what;
  // A config text and a part of the message it must give.
  const struct {
    const char* text;
    const char* error;
  } cases[] = {
      {R"({"gesture_filter": {"enter_probability": 1.5}})",
       "gesture_filter.enter_probability: must be > 0 and <= 1, got 1.5"},
      {R"({"gesture_filter": {"enter_probability": 0.6, "exit_probability": 0.7}})",
       "gesture_filter.exit_probability: must be <= enter_probability (0.6), got 0.7"},
      {R"({"smoothing": {"enabled": "yes"}})", "smoothing.enabled: must be true or false, got \"yes\""},
      {R"({"locomotion": {"rotation_axes": "roll"}})",
       "locomotion.rotation_axes: must be one of \"full\", \"yaw\", \"yaw_pitch\""},
      {R"({"hand": "both"})", "hand: must be one of \"left\", \"right\", \"either\""},
      {R"({"locomotion": {"rotation_pivot": "target"}})",
       "locomotion.rotation_pivot: must be one of \"head\", \"pointed\""},
      {R"({"locomotion": {"orbit": {"cone_half_angle_deg": 60}}})",
       "locomotion.orbit.cone_half_angle_deg: must be > 0 and <= 45, got 60"},
      {R"({"locomotion": {"home": {"max_fist_ms": 0}}})", "locomotion.home.max_fist_ms: must be > 0"},
      {R"({"locomotion": {"home": {"enable": false}}})", "locomotion.home.enable: unknown key"},
      {R"({"locomotion": {"home": {"view": {"position": [1, 2]}}}})",
       "locomotion.home.view.position: must be an array of 3 numbers, got [1,2]"},
      {R"({"locomotion": {"home": {"view": {"orientation": [0, 0, 0, 0]}}}})",
       "locomotion.home.view.orientation: must be a rotation quaternion"},
      {R"({"locomotion": {"speed_gain": {"slow_speed_mps": 0.6}}})",
       "locomotion.speed_gain.fast_speed_mps: must be > slow_speed_mps (0.6)"},
      {R"({"comfort": {"vignette": {"start_angular_speed_dps": 90}}})",
       "comfort.vignette.full_angular_speed_dps: must be > start_angular_speed_dps"},
      {R"({"timing": {"max_frame_gap_ms": 0}})", "timing.max_frame_gap_ms: must be > 0"},
      {R"({"smoothing": {"position": {"beta": -2}}})", "smoothing.position.beta: must be >= 0"},
      {R"({"locomotion": {"collision": {"margin_m": -0.5}}})",
       "locomotion.collision.margin_m: must be >= 0 and <= 1000, got -0.5"},
      {R"({"locomotion": {"collision": {"enabled": 1}}})", "locomotion.collision.enabled: must be true or false, got 1"},
      {R"({"locomotion": {"collision": {"size": 1}}})",
       "locomotion.collision.size: unknown key (known here: enabled, radius_m, margin_m)"},
      {R"({"comfort": 3})", "comfort: must be an object"},
      {"[1, 2]", "must be an object"},
  };
  for (const auto& c : cases) {
    what = error_of(c.text);
    EXPECT_NE(what.find(c.error), std::string::npos) << c.text << " gave: " << what;
  }
  what = error_of("{\"locomotion\": {\n\"fist_mode\": \"yaw\"}}", &line);
  EXPECT_EQ(line, 2);
  EXPECT_NE(what.find("bad.json:2: locomotion.fist_mode: must be one of \"translate\", \"translate_yaw\""),
            std::string::npos)
      << what;
  what = error_of("{\"locomotion\": {\"collision\": {\n\n\"radius_m\": 0}}}", &line);
  EXPECT_EQ(line, 3);
  EXPECT_NE(what.find("locomotion.collision.radius_m: must be > 0 and <= 10, got 0"), std::string::npos) << what;
}

// Every key the defaults print is read and checked: walked from the printed
// file, not from the reader's table, so a key printed but not read (or read
// but not range-checked) fails here.
TEST(Config, EveryPrintedKeyIsReadAndChecked) {
  using ordered = nlohmann::ordered_json;
  const ordered defaults = ordered::parse(config_text(default_config()));
  std::size_t leaves = 0;
  std::size_t objects = 0;
  const auto dotted = [](const std::vector<std::string>& path) {
    std::string text;
    for (const std::string& key : path) text += (text.empty() ? "" : ".") + key;
    return text;
  };
  // Sets the value at `path` in a copy of the defaults; returns its error and line.
  const auto error_with = [&](const std::vector<std::string>& path, const ordered& value, std::int64_t& line) {
    ordered doc = defaults;
    ordered* at = &doc;
    for (const std::string& key : path) at = &(*at)[key];
    *at = value;
    return error_of(doc.dump(2), &line);
  };
  std::function<void(const ordered&, std::vector<std::string>)> walk = [&](const ordered& j,
                                                                            std::vector<std::string> path) {
    if (j.is_object() && !(path.size() == 3 && path[2] == "view")) {
      ++objects;
      std::vector<std::string> unknown = path;
      unknown.push_back("no_such_key");
      std::int64_t line = 0;
      EXPECT_NE(error_with(unknown, 1, line).find(dotted(unknown) + ": unknown key"), std::string::npos)
          << dotted(unknown);
      for (const auto& [key, value] : j.items()) {
        std::vector<std::string> child = path;
        child.push_back(key);
        walk(value, child);
      }
      return;
    }
    if (path == std::vector<std::string>{"format"}) return;
    ++leaves;
    // A list is the wrong type for every key (a view must be an object or null).
    std::int64_t line = 0;
    const std::string what = error_with(path, ordered::array({1, 2}), line);
    EXPECT_NE(what.find(dotted(path) + ": must be"), std::string::npos) << dotted(path) << " gave: " << what;
    EXPECT_GT(line, 0) << dotted(path);
    if (j.is_number()) {
      EXPECT_NE(error_with(path, -1e9, line).find(dotted(path) + ": must be >"), std::string::npos) << dotted(path);
      EXPECT_NE(error_with(path, 1e9, line).find(dotted(path) + ": must be >"), std::string::npos) << dotted(path);
    }
  };
  walk(defaults, {});
  // Every parameter and object printed today (the root counted): a key lost
  // from the printed file shows here; a new one updates these and docs/comfort.md.
  EXPECT_EQ(leaves, 100u);
  EXPECT_EQ(objects, 20u);
}

TEST(Config, FormatAndSyntax) {
  EXPECT_NE(error_of(R"({"format": "handloco-config/2"})").find("format: unsupported \"handloco-config/2\""),
            std::string::npos);
  std::int64_t line = 0;
  const std::string what = error_of("{\n  \"hand\": \"left\",\n  oops\n}", &line);
  EXPECT_EQ(line, 3);
  EXPECT_NE(what.find("invalid JSON"), std::string::npos) << what;
}

TEST(Config, MissingFileIsAnError) {
  try {
    load_config("/no/such/config.json");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("/no/such/config.json: config file not found"), std::string::npos);
  }
}

}  // namespace
}  // namespace handloco
