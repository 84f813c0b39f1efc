#include "handloco/io/atomic_file.hpp"

#include <system_error>

#include "handloco/io/input_error.hpp"

namespace handloco {

AtomicOutputFile::AtomicOutputFile(std::filesystem::path path)
    : path_(std::move(path)), temporary_(path_) {
  temporary_ += ".tmp";  // a path's own +=: the name stays what it was on every platform
  out_.open(temporary_, std::ios::binary | std::ios::trunc);
  if (!out_) throw InputError(temporary_.string(), 0, "cannot open for writing");
}

AtomicOutputFile::~AtomicOutputFile() {
  if (committed_) return;
  out_.close();
  std::error_code ignored;
  std::filesystem::remove(temporary_, ignored);
}

void AtomicOutputFile::commit() {
  out_.flush();
  const bool written = static_cast<bool>(out_);
  out_.close();
  if (!written || out_.fail()) throw InputError(temporary_.string(), 0, "write failed (disk full?)");
  std::error_code error;
  std::filesystem::rename(temporary_, path_, error);
  if (error) throw InputError(path_.string(), 0, "cannot rename into place: " + error.message());
  committed_ = true;
}

void write_file_atomically(const std::filesystem::path& path, std::string_view contents) {
  AtomicOutputFile file(path);
  file.stream().write(contents.data(), static_cast<std::streamsize>(contents.size()));
  file.commit();
}

}  // namespace handloco
