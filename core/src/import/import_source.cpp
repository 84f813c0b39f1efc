// The import formats by name, and streaming any source into a capture file.

#include "handloco/import/import_source.hpp"

#include <array>
#include <stdexcept>
#include <system_error>
#include <utility>

#include "handloco/io/capture_writer.hpp"
#include "handloco/import/handpose.hpp"
#include "handloco/import/mediapipe2d.hpp"
#include "handloco/import/mediapipe_asl.hpp"
#include "handloco/import/webxr_csv.hpp"
#include "handloco/io/input_error.hpp"

namespace handloco {

namespace {

constexpr std::array<std::pair<ImportFormat, std::string_view>, 4> kFormatNames = {{
    {ImportFormat::MediaPipe2d, "mediapipe2d"},
    {ImportFormat::MediaPipeAsl, "mediapipe-asl"},
    {ImportFormat::HandPose, "handpose"},
    {ImportFormat::WebXrCsv, "webxr-csv"},
}};

}  // namespace

std::string_view import_format_name(ImportFormat format) {
  for (const auto& [f, name] : kFormatNames) {
    if (f == format) return name;
  }
  return "unknown";
}

std::optional<ImportFormat> import_format_from_name(std::string_view name) {
  for (const auto& [f, n] : kFormatNames) {
    if (n == name) return f;
  }
  return std::nullopt;
}

std::unique_ptr<ImportSource> open_import_source(ImportFormat format, const std::filesystem::path& in,
                                                 const ImportOptions& options) {
  const std::string name(import_format_name(format));
  const bool mediapipe = format == ImportFormat::MediaPipe2d || format == ImportFormat::MediaPipeAsl;
  if (options.hand && !mediapipe) {
    throw std::invalid_argument("--hand applies to the MediaPipe formats only: " + name + " files name their hands");
  }
  if (options.aspect && format != ImportFormat::MediaPipeAsl) {
    throw std::invalid_argument("--aspect applies to mediapipe-asl only");
  }
  if (options.depth_scale && format != ImportFormat::MediaPipeAsl) {
    throw std::invalid_argument("--depth-scale applies to mediapipe-asl only");
  }
  switch (format) {
    case ImportFormat::MediaPipe2d:
      return std::make_unique<MediaPipe2dSource>(in, options.hand.value_or(Hand::Right));
    case ImportFormat::MediaPipeAsl:
      return std::make_unique<MediaPipeAslSource>(in, options.hand.value_or(Hand::Left),
                                                  options.aspect.value_or(kAslDefaultAspect),
                                                  options.depth_scale.value_or(kAslDefaultDepthScale));
    case ImportFormat::HandPose:
      return std::make_unique<HandPoseSource>(in);
    case ImportFormat::WebXrCsv:
      return std::make_unique<WebXrCsvSource>(in);
  }
  throw std::invalid_argument("unknown import format");
}

namespace {

class TransformedSource final : public ImportSource {
 public:
  TransformedSource(std::unique_ptr<ImportSource> inner, std::function<void(HandFrame&)> transform,
                    const std::string& note)
      : inner_(std::move(inner)), transform_(std::move(transform)), metadata_(inner_->metadata()) {
    metadata_.source = metadata_.source.value_or("") + "; " + note;
  }
  const CaptureMetadata& metadata() const override { return metadata_; }
  bool next(CaptureRow& row) override {
    if (!inner_->next(row)) return false;
    transform_(row.frame);
    return true;
  }

 private:
  std::unique_ptr<ImportSource> inner_;
  std::function<void(HandFrame&)> transform_;
  CaptureMetadata metadata_;
};

}  // namespace

std::unique_ptr<ImportSource> with_frame_transform(std::unique_ptr<ImportSource> source,
                                                   std::function<void(HandFrame&)> transform, const std::string& note) {
  return std::make_unique<TransformedSource>(std::move(source), std::move(transform), note);
}

ImportSummary import_capture(ImportSource& source, const std::filesystem::path& out, const std::string& input_name) {
  ImportSummary summary;
  summary.metadata = source.metadata();
  if (out.has_parent_path()) {
    std::error_code error;
    std::filesystem::create_directories(out.parent_path(), error);
    if (error) throw InputError(out.parent_path().string(), 0, "cannot create output directory: " + error.message());
  }
  bool writer_created = false;  // only then is the .partial ours to remove
  try {
    CaptureWriter writer(out, summary.metadata);
    writer_created = true;
    CaptureRow row;
    while (source.next(row)) {
      writer.write(row);
      ++summary.rows;
      ++summary.rows_per_label[row.label];
    }
    if (summary.rows == 0) throw InputError(input_name, 0, "no data rows");
    writer.commit();
  } catch (...) {
    if (writer_created) {
      std::error_code ignored;  // the error being reported matters more than a failed cleanup
      std::filesystem::remove(CaptureWriter::partial_path_for(out), ignored);
    }
    throw;
  }
  return summary;
}

}  // namespace handloco
