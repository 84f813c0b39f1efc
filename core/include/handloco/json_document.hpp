#pragma once
// Reading a JSON file (the model, the config) into text and document, with
// every failure an InputError that names the file and, for a syntax error,
// the line.

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>

namespace handloco {

// How one kind of file words its errors. The model's and the config's have
// grown apart a little; each keeps its own.
struct JsonFileErrors {
  // "model": "model file not found", "is a directory, not a model file",
  // "cannot open model file: <strerror>", "cannot read model file".
  std::string_view kind;
  // A stat that fails for another reason than a missing file (permissions, a
  // file where a folder should be): "cannot access: <reason>". Otherwise such
  // a file is "not found".
  bool access_errors = false;
  // A syntax error's column: "invalid JSON at column C: <what>" rather than
  // "invalid JSON: <what>" (the line is the InputError's either way).
  bool syntax_error_column = false;
  // Other nlohmann errors (number overflow) without their
  // "[json.exception.<id>] " prefix.
  bool strip_exception_id = false;
};

struct JsonDocument {
  std::string text;  // as read: parsers use it to find the line of a key
  nlohmann::json json;
};

// Throws InputError(path, line, ...) for a missing, unreadable or invalid file.
JsonDocument read_json_document(const std::filesystem::path& path, const JsonFileErrors& errors);

}  // namespace handloco
