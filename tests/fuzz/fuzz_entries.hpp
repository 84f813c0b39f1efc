#pragma once
// One entry per fuzzed parser. Each feeds the bytes to the parser the way a
// user's file reaches it and accepts exactly two outcomes: the input parses,
// or the parser rejects it with InputError (file:line: what). Anything else —
// another exception, a crash, a sanitizer finding, a huge allocation — escapes
// and is a bug. The same entries run under libFuzzer (tests/fuzz, the `fuzz`
// preset) and, over the seeds and every saved crash, in the ordinary test
// suites (test_fuzz_regressions), so a fixed crash stays fixed everywhere.

#include <cstddef>
#include <cstdint>
#include <span>
#include <string_view>

namespace handloco::fuzz {

using Bytes = std::span<const std::uint8_t>;

// core: capture CSV v1 (every row read), model JSON, config JSON.
void capture_reader(Bytes data);
void model_file(Bytes data);
void config_file(Bytes data);
// render: the PLY and PCD loaders (through a temporary file: they read files).
void ply_loader(Bytes data);
void pcd_loader(Bytes data);

// Writes the bytes to a file of this process under the temporary directory and
// returns its path; the next call reuses (overwrites) it.
std::string_view scratch_file(Bytes data, std::string_view extension);

}  // namespace handloco::fuzz
