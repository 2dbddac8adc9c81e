#pragma once
// SHA-256 (FIPS 180-4) of data files, so a report names each input by a checksum an engineer can
// check with `sha256sum` (issue 19). Small and self-contained: no crypto library for one hash.
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

namespace erosim::core {

/// Lower-case hex SHA-256 of `data`.
std::string sha256_hex(std::string_view data);

/// Lower-case hex SHA-256 of a file's bytes; nothing when it cannot be read.
std::optional<std::string> sha256_file_hex(const std::filesystem::path& file);

}  // namespace erosim::core
