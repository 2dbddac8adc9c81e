#pragma once
#include <filesystem>
#include <string>
#include <string_view>

namespace erosim::core {

/// Write `content` to `file` atomically: a temporary file in the same directory, flushed, then
/// renamed over the target. Readers see either the old file or the whole new one.
void write_file_atomic(const std::filesystem::path& file, std::string_view content);

/// Read a whole text file; an unreadable file is an InputError naming it.
std::string read_text_file(const std::filesystem::path& file);

/// The first `bytes` bytes of a file (fewer when it is shorter; "" when it cannot be read): enough
/// to tell a checkpoint by its header before a run touches its output folder.
std::string read_file_head(const std::filesystem::path& file, std::size_t bytes);

}  // namespace erosim::core
