// SPDX-License-Identifier: GPL-3.0-or-later
// A buffered output file that appears at its path only once complete: the writers fill a
// temporary file in the same directory and rename it onto the target, so a failure leaves
// neither a partial file nor a changed target.
#ifndef SWEEP_MESHER_3_INTERNAL_ATOMIC_FILE_H
#define SWEEP_MESHER_3_INTERNAL_ATOMIC_FILE_H

#include <Sweep_mesher_3/Sweep_error.h>

#include <cerrno>
#include <charconv>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <random>
#include <string>
#include <string_view>
#include <system_error>
#include <type_traits>
#include <vector>

namespace Sweep_mesher_3 {
namespace internal {

inline bool host_is_little_endian() {
  const std::uint16_t one = 1;
  unsigned char first;
  std::memcpy(&first, &one, 1);
  return first == 1;
}

class Atomic_file {
public:
  // Opens a fresh temporary next to `path`. Refuses a target that is a directory or carries
  // no write permission: renaming over it would silently replace a file marked read-only.
  explicit Atomic_file(std::string path) : path_(std::move(path)), buffer_(std::size_t(1) << 20) {
    namespace fs = std::filesystem;
    std::error_code ec;
    const fs::file_status status = fs::status(path_, ec);
    const bool target_exists = !ec && fs::exists(status);
    if (target_exists) {
      if (fs::is_directory(status)) fail("it is a directory");
      const fs::perms write_bits = fs::perms::owner_write | fs::perms::group_write |
                                   fs::perms::others_write;
      if ((status.permissions() & write_bits) == fs::perms::none)
        fail("the file is read-only");
    }
    std::random_device seed;
    std::mt19937 random(seed());
    for (int attempt = 0; attempt < 16 && file_ == nullptr; ++attempt) {
      char suffix[16];
      std::snprintf(suffix, sizeof suffix, ".tmp%08x", unsigned(random()));
      temp_path_ = path_ + suffix;
      errno = 0;
      file_ = std::fopen(temp_path_.c_str(), "wbx");  // "x": never reuse someone's file
      if (file_ == nullptr && errno != EEXIST) break;
    }
    if (file_ == nullptr) {
      const int error = errno;
      temp_path_.clear();
      fail(std::strerror(error));
    }
    std::setvbuf(file_, nullptr, _IONBF, 0);  // buffer_ already batches the writes
    if (target_exists) fs::permissions(temp_path_, status.permissions(), ec);
  }

  Atomic_file(const Atomic_file&) = delete;
  Atomic_file& operator=(const Atomic_file&) = delete;
  ~Atomic_file() { discard(); }

  const std::string& path() const { return path_; }

  // For a library that writes the file itself (Exodus II through netCDF): closes the empty
  // temporary and returns its path, for the library to overwrite; commit() then renames it.
  const std::string& release_temporary() {
    if (file_ != nullptr) {
      std::FILE* file = file_;
      file_ = nullptr;
      if (std::fclose(file) != 0) fail(std::strerror(errno != 0 ? errno : EIO));
    }
    return temp_path_;
  }

  void write(const void* data, std::size_t size) {
    if (size == 0) return;
    if (size > buffer_.size() - used_) {
      flush_buffer();
      if (size >= buffer_.size()) {
        write_through(data, size);
        return;
      }
    }
    std::memcpy(buffer_.data() + used_, data, size);
    used_ += size;
  }
  void write(std::string_view text) { write(text.data(), text.size()); }
  void put(char c) {
    if (used_ == buffer_.size()) flush_buffer();
    buffer_[used_++] = c;
  }

  // The bytes written so far: where the next write lands.
  std::uint64_t position() const { return written_ + used_; }

  // Overwrites `size` bytes written earlier at `offset` (a streamed writer's box or count,
  // known only at the end), then goes on at the end of the file.
  void overwrite(std::uint64_t offset, const void* data, std::size_t size) {
    flush_buffer();
    errno = 0;
    if (std::fseek(file_, long(offset), SEEK_SET) != 0 || std::fwrite(data, 1, size, file_) != size ||
        std::fseek(file_, 0, SEEK_END) != 0)
      fail(std::strerror(errno != 0 ? errno : EIO));
  }

  // A value's bytes in the host's order, or in big-endian order (legacy VTK).
  template <class T>
  void write_native(T value) { write(&value, sizeof value); }
  template <class T>
  void write_big_endian(T value) {
    static_assert(std::is_arithmetic<T>::value, "arithmetic values only");
    unsigned char bytes[sizeof(T)];
    std::memcpy(bytes, &value, sizeof(T));
    if (host_is_little_endian())
      for (std::size_t i = 0; i < sizeof(T) / 2; ++i) std::swap(bytes[i], bytes[sizeof(T) - 1 - i]);
    write(bytes, sizeof(T));
  }

  // Decimal text without locale or streams. Doubles use the shortest form that parses
  // back to the same double, so ASCII files keep coordinates exactly.
  template <class T>
  void put_number(T value) {
    constexpr std::size_t room = 32;
    if (buffer_.size() - used_ < room) flush_buffer();
    char* first = buffer_.data() + used_;
    const std::to_chars_result result = std::to_chars(first, first + room, value);
    used_ += std::size_t(result.ptr - first);
  }

  // Writes what is buffered, closes and renames onto the target.
  void commit() {
    if (file_ != nullptr) {
      flush_buffer();
      std::FILE* file = file_;
      file_ = nullptr;
      errno = 0;
      if (std::fclose(file) != 0) fail(std::strerror(errno != 0 ? errno : EIO));
    }
    if (std::rename(temp_path_.c_str(), path_.c_str()) != 0) fail(std::strerror(errno));
    temp_path_.clear();
  }

private:
  // Throws io_error naming the target, after removing the temporary.
  [[noreturn]] void fail(const std::string& reason) {
    discard();
    throw Sweep_error(Error_code::io_error, "cannot write '" + path_ + "': " + reason);
  }
  void flush_buffer() {
    if (used_ == 0) return;
    const std::size_t size = used_;
    used_ = 0;
    write_through(buffer_.data(), size);
  }
  void write_through(const void* data, std::size_t size) {
    errno = 0;
    if (std::fwrite(data, 1, size, file_) != size) fail(std::strerror(errno != 0 ? errno : EIO));
    written_ += size;
  }
  void discard() noexcept {
    if (file_ != nullptr) {
      std::fclose(file_);
      file_ = nullptr;
    }
    if (!temp_path_.empty()) {
      std::remove(temp_path_.c_str());
      temp_path_.clear();
    }
  }

  std::string path_;
  std::string temp_path_;
  std::FILE* file_ = nullptr;
  std::vector<char> buffer_;
  std::size_t used_ = 0;
  std::uint64_t written_ = 0;  // bytes past the buffer
};

// Runs `fill(file)` on a fresh Atomic_file for `path` and commits it; any exception leaves
// the target as it was.
template <class Fill>
void write_file_atomically(const std::string& path, Fill&& fill) {
  Atomic_file file(path);
  fill(file);
  file.commit();
}

} // namespace internal
} // namespace Sweep_mesher_3

#endif
