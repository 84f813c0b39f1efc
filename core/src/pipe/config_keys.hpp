#pragma once
// The configuration file's keys, one table (private to core/src/pipe): each
// leaf's path, what it holds, its range and where it lives in PipelineParams.
// The writer, the reader and the unknown-key check all walk this table, so a
// new parameter is one row here (and one in docs/comfort.md).

#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "handloco/pipe/pipeline.hpp"

namespace handloco::config_keys {

// The accessors take a mutable PipelineParams: the writer walks a copy.
struct Boolean {
  bool& (*of)(PipelineParams&);
};

// A number in [min, max], or (min, max] when min_exclusive.
struct Number {
  double& (*of)(PipelineParams&);
  double min;
  double max;
  bool min_exclusive = false;
};

// One of a few names (an enum); `choices` lists them for the message.
struct Choice {
  std::function<std::string(PipelineParams&)> get;
  std::function<bool(PipelineParams&, std::string_view)> set;  // false: not one of them
  std::string choices;
};

// A pose or null (null: the start view): {"position": [x, y, z], "orientation": [x, y, z, w]}.
struct OptionalPose {
  std::optional<Pose>& (*of)(PipelineParams&);
};

struct Key {
  std::vector<std::string> path;  // from the document's root; not empty
  std::variant<Boolean, Number, Choice, OptionalPose> value;
};

// `checked` must relate to `bound` as `relation` says ("<=" or ">"); both are
// Number keys. The pairs validate() also checks, found here with key paths.
struct Ordering {
  std::vector<std::string> checked;
  std::string relation;
  std::vector<std::string> bound;
};

// Every key, in the documented order (the order `config --print-defaults` writes).
const std::vector<Key>& all();
const std::vector<Ordering>& orderings();

// The key at `path` (nullptr if none).
const Key* find(const std::vector<std::string>& path);

}  // namespace handloco::config_keys
