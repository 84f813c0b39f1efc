// POSIX positioned reads: no stream buffering between the page cache and the
// loader's own buffer.

#include "handloco/render/binary_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "handloco/io/input_error.hpp"

namespace handloco::render {

BinaryFile::BinaryFile(const std::filesystem::path& path) : name_(path.string()) {
  std::error_code error;
  if (std::filesystem::is_directory(path, error)) throw InputError(name_, 0, "is a directory, expected a file");
  fd_ = ::open(name_.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd_ < 0) {
    const int code = errno;
    throw InputError(name_, 0, code == ENOENT ? "file does not exist" : std::string("cannot open: ") + std::strerror(code));
  }
  struct stat info {};
  if (::fstat(fd_, &info) != 0 || !S_ISREG(info.st_mode)) {
    ::close(fd_);
    fd_ = -1;
    throw InputError(name_, 0, "not a regular file");
  }
  size_ = static_cast<std::uint64_t>(info.st_size);
  // The body is read front to back once: let the kernel read ahead generously.
  (void)::posix_fadvise(fd_, 0, 0, POSIX_FADV_SEQUENTIAL);
}

BinaryFile::~BinaryFile() {
  if (fd_ >= 0) ::close(fd_);
}

void BinaryFile::read_at(std::uint64_t offset, std::span<std::byte> out) const {
  std::size_t done = 0;
  while (done < out.size()) {
    const ssize_t n = ::pread(fd_, out.data() + done, out.size() - done, static_cast<off_t>(offset + done));
    if (n < 0) {
      if (errno == EINTR) continue;
      throw InputError(name_, 0, std::string("read error: ") + std::strerror(errno));
    }
    if (n == 0) {
      throw InputError(name_, 0, "file ends at byte " + std::to_string(offset + done) + ", expected " +
                                     std::to_string(out.size() - done) + " more bytes (truncated, or changed while reading)");
    }
    done += static_cast<std::size_t>(n);
  }
}

std::string BinaryFile::read_head(std::size_t max_bytes) const {
  std::string head(static_cast<std::size_t>(std::min<std::uint64_t>(size_, max_bytes)), '\0');
  read_at(0, std::as_writable_bytes(std::span<char>(head)));
  return head;
}

}  // namespace handloco::render
