#pragma once
// Outputs are written under a temporary name and renamed into place, so a
// reader never sees a half-written file, whatever happens mid-write.

#include <filesystem>
#include <fstream>
#include <string_view>

namespace handloco {

class AtomicOutputFile {
 public:
  // Opens `<path>.tmp` for writing; throws InputError if it cannot.
  explicit AtomicOutputFile(std::filesystem::path path);
  AtomicOutputFile(const AtomicOutputFile&) = delete;
  AtomicOutputFile& operator=(const AtomicOutputFile&) = delete;
  // Not committed: the temporary is removed and the final path is untouched.
  ~AtomicOutputFile();

  std::ostream& stream() { return out_; }
  // Flushes, checks the stream, closes and renames onto the final path.
  void commit();

  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
  std::filesystem::path temporary_;
  std::ofstream out_;
  bool committed_ = false;
};

void write_file_atomically(const std::filesystem::path& path, std::string_view contents);

}  // namespace handloco
