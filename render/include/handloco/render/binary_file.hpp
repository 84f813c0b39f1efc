#pragma once
// A file read with positioned reads (pread on POSIX, ReadFile at an offset on Windows:
// binary_file_posix.cpp / binary_file_win32.cpp, one chosen by the build): the loaders
// read the header once, then stream the body through one reused buffer, so memory stays
// at the loaded cloud plus one chunk whatever the file's size.

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <span>
#include <string>

namespace handloco::render {

class BinaryFile {
 public:
  // Throws InputError naming the file if it does not exist, is a directory or cannot be opened.
  explicit BinaryFile(const std::filesystem::path& path);
  ~BinaryFile();
  BinaryFile(const BinaryFile&) = delete;
  BinaryFile& operator=(const BinaryFile&) = delete;

  std::uint64_t size() const { return size_; }
  const std::string& name() const { return name_; }

  // Fills `out` from `offset`; throws InputError if the file ends first or a read fails.
  void read_at(std::uint64_t offset, std::span<std::byte> out) const;
  // The first min(size(), max_bytes) bytes.
  std::string read_head(std::size_t max_bytes) const;

 private:
  std::string name_;  // UTF-8, for messages
  std::intptr_t handle_ = -1;  // the descriptor (POSIX) or the HANDLE (Windows); -1 when closed
  std::uint64_t size_ = 0;
};

// Streams `count` records of `record_size` bytes starting at `offset` through a
// buffer of about `chunk_bytes`, calling `consume(records, n)` per batch. The
// caller has checked that the records lie within the file.
template <typename Consume>
void for_each_record_batch(const BinaryFile& file, std::uint64_t offset, std::uint64_t count, std::size_t record_size,
                           Consume&& consume, std::size_t chunk_bytes = std::size_t{4} << 20);

}  // namespace handloco::render

#include <vector>

namespace handloco::render {

template <typename Consume>
void for_each_record_batch(const BinaryFile& file, std::uint64_t offset, std::uint64_t count, std::size_t record_size,
                           Consume&& consume, std::size_t chunk_bytes) {
  if (count == 0 || record_size == 0) return;
  const std::uint64_t per_batch = std::max<std::uint64_t>(1, chunk_bytes / record_size);
  std::vector<std::byte> buffer(static_cast<std::size_t>(std::min(per_batch, count)) * record_size);
  for (std::uint64_t done = 0; done < count;) {
    const std::uint64_t n = std::min(per_batch, count - done);
    const std::span<std::byte> batch(buffer.data(), static_cast<std::size_t>(n) * record_size);
    file.read_at(offset + done * record_size, batch);
    consume(static_cast<const std::byte*>(batch.data()), static_cast<std::size_t>(n));
    done += n;
  }
}

}  // namespace handloco::render
