// Reading a JSON file: what load_model and load_config share.

#include "handloco/io/json_document.hpp"

#include <algorithm>
#include <cerrno>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <iterator>
#include <system_error>

#include "handloco/io/input_error.hpp"

namespace handloco {

using nlohmann::json;

JsonDocument read_json_document(const std::filesystem::path& path, std::string_view kind_name) {
  const std::string name = path.string();
  const std::string kind(kind_name);
  std::error_code ec;
  const auto status = std::filesystem::status(path, ec);
  if (ec && ec != std::errc::no_such_file_or_directory)
    throw InputError(name, 0, "cannot access: " + ec.message());
  if (!std::filesystem::exists(status)) throw InputError(name, 0, kind + " file not found");
  if (std::filesystem::is_directory(status)) throw InputError(name, 0, "is a directory, not a " + kind + " file");
  std::ifstream file(path, std::ios::binary);
  if (!file) throw InputError(name, 0, "cannot open " + kind + " file: " + std::strerror(errno));
  JsonDocument document;
  document.text.assign(std::istreambuf_iterator<char>(file), std::istreambuf_iterator<char>());
  if (file.bad()) throw InputError(name, 0, "cannot read " + kind + " file");

  const std::string& text = document.text;
  try {
    document.json = json::parse(text);
  } catch (const json::parse_error& e) {
    // e.byte counts the characters read, the offending one included.
    const std::size_t offset = std::min(e.byte > 0 ? e.byte - 1 : 0, text.size());
    // nlohmann's text is "[json.exception.parse_error.101] parse error at line L, column C: what";
    // keep only "what": the line goes into InputError, the column into the message.
    std::string what = e.what();
    if (const auto colon = what.find(": ", what.find("parse error")); colon != std::string::npos) {
      what = what.substr(colon + 2);
    }
    const auto line = static_cast<std::int64_t>(
        1 + std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(offset), '\n'));
    const std::size_t line_start = offset == 0 ? 0 : text.rfind('\n', offset - 1) + 1;  // npos + 1 == 0
    throw InputError(name, line, "invalid JSON at column " + std::to_string(offset - line_start + 1) + ": " + what);
  } catch (const json::exception& e) {
    // e.g. out_of_range.406 "number overflow parsing '1e400'", which carries no position.
    std::string what = e.what();
    if (const auto bracket = what.find("] "); what.starts_with("[") && bracket != std::string::npos) {
      what = what.substr(bracket + 2);
    }
    throw InputError(name, 0, "invalid JSON: " + what);
  }
  return document;
}

}  // namespace handloco
