// libFuzzer's entry point for one parser; HANDLOCO_FUZZ_ENTRY names it
// (fuzz_entries.hpp). Built only by the `fuzz` preset (clang, -fsanitize=fuzzer).
#include "fuzz_entries.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  handloco::fuzz::HANDLOCO_FUZZ_ENTRY(handloco::fuzz::Bytes(data, size));
  return 0;
}
