// Extraction of a zip archive (.fmu, .ssp) with libzip.
#pragma once

#include <filesystem>

namespace aerowrench::cosim {

// Extracts every entry of `archive` under `destination` (created if missing). Throws
// std::runtime_error naming the archive and the entry on any failure, including an
// entry whose name would escape `destination` (absolute or containing "..").
void extract_zip(const std::filesystem::path& archive, const std::filesystem::path& destination);

// True when the file starts with the zip local-file signature "PK\3\4".
bool is_zip_file(const std::filesystem::path& file);

}  // namespace aerowrench::cosim
