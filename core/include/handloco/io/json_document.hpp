#pragma once
// Reading a JSON file (the model, the config) into text and document, with
// every failure an InputError that names the file and, for a syntax error,
// the line and column.

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>

namespace handloco {

struct JsonDocument {
  std::string text;  // as read: parsers use it to find the line of a key
  nlohmann::json json;
};

// Throws InputError(path, line, ...) for a missing, unreadable or invalid file;
// `kind` names the file in the message ("model file not found", "is a directory,
// not a config file"). A syntax error gives its line and column.
JsonDocument read_json_document(const std::filesystem::path& path, std::string_view kind);

}  // namespace handloco
