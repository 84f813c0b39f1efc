// BinaryFile on Windows: ReadFile at an explicit offset (an OVERLAPPED on a synchronous
// handle is Windows' pread), the file opened by its UTF-16 name so paths that are not
// ASCII work, with FILE_FLAG_SEQUENTIAL_SCAN for the cache manager's read-ahead.
// binary_file_posix.cpp is the POSIX twin; the two give the same messages.

#include "handloco/render/binary_file.hpp"

#include "handloco/io/win32_api.hpp"

#include <string>

#include "handloco/io/input_error.hpp"
#include "handloco/io/utf8_path.hpp"

namespace handloco::render {
namespace {

HANDLE as_handle(std::intptr_t handle) { return reinterpret_cast<HANDLE>(handle); }

// The system's text for a Win32 error code, in English where the system has it, as UTF-8.
std::string describe(DWORD code) {
  wchar_t* text = nullptr;
  const DWORD length = FormatMessageW(FORMAT_MESSAGE_ALLOCATE_BUFFER | FORMAT_MESSAGE_FROM_SYSTEM |
                                          FORMAT_MESSAGE_IGNORE_INSERTS,
                                      nullptr, code, MAKELANGID(LANG_ENGLISH, SUBLANG_ENGLISH_US),
                                      reinterpret_cast<wchar_t*>(&text), 0, nullptr);
  std::string message = "Windows error " + std::to_string(code);
  if (length > 0 && text != nullptr) {
    std::wstring wide(text, length);
    while (!wide.empty() && (wide.back() == L'\n' || wide.back() == L'\r' || wide.back() == L'.')) wide.pop_back();
    message = utf8_of(std::filesystem::path(wide));
  }
  if (text != nullptr) LocalFree(text);
  return message;
}

}  // namespace

BinaryFile::BinaryFile(const std::filesystem::path& path) : name_(utf8_of(path)) {
  std::error_code error;
  if (std::filesystem::is_directory(path, error)) throw InputError(name_, 0, "is a directory, expected a file");
  // FILE_SHARE_DELETE | FILE_SHARE_WRITE: a map being replaced under a watch (rename over it)
  // must not fail because this reader has it open, as on POSIX.
  const HANDLE handle = CreateFileW(path.c_str(), GENERIC_READ, FILE_SHARE_READ | FILE_SHARE_WRITE | FILE_SHARE_DELETE,
                                    nullptr, OPEN_EXISTING, FILE_ATTRIBUTE_NORMAL | FILE_FLAG_SEQUENTIAL_SCAN, nullptr);
  if (handle == INVALID_HANDLE_VALUE) {
    const DWORD code = GetLastError();
    throw InputError(name_, 0,
                     code == ERROR_FILE_NOT_FOUND || code == ERROR_PATH_NOT_FOUND ? std::string("file does not exist")
                                                                                   : "cannot open: " + describe(code));
  }
  LARGE_INTEGER size{};
  if (GetFileType(handle) != FILE_TYPE_DISK || !GetFileSizeEx(handle, &size)) {
    CloseHandle(handle);
    throw InputError(name_, 0, "not a regular file");
  }
  handle_ = reinterpret_cast<std::intptr_t>(handle);
  size_ = static_cast<std::uint64_t>(size.QuadPart);
}

BinaryFile::~BinaryFile() {
  if (handle_ != -1) CloseHandle(as_handle(handle_));
}

void BinaryFile::read_at(std::uint64_t offset, std::span<std::byte> out) const {
  std::size_t done = 0;
  while (done < out.size()) {
    // ReadFile takes at most a DWORD of bytes at a time; the loaders' chunks are 4 MiB.
    const DWORD want = static_cast<DWORD>(std::min<std::size_t>(out.size() - done, std::size_t{1} << 30));
    const std::uint64_t at = offset + done;
    OVERLAPPED position{};
    position.Offset = static_cast<DWORD>(at & 0xffffffffu);
    position.OffsetHigh = static_cast<DWORD>(at >> 32);
    DWORD got = 0;
    if (!ReadFile(as_handle(handle_), out.data() + done, want, &got, &position)) {
      const DWORD code = GetLastError();
      if (code != ERROR_HANDLE_EOF) throw InputError(name_, 0, "read error: " + describe(code));
      got = 0;
    }
    if (got == 0) {
      throw InputError(name_, 0, "file ends at byte " + std::to_string(at) + ", expected " +
                                     std::to_string(out.size() - done) + " more bytes (truncated, or changed while reading)");
    }
    done += got;
  }
}

}  // namespace handloco::render
