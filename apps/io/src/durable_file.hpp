#pragma once
// Files that are either complete and verified on disk or not there at all (private to pfsph_io).
// Every output byte of a run goes through here: HDF5 builds each file in memory (its core driver),
// and these functions put the bytes on disk. So a full disk, a quota or an I/O error surfaces as one
// error with the operating system's reason, and never as a half-written file in place of a good one.
#include <cstddef>
#include <filesystem>
#include <functional>
#include <span>
#include <string>
#include <vector>

namespace pfsph_io::detail {

// Writes `bytes` to `file` (created or truncated), syncs it to the device, reads it back and
// compares a checksum over the whole file with the bytes' own (a short write, a hole or a device
// that lost data shows there), then calls `verify(file)` for a check of the format (which throws
// to refuse). On any failure the file is removed and std::runtime_error names it and the reason.
void writeVerified(const std::filesystem::path& file, std::span<const std::byte> bytes,
                   const std::function<void(const std::filesystem::path&)>& verify = {});
// The same for a file made of `parts` one after the other (a header and a payload need no copy
// into one buffer).
void writeVerified(const std::filesystem::path& file, const std::vector<std::span<const std::byte>>& parts,
                   const std::function<void(const std::filesystem::path&)>& verify = {});

// Renames `from` over `to` (atomic on one file system) and syncs the directory, so the new name
// survives a power cut.
void renameDurably(const std::filesystem::path& from, const std::filesystem::path& to);

// writeVerified to `file`.writing, then renameDurably over `file`: a reader sees the old file or
// the new one, whole.
void replaceVerified(const std::filesystem::path& file, std::span<const std::byte> bytes,
                     const std::function<void(const std::filesystem::path&)>& verify = {});

}  // namespace pfsph_io::detail
