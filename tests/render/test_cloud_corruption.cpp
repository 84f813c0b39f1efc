// Damaged files, systematically: every truncation and many random byte
// changes of valid PLY and PCD files either load or throw InputError, never
// crash, hang or throw anything else (run under the sanitizers, this also
// checks that no damaged file makes the loaders read or write out of bounds).

#include <gtest/gtest.h>

#include <random>
#include <string>

#include "cloud_test_support.hpp"
#include "handloco/render/cloud_loader.hpp"
#if HANDLOCO_HAS_PCL
#include "handloco/render/pcl_reference.hpp"
#endif
#include "handloco/render/ply_writer.hpp"

namespace handloco::render {
namespace {


std::string read_all(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// Loads `bytes` from a file; fails the test unless it loads or throws InputError.
void load_or_input_error(const std::filesystem::path& path, const std::string& bytes, const std::string& what) {
  test::write_bytes(path, bytes);
  try {
    (void)load_point_cloud(path);
  } catch (const InputError&) {
  } catch (const std::exception& error) {
    ADD_FAILURE() << what << ": " << error.what();
  }
}

class Corruption : public ::testing::TestWithParam<const char*> {
 protected:
  // A small valid file of the kind named by the parameter.
  std::string original() {
    const std::string kind = GetParam();
    const PointCloud cloud = test::random_cloud(40, 13);
    const auto path = dir_ / ("original" + std::string(kind.starts_with("pcd") ? ".pcd" : ".ply"));
    if (kind == "ply_binary") write_ply(cloud, path, {PlyEncoding::BinaryLittleEndian, true, "x"});
    if (kind == "ply_big_endian") write_ply(cloud, path, {PlyEncoding::BinaryBigEndian, false, "x"});
    if (kind == "ply_ascii") write_ply(cloud, path, {PlyEncoding::Ascii, false, "x"});
#if HANDLOCO_HAS_PCL
    if (kind == "pcd_binary") save_point_cloud_with_pcl(cloud, path, PclFileFormat::PcdBinary);
    if (kind == "pcd_compressed") save_point_cloud_with_pcl(cloud, path, PclFileFormat::PcdBinaryCompressed);
    if (kind == "pcd_ascii") save_point_cloud_with_pcl(cloud, path, PclFileFormat::PcdAscii);
#endif
    return read_all(path);
  }
  std::filesystem::path dir_ = handloco::test::output_dir();
};

TEST_P(Corruption, EveryTruncation) {
  const std::string bytes = original();
  ASSERT_GT(bytes.size(), 100u);
  // Every length through the header, then every 7th: a cut inside a record or a line either way.
  for (std::size_t length = 0; length < bytes.size(); length += length < 400 ? 1 : 7) {
    load_or_input_error(dir_ / "cut", bytes.substr(0, length), "cut at " + std::to_string(length));
  }
}

TEST_P(Corruption, RandomByteChanges) {
  const std::string bytes = original();
  std::mt19937 rng(42);
  const std::size_t header = std::min<std::size_t>(bytes.size(), 400);
  for (int trial = 0; trial < 300; ++trial) {
    std::string damaged = bytes;
    const int changes = 1 + trial % 4;
    for (int c = 0; c < changes; ++c) {
      // Half the damage in the header, where it changes counts, types and names.
      const std::size_t at = trial % 2 == 0 ? rng() % header : rng() % damaged.size();
      const char values[] = {'\0', '\n', ' ', '9', '-', '\xff', static_cast<char>(rng())};
      damaged[at] = values[rng() % sizeof values];
    }
    load_or_input_error(dir_ / "damaged", damaged, "trial " + std::to_string(trial));
  }
}

// The PCD originals are PCL's own files: the Windows build, which has no PCL, leaves them out.
const char* const kFormats[] = {"ply_binary", "ply_big_endian", "ply_ascii",
#if HANDLOCO_HAS_PCL
                                "pcd_binary", "pcd_compressed", "pcd_ascii",
#endif
};

INSTANTIATE_TEST_SUITE_P(Formats, Corruption, ::testing::ValuesIn(kFormats),
                         [](const ::testing::TestParamInfo<const char*>& param) { return std::string(param.param); });

}  // namespace
}  // namespace handloco::render
