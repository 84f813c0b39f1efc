#include <sstream>
#include <string>

#include "fuzz_entries.hpp"
#include "handloco/io/capture_reader.hpp"
#include "handloco/pipe/config.hpp"
#include "handloco/io/input_error.hpp"
#include "handloco/pipe/model_file.hpp"

namespace handloco::fuzz {

void capture_reader(Bytes data) {
  std::istringstream in(std::string(reinterpret_cast<const char*>(data.data()), data.size()));
  try {
    CaptureReader reader(in, "fuzz.capture.csv");
    CaptureRow row;
    while (reader.next(row)) {
    }
  } catch (const InputError&) {
  }
}

void model_file(Bytes data) {
  try {
    (void)load_model(std::string(scratch_file(data, ".json")));
  } catch (const InputError&) {
  }
}

void config_file(Bytes data) {
  try {
    (void)load_config(std::string(scratch_file(data, ".json")));
  } catch (const InputError&) {
  }
}

}  // namespace handloco::fuzz
