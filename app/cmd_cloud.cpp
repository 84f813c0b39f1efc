// handloco cloud: point-cloud files (info, convert) and the bundled scene's generator.
// Compiled only with HANDLOCO_WITH_RENDER (it links render/).

#include <chrono>
#include <iomanip>
#include <iostream>
#include <map>
#include <memory>
#include <sstream>

#include "command.hpp"
#include "handloco/io/atomic_file.hpp"
#include "handloco/render/cloud_loader.hpp"
#if HANDLOCO_HAS_PCL
#include "handloco/render/pcl_reference.hpp"
#endif
#include "handloco/render/ply_writer.hpp"
#include "handloco/render/voxel_downsample.hpp"
#include "handloco/render/terrain_scene.hpp"
#include "handloco/render/warehouse_scene.hpp"
#include "path_option.hpp"

namespace handloco::app {

namespace {

struct CloudOptions {
  std::filesystem::path input;
  std::filesystem::path output;
  float voxel = 0.0f;
  std::string reader = "fast";
  render::PlyEncoding encoding = render::PlyEncoding::BinaryLittleEndian;
  render::WarehouseSceneParams scene;
  bool terrain = false;  // the ground-following course instead of the warehouse
};

std::string vec3(const Eigen::Vector3f& v) {
  std::ostringstream out;
  out << std::fixed << std::setprecision(3) << v.x() << ' ' << v.y() << ' ' << v.z();
  return out.str();
}

int run_info(const CloudOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  render::CloudLoadReport report;
  render::PointCloud cloud;
  if (options.reader == "pcl") {
#if HANDLOCO_HAS_PCL
    cloud = render::load_point_cloud_with_pcl(options.input);
    report.loaded_points = cloud.size();
    if (options.voxel > 0.0f) cloud = render::voxel_downsample(cloud, options.voxel);
#endif
  } else {
    cloud = render::load_point_cloud(options.input, {options.voxel}, &report);
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const render::Aabb box = render::bounding_box(cloud);
  std::cout << "file: " << options.input.string() << '\n';
  if (options.reader == "pcl") {
    std::cout << "reader: pcl (PCL 1.13 reference)\n";
  } else {
    std::cout << "format: " << report.format << ' ' << report.encoding << (report.fast_path ? " (fast path)" : "") << '\n';
    std::cout << "fields:";
    for (const std::string& field : report.fields) std::cout << ' ' << field;
    std::cout << "\ndeclared points: " << report.declared_points << '\n';
    std::cout << "non-finite dropped: " << report.non_finite_dropped << '\n';
  }
  std::cout << "loaded points: " << report.loaded_points << '\n';
  if (options.voxel > 0.0f) std::cout << "after voxel " << options.voxel << " m: " << cloud.size() << '\n';
  std::cout << "points: " << cloud.size() << '\n';
  std::cout << "normals: " << (cloud.has_normals() ? "yes" : "no") << ", curvature: " << (cloud.has_curvature() ? "yes" : "no") << '\n';
  if (!cloud.empty()) {
    std::cout << "bounds min: " << vec3(box.min) << "\nbounds max: " << vec3(box.max) << "\nsize: " << vec3(box.size()) << '\n';
  }
  std::cout << "load time: " << std::fixed << std::setprecision(3) << seconds << " s\n";
  return kExitOk;
}

int run_convert(const CloudOptions& options) {
  render::CloudLoadReport report;
  const render::PointCloud cloud = render::load_point_cloud(options.input, {options.voxel}, &report);
  render::write_ply(cloud, options.output, {options.encoding, false, "handloco cloud convert"});
  std::cout << "convert: " << report.loaded_points << " points of " << options.input.string() << " -> " << cloud.size()
            << " points in " << options.output.string() << '\n';
  return kExitOk;
}

int run_terrain(const CloudOptions& options) {
  const render::TerrainSceneParams params{options.scene.seed, options.scene.spacing};
  const render::PointCloud cloud = render::generate_terrain_scene(params);
  render::write_ply(cloud, options.output, {render::PlyEncoding::BinaryLittleEndian, false, "handloco terrain course"});
  std::filesystem::path description = options.output;
  description.replace_extension(".json");
  write_file_atomically(description, render::describe_terrain_scene(cloud, params).dump(2) + "\n");
  std::cout << "scene: terrain course, " << cloud.size() << " points (seed " << params.seed << ") -> "
            << options.output.string() << ", " << description.string() << '\n';
  return kExitOk;
}

int run_scene(const CloudOptions& options) {
  if (options.terrain) return run_terrain(options);
  const render::WarehouseScene scene = render::generate_warehouse_scene(options.scene);
  render::write_ply(scene.cloud, options.output, {render::PlyEncoding::BinaryLittleEndian, false, "handloco warehouse scene"});
  std::filesystem::path description = options.output;
  description.replace_extension(".json");
  write_file_atomically(description, render::describe_scene(scene, options.scene).dump(2) + "\n");
  std::cout << "scene: " << scene.cloud.size() << " points (seed " << options.scene.seed << ") -> " << options.output.string() << ", "
            << description.string() << '\n';
  return kExitOk;
}

}  // namespace

void add_cloud_command(CLI::App& app, Action& action) {
  auto options = std::make_shared<CloudOptions>();
  auto* cmd = app.add_subcommand("cloud", "Point-cloud files (PLY, PCD): info, convert; the bundled warehouse scene");
  cmd->require_subcommand(1);

  auto* info = cmd->add_subcommand("info", "Load a PLY or PCD file and print what it holds");
  add_path_option(info, "file", options->input, "PLY or PCD file")->required()->option_text("FILE REQUIRED");
  info->add_option("--voxel", options->voxel, "voxel-downsample with this edge (metres)")
      ->check(CLI::PositiveNumber)
      ->option_text("METRES");
#if HANDLOCO_HAS_PCL
  info->add_option("--reader", options->reader, "fast: the project's loader; pcl: PCL 1.13's (the reference)")
      ->check(CLI::IsMember({"fast", "pcl"}))
      ->option_text("fast|pcl (default: fast)");
#else
  // The Windows build has no PCL (it is only the reference reader): the option stays, so
  // scripts behave the same, and says why pcl is refused.
  info->add_option("--reader", options->reader, "fast: the project's loader (PCL's reference reader is not in this build)")
      ->check(CLI::IsMember({"fast"}))
      ->option_text("fast (default: fast)");
#endif
  info->callback([&action, options] { action = [options] { return run_info(*options); }; });

  auto* convert = cmd->add_subcommand("convert", "Convert a PLY or PCD file to PLY (RTAB-Map's layout)");
  add_path_option(convert, "input", options->input, "PLY or PCD file")->required()->option_text("IN REQUIRED");
  add_path_option(convert, "output", options->output, "PLY file to write")->required()->option_text("OUT REQUIRED");
  convert->add_option("--voxel", options->voxel, "voxel-downsample with this edge (metres)")
      ->check(CLI::PositiveNumber)
      ->option_text("METRES");
  const std::map<std::string, render::PlyEncoding> encodings{{"binary", render::PlyEncoding::BinaryLittleEndian},
                                                             {"binary_big_endian", render::PlyEncoding::BinaryBigEndian},
                                                             {"ascii", render::PlyEncoding::Ascii}};
  convert->add_option("--encoding", options->encoding, "PLY encoding")
      ->transform(CLI::CheckedTransformer(encodings, CLI::ignore_case))
      ->option_text("binary|binary_big_endian|ascii (default: binary)");
  convert->callback([&action, options] { action = [options] { return run_convert(*options); }; });

  auto* scene = cmd->add_subcommand("scene", "Generate the warehouse scene (binary PLY, RTAB-Map layout) and its JSON description");
  add_path_option(scene, "--out", options->output, "PLY file to write; the description goes beside it as .json")
      ->required()
      ->option_text("FILE REQUIRED");
  scene->add_option("--seed", options->scene.seed, "random seed (the bundled scene: 1)")->option_text("N (default: 1)");
  scene->add_option("--spacing", options->scene.spacing, "sample spacing on surfaces, metres")
      ->check(CLI::Range(0.005f, 0.1f))
      ->option_text("METRES (default: 0.02)");
  scene->add_option("--bays", options->scene.bays_per_row, "rack bays along the aisle")
      ->check(CLI::Range(2, 20))
      ->option_text("N (default: 4)");
  scene->add_flag("--terrain", options->terrain,
                  "the ground-following course instead: a floor with a ramp, four steps and a gap in the scan "
                  "between two walls (docs/locomotion.md, \"Ground following\"); --bays does not apply");
  scene->callback([&action, options] { action = [options] { return run_scene(*options); }; });
}

}  // namespace handloco::app
