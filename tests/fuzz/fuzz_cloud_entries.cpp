#include <string>

#include "fuzz_entries.hpp"
#include "handloco/io/input_error.hpp"
#include "handloco/render/cloud_loader.hpp"

namespace handloco::fuzz {

void ply_loader(Bytes data) {
  try {
    (void)render::load_ply(std::string(scratch_file(data, ".ply")));
  } catch (const InputError&) {
  }
}

void pcd_loader(Bytes data) {
  try {
    (void)render::load_pcd(std::string(scratch_file(data, ".pcd")));
  } catch (const InputError&) {
  }
}

}  // namespace handloco::fuzz
