// Extraction of a zip archive (.fmu, .ssp) with libzip.
#pragma once

#include <cstdint>
#include <filesystem>

namespace aerowrench::cosim {

// Bounds on what one archive may unpack to (a zip bomb is an error, not a full disk).
struct ZipLimits {
  std::int64_t max_entries = 10000;
  std::uint64_t max_total_bytes = std::uint64_t{1} << 30;  // 1 GiB uncompressed
};

// Extracts every entry of `archive` under `destination` (created if missing). Throws
// std::runtime_error naming the archive and the entry on any failure, including an
// entry whose name would escape `destination` (absolute or containing "..") and an archive
// beyond `limits` (more entries, or more uncompressed bytes in total).
void extract_zip(const std::filesystem::path& archive, const std::filesystem::path& destination,
                 const ZipLimits& limits = {});

// True when the file starts with the zip local-file signature "PK\3\4".
bool is_zip_file(const std::filesystem::path& file);

}  // namespace aerowrench::cosim
