#include "memory_file.hpp"

#include <atomic>
#include <string>

#include "hdf5_helpers.hpp"

namespace pfsph_io::detail {

namespace {
// The core driver refuses a name that exists on disk, and two open files must not share one; nothing
// can exist below /dev/null, and the address of the object keeps them apart.
std::string memoryName(const void* owner) {
  return "/dev/null/pfsph-memory-file-" + std::to_string(reinterpret_cast<std::uintptr_t>(owner));
}
}  // namespace

MemoryFile::MemoryFile(hid_t create) {
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);  // errors are reported by exceptions, not printed
  Handle access(H5Pcreate(H5P_FILE_ACCESS), H5Pclose, "create file access list");
  check(H5Pset_fapl_core(access, 1 << 20, false), "select the in-memory driver");
  file_ = H5Fcreate(memoryName(this).c_str(), H5F_ACC_EXCL, create, access);
  if (file_ < 0) throw std::runtime_error("HDF5: cannot create a file in memory (out of memory?)");
}

MemoryFile::~MemoryFile() {
  if (file_ >= 0) H5Fclose(file_);
}

std::vector<std::byte> MemoryFile::close() {
  check(H5Fflush(file_, H5F_SCOPE_GLOBAL), "flush the file in memory");
  const ssize_t size = H5Fget_file_image(file_, nullptr, 0);
  if (size < 0) throw std::runtime_error("HDF5: cannot size the file image");
  std::vector<std::byte> image(static_cast<std::size_t>(size));
  if (H5Fget_file_image(file_, image.data(), image.size()) != size) throw std::runtime_error("HDF5: cannot copy the file image");
  const hid_t file = file_;
  file_ = -1;
  check(H5Fclose(file), "close the file in memory");
  return image;
}

hid_t openImage(std::span<const std::byte> image) {
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  Handle access(H5Pcreate(H5P_FILE_ACCESS), H5Pclose, "create file access list");
  check(H5Pset_fapl_core(access, 1 << 16, false), "select the in-memory driver");
  // HDF5 copies the image (no H5LT callbacks), so the caller's bytes may go once this returns.
  check(H5Pset_file_image(access, const_cast<std::byte*>(image.data()), image.size()), "hand over the file image");
  static std::atomic<unsigned long> opened{0};  // distinct names for images open at once
  const std::string name = "/dev/null/pfsph-image-" + std::to_string(opened++);
  return H5Fopen(name.c_str(), H5F_ACC_RDONLY, access);
}

void checkHdf5Rows(const std::filesystem::path& file, const std::string& dataset, unsigned long long rows) {
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  Handle h5(H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose, "reopen " + file.string());
  const hsize_t found = datasetRows(h5, dataset);
  if (found != rows)
    throw std::runtime_error("HDF5 reads " + std::to_string(found) + " rows of " + dataset + " back from " + file.string() +
                             ", not the " + std::to_string(rows) + " written");
}

}  // namespace pfsph_io::detail
