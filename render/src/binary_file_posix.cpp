// BinaryFile on POSIX: positioned reads (pread), no stream buffering between the page
// cache and the loader's own buffer. binary_file_win32.cpp is the Windows twin.

#include "handloco/render/binary_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "handloco/io/input_error.hpp"
#include "handloco/io/utf8_path.hpp"

namespace handloco::render {

BinaryFile::BinaryFile(const std::filesystem::path& path) : name_(utf8_of(path)) {
  std::error_code error;
  if (std::filesystem::is_directory(path, error)) throw InputError(name_, 0, "is a directory, expected a file");
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) {
    const int code = errno;
    throw InputError(name_, 0, code == ENOENT ? "file does not exist" : std::string("cannot open: ") + std::strerror(code));
  }
  struct stat info {};
  if (::fstat(fd, &info) != 0 || !S_ISREG(info.st_mode)) {
    ::close(fd);
    throw InputError(name_, 0, "not a regular file");
  }
  handle_ = fd;
  size_ = static_cast<std::uint64_t>(info.st_size);
  // The body is read front to back once: let the kernel read ahead generously.
  (void)::posix_fadvise(fd, 0, 0, POSIX_FADV_SEQUENTIAL);
}

BinaryFile::~BinaryFile() {
  if (handle_ >= 0) ::close(static_cast<int>(handle_));
}

void BinaryFile::read_at(std::uint64_t offset, std::span<std::byte> out) const {
  std::size_t done = 0;
  while (done < out.size()) {
    const ssize_t n = ::pread(static_cast<int>(handle_), out.data() + done, out.size() - done, static_cast<off_t>(offset + done));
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

}  // namespace handloco::render
