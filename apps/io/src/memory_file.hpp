#pragma once
// HDF5 files held in memory (private to pfsph_io): built with the core driver and no backing store,
// so HDF5 itself never writes to disk (durable_file.hpp does, with every error checked); and opened
// from bytes already verified, so HDF5 never reads an unchecked file either.
#include <hdf5.h>

#include <cstddef>
#include <filesystem>
#include <string>
#include <span>
#include <vector>

namespace pfsph_io::detail {

class MemoryFile {
 public:
  //! A new empty file; `create` is a file creation property list (a user block, say) or H5P_DEFAULT.
  explicit MemoryFile(hid_t create = H5P_DEFAULT);
  ~MemoryFile();
  MemoryFile(const MemoryFile&) = delete;
  MemoryFile& operator=(const MemoryFile&) = delete;
  operator hid_t() const { return file_; }
  //! Closes the file and returns its bytes: the image a file on disk would hold.
  std::vector<std::byte> close();

 private:
  hid_t file_ = -1;
};

//! A read-only HDF5 file on a copy of `image` (throws when HDF5 cannot open it).
hid_t openImage(std::span<const std::byte> image);

//! Opens `file` on disk with HDF5 and checks that dataset `dataset` has `rows` rows: HDF5 reads the
//! metadata only, so this costs no copy of the data. For a file whose bytes were just verified
//! against the image they were written from (durable_file.hpp). Throws naming the file.
void checkHdf5Rows(const std::filesystem::path& file, const std::string& dataset, unsigned long long rows);

}  // namespace pfsph_io::detail
