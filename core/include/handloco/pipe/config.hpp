#pragma once
// The configuration file: every parameter of the per-frame pipe (gesture
// filter, smoothing, locomotion, comfort, handedness, timing) in one JSON file.
//
//   {"format": "handloco-config/1",          // optional; if present, exactly this
//    "hand": "right",                         // left | right | either
//    "handover_ms": 1000,
//    "timing": {...}, "quality": {...}, "interlock": {...}, "gesture_filter": {...},
//    "smoothing": {...}, "locomotion": {...}, "comfort": {...}}
//
// Every key is optional: a missing key keeps its default (default_config(),
// the recommended settings; `handloco config --print-defaults` prints them all
// as a complete, valid file). An unknown key, a value of the wrong type or one
// out of its range is an InputError naming the file, the line where the key
// was found (when it can be found) and the key path, e.g.
//   my.json:7: comfort.max_linear_speed_mps: must be > 0 and <= 100, got -1
// docs/comfort.md lists every key with its unit, range and default.

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>

#include "handloco/pipe/pipeline.hpp"

namespace handloco {

inline constexpr std::string_view kConfigFormat = "handloco-config/1";

// The recommended settings: filter, smoothing and comfort on.
PipelineParams default_config();

// The complete document for `params`, keys in the documented order.
nlohmann::ordered_json config_to_json(const PipelineParams& params);
// config_to_json(params) as text (2-space indent, trailing newline).
std::string config_text(const PipelineParams& params);

// Reads a document over default_config(). `source_name` names the file in
// errors; `text`, if given, is the document's text, used to find key lines.
PipelineParams parse_config(const nlohmann::json& document, const std::string& source_name,
                            std::string_view text = {});

// Reads and validates a config file (InputError: file:line: what).
PipelineParams load_config(const std::filesystem::path& path);

}  // namespace handloco
