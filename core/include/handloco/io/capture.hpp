#pragma once
// Capture CSV v1: the types shared by CaptureReader and CaptureWriter.
// The format itself is specified in docs/capture-format.md (../shared/docs);
// this header only names its pieces.

#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "handloco/hand/hand_frame.hpp"
#include "handloco/hand/joint.hpp"

namespace handloco {

inline constexpr int kCaptureFormatVersion = 1;
inline constexpr std::string_view kCaptureFormatName = "handloco-capture/1";

// The `# key: value` lines before the header row.
struct CaptureMetadata {
  int format_version = kCaptureFormatVersion;
  std::optional<std::string> source;               // free text
  std::optional<std::string> space;                // "local", "stage" or "wrist"
  std::optional<std::string> units;                // only "m" exists; absent means "m"
  std::optional<std::vector<std::string>> labels;  // the label vocabulary (`# labels: a,b,c`)
  // Keys this version does not know, kept in file order so a rewrite loses nothing.
  std::vector<std::pair<std::string, std::string>> extra;
};

// One data row: one hand at one instant.
struct CaptureRow {
  HandFrame frame;
  std::string label;          // empty: unlabeled; "excluded": skipped by train/eval
  std::optional<Pose> head;   // absent when all seven head cells are empty
};

// Column layout: t_ns, hand, active, label, 7 head cells, then 9 cells per joint.
inline constexpr std::size_t kCaptureLeadingColumns = 4;  // t_ns, hand, active, label
inline constexpr std::size_t kCaptureHeadColumns = 7;     // px py pz qx qy qz qw
inline constexpr std::size_t kCaptureColumnsPerJoint = 9;  // px py pz qx qy qz qw r flags
inline constexpr std::size_t kCaptureHeadFirstColumn = kCaptureLeadingColumns;
inline constexpr std::size_t kCaptureJointFirstColumn = kCaptureHeadFirstColumn + kCaptureHeadColumns;
inline constexpr std::size_t kCaptureColumnCount =
    kCaptureJointFirstColumn + kJointCount * kCaptureColumnsPerJoint;
static_assert(kCaptureColumnCount == 245, "the contract says 4 + 7 + 26 x 9 = 245 columns");

// Offsets of a joint's cells from its first column.
namespace capture_joint_cell {
inline constexpr std::size_t kPx = 0, kPy = 1, kPz = 2;
inline constexpr std::size_t kQx = 3, kQy = 4, kQz = 5, kQw = 6;
inline constexpr std::size_t kRadius = 7;
inline constexpr std::size_t kFlags = 8;
}  // namespace capture_joint_cell

constexpr std::size_t capture_joint_first_column(Joint j) {
  return kCaptureJointFirstColumn + index_of(j) * kCaptureColumnsPerJoint;
}

// The 245 header names in order, built from kJointNames.
inline const std::array<std::string, kCaptureColumnCount>& capture_columns() {
  static const std::array<std::string, kCaptureColumnCount> columns = [] {
    std::array<std::string, kCaptureColumnCount> c;
    std::size_t i = 0;
    for (const char* name : {"t_ns", "hand", "active", "label"}) c[i++] = name;
    for (const char* suffix : {"px", "py", "pz", "qx", "qy", "qz", "qw"}) c[i++] = std::string("head_") + suffix;
    for (std::string_view joint : kJointNames) {
      for (const char* suffix : {"_px", "_py", "_pz", "_qx", "_qy", "_qz", "_qw", "_r", "_flags"}) {
        c[i++] = std::string(joint) + suffix;
      }
    }
    return c;
  }();
  return columns;
}

}  // namespace handloco
