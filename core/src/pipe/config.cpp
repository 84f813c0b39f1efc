// The configuration file; config.hpp has the format, docs/comfort.md the keys.

#include "handloco/pipe/config.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <utility>
#include <variant>
#include <vector>

#include "handloco/io/input_error.hpp"
#include "handloco/io/json_document.hpp"
#include "config_keys.hpp"

namespace handloco {
namespace {

using json = nlohmann::json;
using ordered = nlohmann::ordered_json;

// The line of a key path in the text: each component is searched as "name":
// after the previous one. Good for what people write by hand; 0 if not found.
std::int64_t line_of_key(std::string_view text, const std::vector<std::string>& path) {
  if (text.empty() || path.empty()) return 0;
  std::size_t at = 0;
  for (const std::string& key : path) {
    const std::string quoted = "\"" + key + "\"";
    for (;;) {
      at = text.find(quoted, at);
      if (at == std::string_view::npos) return 0;
      std::size_t after = at + quoted.size();
      while (after < text.size() && (text[after] == ' ' || text[after] == '\t' || text[after] == '\r' ||
                                     text[after] == '\n')) {
        ++after;
      }
      if (after < text.size() && text[after] == ':') {
        at = after + 1;
        break;
      }
      at += quoted.size();  // the name as a value, not a key: look further
    }
  }
  return 1 + std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(at), '\n');
}

// Reads values at key paths, failing with the file, the line and the path.
class Reader {
 public:
  using Path = std::vector<std::string>;

  Reader(std::string source, std::string_view text) : source_(std::move(source)), text_(text) {}

  [[noreturn]] void fail(const Path& path, const std::string& what) const {
    std::string dotted;
    for (const std::string& key : path) dotted += (dotted.empty() ? "" : ".") + key;
    throw InputError(source_, line_of_key(text_, path), (dotted.empty() ? "" : dotted + ": ") + what);
  }

  // `j` must be an object with only `known` keys.
  void object(const json& j, const Path& path, const std::vector<std::string>& known) const {
    if (!j.is_object()) fail(path, "must be an object, got " + j.dump());
    for (const auto& [key, value] : j.items()) {
      if (std::find(known.begin(), known.end(), key) == known.end()) {
        std::string list;
        for (const std::string& k : known) list += (list.empty() ? "" : ", ") + k;
        fail(with(path, key), "unknown key (known here: " + list + ")");
      }
    }
  }

  bool boolean(const json& j, const Path& path) const {
    if (!j.is_boolean()) fail(path, "must be true or false, got " + j.dump());
    return j.get<bool>();
  }

  double number(const json& j, const Path& path, const config_keys::Number& range) const {
    if (!j.is_number()) fail(path, "must be a number, got " + j.dump());
    const double x = j.get<double>();
    const bool low_ok = range.min_exclusive ? x > range.min : x >= range.min;
    if (!std::isfinite(x) || !low_ok || x > range.max) {
      std::ostringstream message;
      message << "must be " << (range.min_exclusive ? "> " : ">= ") << range.min << " and <= " << range.max
              << ", got " << j.dump();
      fail(path, message.str());
    }
    return x;
  }

  void choice(const json& j, const Path& path, const config_keys::Choice& choice, PipelineParams& p) const {
    if (!j.is_string() || !choice.set(p, j.get<std::string>())) {
      fail(path, (choice.choices.starts_with('"') ? "must be one of " : "must be ") + choice.choices + ", got " + j.dump());
    }
  }

  // An array of exactly N finite numbers, each within +-limit.
  template <std::size_t N>
  std::array<double, N> numbers(const json& j, const Path& path, double limit) const {
    const std::string want = "must be an array of " + std::to_string(N) + " numbers, got ";
    if (!j.is_array() || j.size() != N) fail(path, want + j.dump());
    std::array<double, N> out{};
    for (std::size_t i = 0; i < N; ++i) {
      const json& x = j[i];
      if (!x.is_number() || !std::isfinite(x.get<double>()) || std::abs(x.get<double>()) > limit) {
        fail(path, want + j.dump());
      }
      out[i] = x.get<double>();
    }
    return out;
  }

  // A pose, or nullopt for null (the start view).
  std::optional<Pose> optional_pose(const json& j, const Path& path) const {
    if (j.is_null()) return std::nullopt;
    object(j, path, {"position", "orientation"});
    std::array<double, 3> position{0.0, 0.0, 0.0};
    std::array<double, 4> orientation{0.0, 0.0, 0.0, 1.0};
    if (const json* at = find(j, "position")) position = numbers<3>(*at, with(path, "position"), 1e6);
    if (const json* at = find(j, "orientation")) orientation = numbers<4>(*at, with(path, "orientation"), 1e6);
    const double norm = std::hypot(orientation[0], orientation[1], orientation[2]) + std::abs(orientation[3]);
    if (!(norm > 1e-6)) fail(with(path, "orientation"), "must be a rotation quaternion [x, y, z, w], not zero");
    Pose view;
    view.position = Eigen::Vector3d(position[0], position[1], position[2]);
    view.orientation = Eigen::Quaterniond(orientation[3], orientation[0], orientation[1], orientation[2]).normalized();
    return view;
  }

  static const json* find(const json& j, std::string_view key) {
    auto it = j.find(key);
    return it == j.end() ? nullptr : &*it;
  }

  static Path with(Path path, std::string_view key) {
    path.emplace_back(key);
    return path;
  }

 private:
  std::string source_;
  std::string_view text_;
};

// The names one level below `prefix` in the key table, in its order, and
// whether each is an object of keys (true) or a key.
std::vector<std::pair<std::string, bool>> children_of(const Reader::Path& prefix) {
  std::vector<std::pair<std::string, bool>> children;
  for (const config_keys::Key& key : config_keys::all()) {
    if (key.path.size() <= prefix.size() || !std::equal(prefix.begin(), prefix.end(), key.path.begin())) continue;
    const std::string& name = key.path[prefix.size()];
    const bool is_object = key.path.size() > prefix.size() + 1;
    auto it = std::find_if(children.begin(), children.end(), [&name](const auto& child) { return child.first == name; });
    if (it == children.end()) {
      children.emplace_back(name, is_object);
    } else {
      it->second = it->second || is_object;
    }
  }
  return children;
}

// Every object on the way to a key must be one, with only the table's keys.
void check_objects(const Reader& r, const json& j, const Reader::Path& path) {
  const auto children = children_of(path);
  std::vector<std::string> known;
  if (path.empty()) known.emplace_back("format");
  for (const auto& [name, is_object] : children) known.push_back(name);
  r.object(j, path, known);
  for (const auto& [name, is_object] : children) {
    const json* child = Reader::find(j, name);
    if (is_object && child != nullptr) check_objects(r, *child, Reader::with(path, name));
  }
}

// The value at `path` in a document whose objects check_objects() has passed.
const json* value_at(const json& doc, const Reader::Path& path) {
  const json* at = &doc;
  for (const std::string& name : path) {
    at = Reader::find(*at, name);
    if (at == nullptr) return nullptr;
  }
  return at;
}

template <typename... Visitors>
struct overloaded : Visitors... {
  using Visitors::operator()...;
};
template <typename... Visitors>
overloaded(Visitors...) -> overloaded<Visitors...>;

}  // namespace

PipelineParams default_config() {
  PipelineParams p;
  p.hand = Hand::Right;
  p.handover_ms = 1000.0;
  p.timing.max_frame_gap_ms = 100.0;
  p.untracked_wrist_is_low_confidence = false;

  // Measured with `handloco tune-filter` on the synthesizer's sequences and a
  // model trained on synthetic frames (docs/comfort.md, "Choosing the filter
  // defaults"); to be re-measured with the bundled model and real recordings.
  // The interlock (interlock.hpp): motion only where the finger states agree
  // with the MLP; thresholds from the synthesizer (docs/interlock.md).
  p.interlock.enabled = true;

  p.filter.enabled = true;
  p.filter.enter_probability = 0.9;
  p.filter.exit_probability = 0.4;
  p.filter.dwell_ms = 30.0;
  p.filter.exit_dwell_ms = 0.0;
  p.filter.resume_window_ms = 1000.0;
  p.filter.probability_time_constant_ms = 0.0;

  p.smoothing.enabled = true;
  p.smoothing.position = {1.0, 20.0, 1.0};
  p.smoothing.orientation = {1.0, 2.0, 1.0};

  // locomotion: the reference design's mapping, pivoting about the head.
  p.locomotion.pivot_about_head = true;
  // Home: two short still fists (home.hpp); measured never to fire on the
  // synthesizer's random sessions or the demo (docs/locomotion.md).
  p.home.enabled = true;
  // Teleport and ground following stay off (PipelineParams' defaults): both
  // need a map, and they change what a held point (the view holds once the
  // aim arms) and a fist's vertical motion (the floor decides the height) do,
  // so a replay of any capture keeps its measured trajectory unless asked
  // (`replay --teleport`, `--ground`, or the config).

  p.comfort.enabled = true;
  p.comfort.max_linear_speed_mps = 1.4;
  p.comfort.max_linear_acceleration_mps2 = 5.0;
  p.comfort.max_angular_speed_dps = 60.0;
  p.comfort.decelerate_on_stop = true;
  return p;
}

nlohmann::ordered_json config_to_json(const PipelineParams& params) {
  PipelineParams p = params;  // the keys' accessors take a mutable one
  ordered j;
  j["format"] = std::string(kConfigFormat);
  for (const config_keys::Key& key : config_keys::all()) {
    ordered* parent = &j;
    for (std::size_t i = 0; i + 1 < key.path.size(); ++i) parent = &(*parent)[key.path[i]];
    (*parent)[key.path.back()] = std::visit(
        overloaded{
            [&p](const config_keys::Boolean& k) { return ordered(k.of(p)); },
            [&p](const config_keys::Number& k) { return ordered(k.of(p)); },
            [&p](const config_keys::Choice& k) { return ordered(k.get(p)); },
            [&p](const config_keys::OptionalPose& k) {
              const std::optional<Pose>& view = k.of(p);
              if (!view) return ordered(nullptr);  // the start view
              const Eigen::Vector3d& x = view->position;
              const Eigen::Quaterniond& q = view->orientation;
              return ordered{{"position", {x.x(), x.y(), x.z()}}, {"orientation", {q.x(), q.y(), q.z(), q.w()}}};
            },
        },
        key.value);
  }
  return j;
}

std::string config_text(const PipelineParams& params) { return config_to_json(params).dump(2) + "\n"; }

PipelineParams parse_config(const json& doc, const std::string& source_name, std::string_view text) {
  const Reader r(source_name, text);
  PipelineParams p = default_config();
  check_objects(r, doc, {});
  if (const json* f = Reader::find(doc, "format")) {
    if (!f->is_string() || f->get<std::string>() != kConfigFormat) {
      r.fail({"format"}, "unsupported " + f->dump() + "; this build reads \"" + std::string(kConfigFormat) + "\"");
    }
  }
  for (const config_keys::Key& key : config_keys::all()) {
    const json* j = value_at(doc, key.path);
    if (j == nullptr) continue;  // the default stays
    std::visit(overloaded{
                   [&](const config_keys::Boolean& k) { k.of(p) = r.boolean(*j, key.path); },
                   [&](const config_keys::Number& k) { k.of(p) = r.number(*j, key.path, k); },
                   [&](const config_keys::Choice& k) { r.choice(*j, key.path, k, p); },
                   [&](const config_keys::OptionalPose& k) { k.of(p) = r.optional_pose(*j, key.path); },
               },
               key.value);
  }
  for (const config_keys::Ordering& pair : config_keys::orderings()) {
    const double checked = std::get<config_keys::Number>(config_keys::find(pair.checked)->value).of(p);
    const double bound = std::get<config_keys::Number>(config_keys::find(pair.bound)->value).of(p);
    const bool holds = pair.relation == "<=" ? checked <= bound : checked > bound;
    if (!holds) {
      r.fail(pair.checked, "must be " + pair.relation + " " + pair.bound.back() + " (" + json(bound).dump() +
                               "), got " + json(checked).dump());
    }
  }
  // Everything validate() checks has been checked above with key paths; this is a backstop.
  try {
    validate(p);
  } catch (const std::invalid_argument& e) {
    r.fail({}, e.what());
  }
  return p;
}

PipelineParams load_config(const std::filesystem::path& path) {
  const JsonDocument document = read_json_document(path, "config");
  return parse_config(document.json, path.string(), document.text);
}

}  // namespace handloco
