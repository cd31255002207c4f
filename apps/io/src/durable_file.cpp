#include "durable_file.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>
#include <vector>

#include "pfsph_io/checkpoint_frame.hpp"

namespace pfsph_io::detail {

namespace fs = std::filesystem;

namespace {

[[noreturn]] void fault(const fs::path& file, const std::string& what, int error) {
  throw std::runtime_error("cannot " + what + " '" + file.string() + "': " + std::strerror(error));
}

// A POSIX descriptor that closes itself (a failing close is checked where it matters).
class Descriptor {
 public:
  explicit Descriptor(int fd) : fd_(fd) {}
  ~Descriptor() {
    if (fd_ >= 0) ::close(fd_);
  }
  Descriptor(const Descriptor&) = delete;
  Descriptor& operator=(const Descriptor&) = delete;
  int get() const { return fd_; }
  // close(2) reports the deferred write errors of some file systems (NFS): checked once, here.
  void close(const fs::path& file) {
    const int fd = fd_;
    fd_ = -1;
    if (::close(fd) != 0) fault(file, "close", errno);
  }

 private:
  int fd_;
};

void writeAll(int fd, const fs::path& file, std::span<const std::byte> bytes) {
  std::size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t put = ::write(fd, bytes.data() + done, bytes.size() - done);
    if (put < 0) {
      if (errno == EINTR) continue;
      fault(file, "write", errno);
    }
    if (put == 0) fault(file, "write", ENOSPC);
    done += static_cast<std::size_t>(put);
  }
}

std::uint64_t checksumOf(int fd, const fs::path& file, std::uint64_t& size) {
  std::vector<std::byte> chunk(1 << 20);
  std::uint64_t sum = kFnvOffsetBasis;
  size = 0;
  for (;;) {
    const ssize_t got = ::pread(fd, chunk.data(), chunk.size(), static_cast<off_t>(size));
    if (got < 0) {
      if (errno == EINTR) continue;
      fault(file, "read back", errno);
    }
    if (got == 0) return sum;
    sum = fnv1a64(std::span(chunk).first(static_cast<std::size_t>(got)), sum);
    size += static_cast<std::uint64_t>(got);
  }
}

void syncDirectoryOf(const fs::path& file) {
  const fs::path dir = file.parent_path().empty() ? fs::path(".") : file.parent_path();
  Descriptor d(::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC));
  if (d.get() < 0) fault(dir, "open the directory", errno);
  // Some file systems cannot sync a directory (EINVAL); the rename itself has happened.
  if (::fsync(d.get()) != 0 && errno != EINVAL) fault(dir, "sync the directory", errno);
}

}  // namespace

void writeVerified(const fs::path& file, const std::vector<std::span<const std::byte>>& parts,
                   const std::function<void(const fs::path&)>& verify) {
  try {
    Descriptor d(::open(file.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644));
    if (d.get() < 0) fault(file, "create", errno);
    std::uint64_t expectedSum = kFnvOffsetBasis, expectedSize = 0;
    for (const auto& part : parts) {
      writeAll(d.get(), file, part);
      expectedSum = fnv1a64(part, expectedSum);
      expectedSize += part.size();
    }
    if (::fsync(d.get()) != 0) fault(file, "sync", errno);
    d.close(file);
    Descriptor r(::open(file.c_str(), O_RDONLY | O_CLOEXEC));
    if (r.get() < 0) fault(file, "reopen", errno);
    std::uint64_t size = 0;
    const std::uint64_t sum = checksumOf(r.get(), file, size);
    if (size != expectedSize || sum != expectedSum)
      throw std::runtime_error("'" + file.string() + "' reads back " + std::to_string(size) + " bytes that differ from the " +
                               std::to_string(expectedSize) + " written (the device lost data?)");
    if (verify) verify(file);
  } catch (...) {
    std::error_code ignored;
    fs::remove(file, ignored);
    throw;
  }
}

void writeVerified(const fs::path& file, std::span<const std::byte> bytes, const std::function<void(const fs::path&)>& verify) {
  writeVerified(file, std::vector<std::span<const std::byte>>{bytes}, verify);
}

void renameDurably(const fs::path& from, const fs::path& to) {
  if (::rename(from.c_str(), to.c_str()) != 0) {
    const int error = errno;
    std::error_code ignored;
    fs::remove(from, ignored);
    fault(to, "rename '" + from.string() + "' to", error);
  }
  syncDirectoryOf(to);
}

void replaceVerified(const fs::path& file, std::span<const std::byte> bytes, const std::function<void(const fs::path&)>& verify) {
  const fs::path temporary = file.string() + ".writing";
  writeVerified(temporary, bytes, verify);
  renameDurably(temporary, file);
}

}  // namespace pfsph_io::detail
